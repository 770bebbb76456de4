#include "fixtures.h"

#include <crass/core/random.h>
#include <crass/filters/min_distance_simplification.h>
#include <crass/filters/plane_fit_smoothing.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <set>

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

Cloud::Ptr
noisyPlane(double sigma, std::uint64_t seed)
{
  auto cloud = crass::makeHexPlane(40.0, 40.0, 1.0).makeShared();
  crass::SplitMix64 random(seed);
  for (auto& p : *cloud)
    p.z = static_cast<float>(sigma * (2.0 * random.uniform() - 1.0));
  return cloud;
}

double
rmsZ(const Cloud& cloud)
{
  double sum = 0.0;
  for (const auto& p : cloud)
    sum += double(p.z) * double(p.z);
  return std::sqrt(sum / double(cloud.size()));
}

} // namespace

TEST_CASE("plane-fit smoothing flattens noise and moves only the queried points", "[smoothing]")
{
  const auto cloud = noisyPlane(0.2, 7);
  crass::PlaneFitSmoothing<pcl::PointNormal> smooth;
  smooth.setInputCloud(cloud);
  auto parameters = smooth.getParameters();
  parameters.radius = crass::Length::amd(2.5);
  smooth.setParameters(parameters);
  Cloud out;
  smooth.filter(out);
  REQUIRE(out.size() == cloud->size());
  INFO("rms before " << rmsZ(*cloud) << ", after " << rmsZ(out));
  CHECK(rmsZ(out) < 0.5 * rmsZ(*cloud));
  for (std::size_t i = 0; i < out.size(); ++i) {
    // Projection moves a point along its plane's normal only: x and y barely change.
    REQUIRE(std::abs(out[i].x - (*cloud)[i].x) < 0.05f);
    REQUIRE(std::abs(out[i].normal_z) > 0.95f);
  }

  // Restricted to a subset, every other point is bit-identical.
  auto subset = std::make_shared<pcl::Indices>();
  for (pcl::index_t i = 0; i < static_cast<pcl::index_t>(cloud->size()); i += 3)
    subset->push_back(i);
  smooth.setIndices(subset);
  Cloud partial;
  smooth.filter(partial);
  std::size_t moved_outside = 0, moved_inside = 0;
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const bool moved = std::memcmp(&partial[i], &(*cloud)[i], sizeof(pcl::PointNormal)) != 0;
    (i % 3 == 0 ? moved_inside : moved_outside) += moved;
  }
  CHECK(moved_outside == 0);
  CHECK(moved_inside > subset->size() / 2);
}

TEST_CASE("min-distance simplification keeps earlier points and spaces the rest", "[simplification]")
{
  // The plane, then a second copy shifted by 0.3 AMD: every copy point conflicts.
  auto cloud = crass::makeHexPlane(30.0, 30.0, 1.0).makeShared();
  const std::size_t originals = cloud->size();
  for (std::size_t i = 0; i < originals; ++i) {
    pcl::PointNormal p = (*cloud)[i];
    p.x += 0.3f;
    cloud->push_back(p);
  }

  crass::MinDistanceSimplification<pcl::PointNormal> simplify(true);
  simplify.setInputCloud(cloud);
  simplify.setAmd(1.0);
  pcl::Indices kept;
  simplify.filter(kept);
  const auto removed = *simplify.getRemovedIndices();

  // kept + removed == queried, disjoint.
  std::set<pcl::index_t> all(kept.begin(), kept.end());
  for (auto i : removed)
    REQUIRE(all.insert(i).second);
  REQUIRE(all.size() == cloud->size());
  // Every original survives, every shifted copy goes.
  CHECK(kept.size() == originals);
  for (auto i : kept)
    REQUIRE(static_cast<std::size_t>(i) < originals);

  // Kept points are at least min_distance apart.
  Cloud::Ptr kept_cloud(new Cloud);
  for (auto i : kept)
    kept_cloud->push_back((*cloud)[static_cast<std::size_t>(i)]);
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(kept_cloud);
  pcl::Indices nn;
  std::vector<float> d2;
  for (const auto& p : *kept_cloud)
    REQUIRE(tree.radiusSearch(p, 0.49, nn, d2) == 1);

  // The same result with one thread and with two.
  simplify.setNumberOfThreads(1);
  pcl::Indices one;
  simplify.filter(one);
  simplify.setNumberOfThreads(2);
  pcl::Indices two;
  simplify.filter(two);
  CHECK(one == kept);
  CHECK(two == kept);

  // setNegative swaps the two sets.
  simplify.setNegative(true);
  pcl::Indices negated;
  simplify.filter(negated);
  CHECK(negated == removed);
}
