# Command-line tools. The `crass` command itself arrives with the pipeline module;
# these two drive the library directly.
add_executable(crass-demo crass_demo.cpp demo_scene.cpp)
target_link_libraries(crass-demo PRIVATE crass::filters crass::assess_generators crass::io)
crass_set_warnings(crass-demo)

# The timing benchmark; the sanitizer build of CI leaves it out (its timings would mean
# nothing there, and pcl_features is a long link).
option(CRASS_BUILD_BENCH "Build crass-bench" ON)
if(CRASS_BUILD_BENCH)
  add_executable(crass-bench crass_bench.cpp demo_scene.cpp)
  target_link_libraries(crass-bench PRIVATE crass::pipeline crass::assess_generators pcl_features)
  crass_set_warnings(crass-bench)
  install(TARGETS crass-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(TARGETS crass-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(crass
  crass/main.cpp
  crass/cli.cpp
  crass/progress.cpp
  crass/summary.cpp
  crass/fill_command.cpp
  crass/run_command.cpp
  crass/info_commands.cpp
  crass/synth_command.cpp
  crass/cut_command.cpp
  crass/assess_command.cpp
  crass/assess_io.cpp)
target_link_libraries(crass PRIVATE crass::pipeline crass::assess)
if(TARGET crass::assess_plots)
  target_link_libraries(crass PRIVATE crass::assess_plots)
  target_compile_definitions(crass PRIVATE CRASS_HAVE_PLOTS=1)
else()
  target_compile_definitions(crass PRIVATE CRASS_HAVE_PLOTS=0)
endif()
target_compile_definitions(crass PRIVATE CRASS_VERSION_STRING="${PROJECT_VERSION}")
crass_set_warnings(crass)
install(TARGETS crass RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The quality benchmark of issue 9 (docs/quality.md): `./build/tools/crass-quality`.
# Its loop matching and its Screened Poisson baseline (PCL's pcl::Poisson, issue 10)
# sit in a static library, not installed, that the tool tests link too.
add_library(crass_quality_support STATIC crass_quality_cuts.cpp crass_quality_match.cpp crass_quality_oracle.cpp crass_quality_pictures.cpp
                                         crass_quality_places.cpp crass_quality_poisson.cpp)
target_include_directories(crass_quality_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crass_quality_support PUBLIC crass::filters crass::assess PRIVATE pcl_surface)
crass_set_warnings(crass_quality_support)
add_executable(crass-quality crass_quality.cpp)
target_link_libraries(crass-quality PRIVATE crass_quality_support crass::pipeline crass::assess crass::io)
add_dependencies(crass-quality crass)
target_compile_definitions(crass-quality PRIVATE
  CRASS_BINARY_PATH="$<TARGET_FILE:crass>"
  CRASS_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
crass_set_warnings(crass-quality)
