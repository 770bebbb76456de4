# Command-line tools. The `crass` command itself arrives with the pipeline module;
# these two drive the library directly.
add_executable(crass-demo crass_demo.cpp demo_scene.cpp)
target_link_libraries(crass-demo PRIVATE crass::filters crass::assess crass::io)
crass_set_warnings(crass-demo)

add_executable(crass-bench crass_bench.cpp demo_scene.cpp)
target_link_libraries(crass-bench PRIVATE crass::filters crass::assess pcl_features)
crass_set_warnings(crass-bench)

install(TARGETS crass-demo crass-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
