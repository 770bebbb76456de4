#include <crass/filters/impl/amd_estimation.hpp>

#include <pcl/point_types.h>

#define CRASS_INSTANTIATE_AMD(T)                                                                                       \
  template double crass::estimateAmd<T>(const pcl::PointCloud<T>&, const pcl::Indices&, const pcl::search::Search<T>&, \
                                        const crass::AmdParameters&);
CRASS_INSTANTIATE_AMD(pcl::PointXYZ)
CRASS_INSTANTIATE_AMD(pcl::PointNormal)
CRASS_INSTANTIATE_AMD(pcl::PointXYZRGBNormal)
