#include "fixtures.h"

#include <crass/filters/boundary_selection.h>
#include <crass/filters/cavity_extraction.h>
#include <crass/filters/cavity_filling.h>

#include <catch2/catch.hpp>

#include <cstring>
#include <set>

using crass::test::Hole;

namespace {

constexpr double kSide = 200.0;

const std::vector<Hole>&
threeHoles()
{
  static const std::vector<Hole> holes{{{50.0, 60.0}, 4.0}, {{140.0, 50.0}, 9.0}, {{90.0, 140.0}, 16.0}};
  return holes;
}

/// Index of the hole whose rim the point is within `tolerance` of, or -1.
int
holeOf(const pcl::PointNormal& p, double tolerance)
{
  const auto& holes = threeHoles();
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const double s = (Eigen::Vector2d(p.x, p.y) - holes[h].centre).norm() - holes[h].radius;
    if (s >= -0.01 && s <= tolerance)
      return static_cast<int>(h);
  }
  return -1;
}

} // namespace

TEST_CASE("extraction gives one closed loop per hole plus the outer border", "[cavity_extraction]")
{
  const auto cloud = crass::test::planeWithHoles(kSide, kSide, threeHoles());
  crass::BoundarySelection<pcl::PointNormal> select;
  select.setInputCloud(cloud);
  pcl::Indices boundary;
  select.filter(boundary);

  crass::CavityExtraction<pcl::PointNormal> extraction;
  extraction.setInputCloud(cloud);
  extraction.setIndices(std::make_shared<const pcl::Indices>(boundary));
  extraction.setAmd(select.getResolvedAmd());
  std::vector<crass::Cavity> cavities;
  extraction.extract(cavities);

  // Each hole gets exactly one cavity, closed, made of points of that hole's rim.
  std::vector<int> per_hole(3, 0);
  std::size_t border_cavities = 0;
  std::set<pcl::index_t> seen;
  for (const auto& c : cavities) {
    REQUIRE(!c.polyline.empty());
    std::set<int> holes_touched;
    for (auto i : c.boundary) {
      REQUIRE(seen.insert(i).second); // no point in two cavities
      holes_touched.insert(holeOf((*cloud)[static_cast<std::size_t>(i)], 2.5));
    }
    REQUIRE(holes_touched.size() == 1);
    const int h = *holes_touched.begin();
    if (h < 0) {
      ++border_cavities;
      continue;
    }
    ++per_hole[static_cast<std::size_t>(h)];
    CHECK(c.closed);
    // The polyline goes all the way round: its points cover every 30-degree sector.
    std::set<int> sectors;
    for (auto i : c.polyline) {
      const auto& p = (*cloud)[static_cast<std::size_t>(i)];
      const Eigen::Vector2d d = Eigen::Vector2d(p.x, p.y) - threeHoles()[static_cast<std::size_t>(h)].centre;
      sectors.insert(static_cast<int>(std::floor((std::atan2(d.y(), d.x()) + EIGEN_PI) / (EIGEN_PI / 6.0))) % 12);
    }
    CHECK(sectors.size() == 12);
  }
  CHECK(per_hole == std::vector<int>{1, 1, 1});
  CHECK(border_cavities >= 1);
  // The PointIndices overload returns the same boundary sets.
  std::vector<pcl::PointIndices> sets;
  extraction.extract(sets);
  REQUIRE(sets.size() == cavities.size());
  for (std::size_t k = 0; k < sets.size(); ++k)
    CHECK(sets[k].indices == cavities[k].boundary);
}

TEST_CASE("filling the plane patches the three holes and gates the outer border", "[cavity_filling]")
{
  const auto cloud = crass::test::planeWithHoles(kSide, kSide, threeHoles());
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointNormal> out;
  fill.filter(out);

  std::vector<int> filled_per_hole(3, 0);
  std::size_t skipped_border = 0;
  for (const auto& row : fill.getReport()) {
    const auto& cavity = fill.getCavities()[static_cast<std::size_t>(row.id)];
    const int h = holeOf((*cloud)[static_cast<std::size_t>(cavity.boundary.front())], 2.5);
    INFO("cavity " << row.id << " hole " << h << " status " << crass::toString(row.status) << " " << row.detail);
    if (h < 0) {
      CHECK(row.status != crass::CavityStatus::Filled);
      CHECK(!row.detail.empty());
      ++skipped_border;
    }
    else {
      CHECK(row.status == crass::CavityStatus::Filled);
      ++filled_per_hole[static_cast<std::size_t>(h)];
      CHECK(row.rms_residual_amd < 0.01); // a flat rim is fitted exactly
    }
  }
  CHECK(filled_per_hole == std::vector<int>{1, 1, 1});
  CHECK(skipped_border >= 1);

  // Patch points lie in the plane, inside their own hole (plus the rim strip).
  const auto& labels = fill.getCavityLabels();
  REQUIRE(labels.size() == out.size());
  for (auto i : fill.getAddedIndices()) {
    const auto& p = out[static_cast<std::size_t>(i)];
    REQUIRE(std::abs(p.z) < 1e-3);
    REQUIRE(labels[static_cast<std::size_t>(i)] >= 0);
    bool in_some_hole = false;
    for (const auto& h : threeHoles())
      in_some_hole = in_some_hole || (Eigen::Vector2d(p.x, p.y) - h.centre).norm() <= h.radius + 2.5;
    REQUIRE(in_some_hole);
  }
}

TEST_CASE("the filled cloud is identical with 1 and 2 threads", "[cavity_filling][threads]")
{
  const auto cloud = crass::test::planeWithHoles(kSide, kSide, threeHoles());
  pcl::PointCloud<pcl::PointNormal> out1, out2;
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(cloud);
  fill.setNumberOfThreads(1);
  fill.filter(out1);
  const auto report1 = fill.getReport();
  fill.setNumberOfThreads(2);
  fill.filter(out2);
  REQUIRE(out1.size() == out2.size());
  REQUIRE(out1.size() > cloud->size());
  CHECK(std::memcmp(out1.data(), out2.data(), out1.size() * sizeof(pcl::PointNormal)) == 0);
  REQUIRE(report1.size() == fill.getReport().size());
  for (std::size_t k = 0; k < report1.size(); ++k) {
    CHECK(report1[k].points_added == fill.getReport()[k].points_added);
    CHECK(report1[k].rms_residual_amd == fill.getReport()[k].rms_residual_amd);
  }
}
