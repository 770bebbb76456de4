crass_add_module(core
  SOURCES
    src/plane_fit.cpp
    src/wedge_angle.cpp
    src/tangent_gap.cpp
    src/bernstein.cpp
    src/bezier_patch.cpp
    src/patch_fit.cpp
    src/height_field_fit.cpp
    src/degree_selection.cpp
    src/convex_hull.cpp
    src/point_in_polygon.cpp
    src/triangle_distance.cpp
    src/average_minimum_distance.cpp
    src/privileged_nearest.cpp
    src/patch_sampling.cpp
    src/spanning_tree.cpp
  PUBLIC_DEPS Eigen3::Eigen)
