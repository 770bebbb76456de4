add_executable(test_assess
  test_assessment.cpp
  test_assessment_mesh.cpp
  test_artificial_cavities.cpp
  test_cavity_list.cpp
  test_synthetic_body.cpp
  test_body_sampling.cpp)
target_link_libraries(test_assess PRIVATE crass::assess crass::io crass_test_main)
if(TARGET crass::assess_plots)
  target_sources(test_assess PRIVATE test_assessment_plots.cpp)
  target_link_libraries(test_assess PRIVATE crass::assess_plots)
endif()
crass_set_warnings(test_assess)
catch_discover_tests(test_assess TEST_PREFIX "assess.")
