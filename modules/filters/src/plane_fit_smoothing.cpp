#include <crass/filters/impl/plane_fit_smoothing.hpp>

#include <pcl/point_types.h>

template class crass::PlaneFitSmoothing<pcl::PointXYZ>;
template class crass::PlaneFitSmoothing<pcl::PointNormal>;
template class crass::PlaneFitSmoothing<pcl::PointXYZRGBNormal>;
