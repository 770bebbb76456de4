#include <crass/filters/impl/cavity_filling.hpp>

#include <pcl/point_types.h>

const char*
crass::toString(BoundaryMethod method)
{
  return method == BoundaryMethod::Paper ? "paper" : "robust";
}

const char*
crass::toString(FitMethod method)
{
  return method == FitMethod::Paper ? "paper" : "band";
}

template class crass::CavityFilling<pcl::PointXYZ>;
template class crass::CavityFilling<pcl::PointNormal>;
template class crass::CavityFilling<pcl::PointXYZRGBNormal>;
