#include <crass/filters/impl/cavity_extraction.hpp>

#include <pcl/point_types.h>

template class crass::CavityExtraction<pcl::PointXYZ>;
template class crass::CavityExtraction<pcl::PointNormal>;
template class crass::CavityExtraction<pcl::PointXYZRGBNormal>;
