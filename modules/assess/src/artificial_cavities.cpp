#include <crass/assess/artificial_cavities.h>
#include <crass/core/random.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <cmath>

namespace crass {

CutResult
cutCavities(const pcl::PointCloud<pcl::PointNormal>& cloud, const std::vector<DiscCavity>& cavities)
{
  CutResult out;
  std::vector<int> owner(cloud.size(), -1);
  if (!cloud.empty() && !cavities.empty()) {
    pcl::KdTreeFLANN<pcl::PointNormal> tree;
    tree.setInputCloud(cloud.makeShared());
    pcl::Indices nn;
    std::vector<float> d2;
    for (std::size_t c = 0; c < cavities.size(); ++c) {
      const DiscCavity& cav = cavities[c];
      pcl::PointNormal q;
      q.getVector3fMap() = cav.centre.cast<float>();
      tree.radiusSearch(q, cav.radius, nn, d2);
      for (pcl::index_t j : nn) {
        const Eigen::Vector3d n = cloud[static_cast<std::size_t>(j)].getNormalVector3fMap().cast<double>();
        if (n.dot(cav.normal) > 0.0 && owner[static_cast<std::size_t>(j)] < 0)
          owner[static_cast<std::size_t>(j)] = static_cast<int>(c);
      }
    }
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (owner[i] < 0)
      out.kept.push_back(cloud[i]);
    else {
      out.removed.push_back(cloud[i]);
      out.removed_cavity.push_back(owner[i]);
    }
  }
  return out;
}

std::vector<DiscCavity>
randomDiscCavities(const pcl::PointCloud<pcl::PointNormal>& cloud,
                   std::size_t count,
                   double min_radius,
                   double max_radius,
                   double gap,
                   std::uint64_t seed)
{
  std::vector<DiscCavity> out;
  if (cloud.empty())
    return out;
  SplitMix64 random(seed);
  const std::size_t tries = 50 * count;
  for (std::size_t t = 0; t < tries && out.size() < count; ++t) {
    const pcl::PointNormal& p = cloud[random.below(cloud.size())];
    DiscCavity cav;
    cav.centre = p.getVector3fMap().cast<double>();
    cav.normal = p.getNormalVector3fMap().cast<double>().normalized();
    cav.radius = min_radius + random.uniform() * (max_radius - min_radius);
    bool clear = true;
    for (const DiscCavity& other : out)
      if ((other.centre - cav.centre).norm() < other.radius + cav.radius + gap) {
        clear = false;
        break;
      }
    if (clear)
      out.push_back(cav);
  }
  return out;
}

} // namespace crass
