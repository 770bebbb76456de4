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
