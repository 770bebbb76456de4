#include "fixtures.h"

#include <crass/filters/boundary_selection.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

using crass::test::Hole;

namespace {
constexpr double kPi = EIGEN_PI;
constexpr double kWidth = 80.0, kHeight = 70.0;

double
borderDistance(const pcl::PointNormal& p)
{
  return std::min({double(p.x), kWidth - p.x, double(p.y), kHeight - p.y});
}
} // namespace

TEST_CASE("boundary selection finds the rim of a circular hole in a hexagonal plane", "[boundary_selection]")
{
  const std::vector<Hole> holes{{{40.0, 35.0}, 12.0}};
  const auto cloud = crass::test::planeWithHoles(kWidth, kHeight, holes);

  crass::BoundarySelection<pcl::PointNormal> select;
  auto parameters = select.getParameters();
  parameters.compute_all_wedge_angles = true;
  select.setParameters(parameters);
  select.setInputCloud(cloud);
  pcl::Indices boundary;
  select.filter(boundary);
  REQUIRE(select.getResolvedAmd() == Approx(1.0).epsilon(0.01));

  std::vector<char> selected(cloud->size(), 0);
  for (auto i : boundary)
    selected[static_cast<std::size_t>(i)] = 1;

  // Lattice neighbours (exactly 1 AMD away) of each point, counted independently of
  // the filter: a point that lost two or more of its six has a one-sided neighbourhood.
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(cloud);
  pcl::Indices nn;
  std::vector<float> d2;

  std::size_t near_rim = 0, near_rim_selected = 0, close_rim = 0, close_rim_wide = 0;
  std::size_t one_sided = 0, one_sided_selected = 0;
  std::size_t interior = 0, interior_regular = 0, far_selected = 0;
  const auto& alpha = select.getWedgeAngles();
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const double s = crass::test::rimDistance((*cloud)[i], holes);
    const double b = borderDistance((*cloud)[i]);
    if (s <= 0.5) {
      ++near_rim;
      near_rim_selected += selected[i];
    }
    if (b > 1.5 && tree.radiusSearch((*cloud)[i], 1.01, nn, d2) <= 5) { // self + <= 4
      ++one_sided;
      one_sided_selected += selected[i];
    }
    if (s <= 0.5) {
      ++close_rim;
      close_rim_wide += alpha[i] >= 0.75 * kPi;
    }
    if (selected[i] && s > 2.5 && b > 2.5)
      ++far_selected;
    if (s > 2.0 && b > 2.0) {
      ++interior;
      interior_regular += std::abs(alpha[i] - kPi / 3.0) <= 0.05 * kPi;
    }
  }
  INFO("rim points " << near_rim << ", selected " << near_rim_selected);
  CHECK(double(near_rim_selected) >= 0.95 * double(near_rim));
  INFO("one-sided " << one_sided << ", selected " << one_sided_selected);
  CHECK(one_sided > 0);
  CHECK(double(one_sided_selected) >= 0.95 * double(one_sided));
  CHECK(far_selected == 0);
  INFO("interior " << interior << ", regular " << interior_regular);
  CHECK(interior_regular == interior);
  INFO("close " << close_rim << ", wide " << close_rim_wide);
  CHECK(double(close_rim_wide) >= 0.9 * double(close_rim));
}

TEST_CASE("boundary selection splits the queried points into kept and removed", "[boundary_selection]")
{
  const std::vector<Hole> holes{{{20.0, 20.0}, 5.0}};
  const auto cloud = crass::test::planeWithHoles(40.0, 40.0, holes);
  auto query = std::make_shared<pcl::Indices>();
  for (pcl::index_t i = 0; i < static_cast<pcl::index_t>(cloud->size()); i += 2)
    query->push_back(i);

  crass::BoundarySelection<pcl::PointNormal> select(true);
  select.setInputCloud(cloud);
  select.setIndices(query);
  pcl::Indices kept;
  select.filter(kept);
  const pcl::Indices removed = *select.getRemovedIndices();
  REQUIRE(!kept.empty());
  REQUIRE(kept.size() + removed.size() == query->size());
  std::set<pcl::index_t> all(kept.begin(), kept.end());
  all.insert(removed.begin(), removed.end());
  CHECK(all == std::set<pcl::index_t>(query->begin(), query->end()));

  select.setNegative(true);
  pcl::Indices negated;
  select.filter(negated);
  CHECK(negated == removed);

  // One thread or two: the same selection and the same maps.
  select.setNegative(false);
  select.setNumberOfThreads(1);
  pcl::Indices one;
  select.filter(one);
  const auto alpha_one = select.getWedgeAngles();
  select.setNumberOfThreads(2);
  pcl::Indices two;
  select.filter(two);
  CHECK(one == two);
  CHECK(std::memcmp(alpha_one.data(), select.getWedgeAngles().data(), alpha_one.size() * sizeof(float)) == 0);
}
