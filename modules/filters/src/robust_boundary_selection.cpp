#include <crass/filters/impl/robust_boundary_selection.hpp>

#include <pcl/point_types.h>

template class crass::RobustBoundarySelection<pcl::PointXYZ>;
template class crass::RobustBoundarySelection<pcl::PointNormal>;
template class crass::RobustBoundarySelection<pcl::PointXYZRGBNormal>;
