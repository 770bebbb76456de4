# End-to-end tests of the `crass` command: they run the built binary on generated
# clouds in a temporary directory.
add_executable(test_tools test_crass_fill.cpp test_crass_run.cpp test_crass_config.cpp
  test_crass_assess.cpp test_crass_quality.cpp test_crass_synth.cpp test_end_to_end_body.cpp
  test_end_to_end_real.cpp test_crass_reliability.cpp test_quality_poisson.cpp)
target_link_libraries(test_tools PRIVATE crass_quality_support crass::io crass::assess yaml-cpp crass_test_main)
target_compile_definitions(test_tools PRIVATE
  CRASS_BINARY="$<TARGET_FILE:crass>"
  CRASS_QUALITY_BINARY="$<TARGET_FILE:crass-quality>"
  CRASS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  # The real scans next to the repository (CRASS_SHARED_DATA overrides it); the tests
  # on them skip with a warning when the folder is absent.
  CRASS_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
add_dependencies(test_tools crass crass-quality)
crass_set_warnings(test_tools)
catch_discover_tests(test_tools)
# crass-quality --pictures draws with the viewer, when it is built.
if(TARGET crass-view)
  target_compile_definitions(test_tools PRIVATE CRASS_VIEW_BINARY="$<TARGET_FILE:crass-view>")
  add_dependencies(test_tools crass-view)
endif()
