# Command-line tools. The `crass` command itself arrives with the pipeline module;
# these two drive the library directly.
add_executable(crass-demo crass_demo.cpp demo_scene.cpp)
target_link_libraries(crass-demo PRIVATE crass::filters crass::assess crass::io)
crass_set_warnings(crass-demo)

add_executable(crass-bench crass_bench.cpp demo_scene.cpp)
target_link_libraries(crass-bench PRIVATE crass::pipeline crass::assess pcl_features)
crass_set_warnings(crass-bench)

install(TARGETS crass-demo crass-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(crass
  crass/main.cpp
  crass/cli.cpp
  crass/progress.cpp
  crass/summary.cpp
  crass/fill_command.cpp
  crass/run_command.cpp
  crass/info_commands.cpp)
target_link_libraries(crass PRIVATE crass::pipeline)
target_compile_definitions(crass PRIVATE CRASS_VERSION_STRING="${PROJECT_VERSION}")
crass_set_warnings(crass)
install(TARGETS crass RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
