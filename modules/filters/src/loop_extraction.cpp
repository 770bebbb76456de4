#include <crass/filters/impl/loop_extraction.hpp>

#include <pcl/point_types.h>

template class crass::LoopExtraction<pcl::PointXYZ>;
template class crass::LoopExtraction<pcl::PointNormal>;
template class crass::LoopExtraction<pcl::PointXYZRGBNormal>;
