#include "fixtures.h"

#include <crass/filters/boundary_selection.h>
#include <crass/filters/cavity_filling.h>

#include <pcl/common/point_tests.h>

#include <catch2/catch.hpp>

#include <cstring>
#include <limits>

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

/// Runs CavityFilling and returns what PCL printed.
std::string
runFill(const Cloud::Ptr& cloud, Cloud& out, crass::CavityFilling<pcl::PointNormal>& fill)
{
  fill.setInputCloud(cloud);
  return crass::test::captureStderr([&] { fill.filter(out); });
}

bool
sameBits(const Cloud& a, const Cloud& b, std::size_t count)
{
  return a.size() >= count && b.size() >= count &&
         std::memcmp(a.data(), b.data(), count * sizeof(pcl::PointNormal)) == 0;
}

} // namespace

TEST_CASE("an empty cloud gives an empty output and an error", "[bad_input]")
{
  auto cloud = std::make_shared<Cloud>();
  Cloud out;
  out.push_back(pcl::PointNormal());
  crass::CavityFilling<pcl::PointNormal> fill;
  const std::string log = runFill(cloud, out, fill);
  CHECK(out.empty());
  CHECK(fill.getReport().empty());
  CHECK(log.find("[crass::CavityFilling::applyFilter]") != std::string::npos);
  CHECK(log.find("empty") != std::string::npos);
}

TEST_CASE("fewer than 10 points leave the cloud unchanged with an error", "[bad_input]")
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 9; ++i) {
    pcl::PointNormal p;
    p.x = float(i);
    p.y = p.z = 0.0f;
    cloud->push_back(p);
  }
  Cloud out;
  crass::CavityFilling<pcl::PointNormal> fill;
  const std::string log = runFill(cloud, out, fill);
  CHECK(out.size() == cloud->size());
  CHECK(sameBits(*cloud, out, cloud->size()));
  CHECK(log.find("at least 10") != std::string::npos);
}

TEST_CASE("all points duplicated: no AMD, output unchanged, error", "[bad_input]")
{
  auto cloud = std::make_shared<Cloud>();
  pcl::PointNormal p;
  p.x = 1.0f;
  p.y = 2.0f;
  p.z = 3.0f;
  p.normal_x = p.normal_y = 0.0f;
  p.normal_z = 1.0f;
  cloud->resize(500, p);
  Cloud out;
  crass::CavityFilling<pcl::PointNormal> fill;
  const std::string log = runFill(cloud, out, fill);
  CHECK(out.size() == cloud->size());
  CHECK(fill.getResolvedAmd() == 0.0);
  CHECK(log.find("average minimum distance") != std::string::npos);

  crass::BoundarySelection<pcl::PointNormal> select;
  select.setInputCloud(cloud);
  pcl::Indices kept;
  const std::string select_log = crass::test::captureStderr([&] { select.filter(kept); });
  CHECK(kept.empty());
  CHECK(select_log.find("average minimum distance") != std::string::npos);
}

TEST_CASE("NaN and Inf points are ignored and kept in place", "[bad_input]")
{
  const std::vector<crass::test::Hole> holes{{{30.0, 30.0}, 6.0}};
  auto cloud = crass::test::planeWithHoles(60.0, 60.0, holes);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < cloud->size(); i += 97) {
    (*cloud)[i].x = (i % 2) ? nan : inf;
    (*cloud)[i].normal_z = nan;
  }
  cloud->is_dense = false;
  Cloud out;
  crass::CavityFilling<pcl::PointNormal> fill;
  const std::string log = runFill(cloud, out, fill);
  CHECK(log.find("non-finite") != std::string::npos);
  REQUIRE(sameBits(*cloud, out, cloud->size()));
  std::size_t filled = 0;
  for (const auto& row : fill.getReport())
    filled += row.status == crass::CavityStatus::Filled;
  CHECK(filled == 1);
  for (auto i : fill.getAddedIndices())
    REQUIRE(pcl::isFinite(out[static_cast<std::size_t>(i)]));
}

TEST_CASE("a cloud without cavities comes back unchanged", "[bad_input]")
{
  // A closed sphere has no boundary at all.
  auto cloud = crass::makeSphere(20000, 10.0).makeShared();
  Cloud out;
  crass::CavityFilling<pcl::PointNormal> fill;
  const std::string log = runFill(cloud, out, fill);
  CHECK(out.size() == cloud->size());
  CHECK(sameBits(*cloud, out, cloud->size()));
  CHECK(fill.getAddedIndices().empty());
  for (const auto& row : fill.getReport())
    CHECK(row.status != crass::CavityStatus::Filled);
}

TEST_CASE("points without normals (PointXYZ) are filled too", "[bad_input]")
{
  const std::vector<crass::test::Hole> holes{{{30.0, 30.0}, 6.0}};
  const auto with_normals = crass::test::planeWithHoles(60.0, 60.0, holes);
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : *with_normals)
    cloud->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  crass::CavityFilling<pcl::PointXYZ> fill;
  fill.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> out;
  fill.filter(out);
  std::size_t filled = 0;
  for (const auto& row : fill.getReport())
    filled += row.status == crass::CavityStatus::Filled;
  CHECK(filled == 1);
  CHECK(out.size() > cloud->size());
}
