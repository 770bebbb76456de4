#include <crass/filters/impl/min_distance_simplification.hpp>

#include <pcl/point_types.h>

template class crass::MinDistanceSimplification<pcl::PointXYZ>;
template class crass::MinDistanceSimplification<pcl::PointNormal>;
template class crass::MinDistanceSimplification<pcl::PointXYZRGBNormal>;
