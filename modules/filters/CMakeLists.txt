crass_add_module(filters
  SOURCES
    src/amd_estimation.cpp
    src/boundary_selection.cpp
    src/robust_boundary_selection.cpp
    src/rim_maps.cpp
    src/loop_extraction.cpp
    src/cavity.cpp
    src/cavity_extraction.cpp
    src/cavity_filling.cpp
    src/plane_fit_smoothing.cpp
    src/min_distance_simplification.cpp
    src/normal_estimation.cpp
    src/grid_search.cpp
  PUBLIC_DEPS crass::core pcl_common pcl_kdtree pcl_search pcl_filters OpenMP::OpenMP_CXX)
