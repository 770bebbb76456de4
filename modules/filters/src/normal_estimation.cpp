#include <crass/filters/impl/normal_estimation.hpp>

#include <pcl/point_types.h>

template class crass::NormalEstimation<pcl::PointNormal>;
template class crass::NormalEstimation<pcl::PointXYZRGBNormal>;
