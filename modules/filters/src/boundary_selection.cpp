#include <crass/filters/impl/boundary_selection.hpp>

#include <pcl/point_types.h>

template class crass::BoundarySelection<pcl::PointXYZ>;
template class crass::BoundarySelection<pcl::PointNormal>;
template class crass::BoundarySelection<pcl::PointXYZRGBNormal>;
