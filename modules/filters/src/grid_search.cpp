#include <crass/filters/impl/grid_search.hpp>

#include <pcl/point_types.h>

template class crass::GridSearch<pcl::PointXYZ>;
template class crass::GridSearch<pcl::PointNormal>;
template class crass::GridSearch<pcl::PointXYZRGBNormal>;
