add_executable(test_core
  main.cpp
  test_bernstein.cpp
  test_wedge_angle.cpp
  test_tangent_gap.cpp
  test_plane_fit.cpp
  test_bezier_patch.cpp
  test_patch_fit.cpp
  test_convex_hull.cpp
  test_point_in_polygon.cpp
  test_average_minimum_distance.cpp
  test_privileged_nearest.cpp
  test_patch_sampling.cpp
  test_random.cpp
  test_spanning_tree.cpp)
target_link_libraries(test_core PRIVATE crass::core Catch2::Catch2)
crass_set_warnings(test_core)
catch_discover_tests(test_core)
