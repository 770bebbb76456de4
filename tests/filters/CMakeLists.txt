add_executable(test_filters
  test_boundary_selection.cpp
  test_robust_boundary_selection.cpp
  test_loop_extraction.cpp
  test_input_checks.cpp
  test_cavity_extraction.cpp
  test_cavity_filling.cpp
  test_bad_input.cpp
  test_pre_post_processing.cpp
  test_normal_estimation.cpp)
target_link_libraries(test_filters PRIVATE crass::filters crass::assess crass_test_main)
crass_set_warnings(test_filters)
catch_discover_tests(test_filters)
