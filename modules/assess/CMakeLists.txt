crass_add_module(assess
  SOURCES
    src/synthetic.cpp
    src/artificial_cavities.cpp
  PUBLIC_DEPS crass::core pcl_common pcl_kdtree pcl_search)
