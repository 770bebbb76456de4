#include "samplings.h"

#include <crass/filters/robust_boundary_selection.h>

#include <catch2/catch.hpp>

#include <pcl/common/io.h>

#include <set>

using crass::test::Hole;
using crass::test::Sampling;

namespace {

constexpr double kSide = 80.0;

const std::vector<Hole>&
holes()
{
  static const std::vector<Hole> h{{{22.0, 22.0}, 4.0}, {{56.0, 26.0}, 8.0}, {{36.0, 58.0}, 12.0}};
  return h;
}

double
borderDistance(const pcl::PointNormal& p)
{
  return std::min({double(p.x), double(p.y), kSide - p.x, kSide - p.y});
}

/// The rim points any boundary test can find: near a hole, with an empty unit disc
/// between them and the hole (a point with another one in front of it, closer to
/// the hole, is not on the boundary of the sampling).
bool
exposed(const pcl::PointCloud<pcl::PointNormal>& plane, std::size_t i)
{
  const Eigen::Vector2d p(plane[i].x, plane[i].y);
  Eigen::Vector2d towards = Eigen::Vector2d::Zero();
  double best = 1e300;
  for (const Hole& h : holes())
    if (const double d = (p - h.centre).norm() - h.radius; d < best) {
      best = d;
      towards = (h.centre - p).normalized();
    }
  if (best > 1.5)
    return false;
  const Eigen::Vector2d centre = p + towards;
  for (std::size_t j = 0; j < plane.size(); ++j)
    if (j != i && (Eigen::Vector2d(plane[j].x, plane[j].y) - centre).norm() < 1.0)
      return false;
  return true;
}

struct Rates {
  double interior_flagged = 0.0; // share of interior points selected
  double rim_recall = 0.0;       // share of the outermost rim points selected
  std::size_t interior = 0, rim = 0;
};

Rates
rates(const pcl::PointCloud<pcl::PointNormal>& plane, const pcl::Indices& selected)
{
  std::vector<unsigned char> in(plane.size(), 0);
  for (pcl::index_t i : selected)
    in[static_cast<std::size_t>(i)] = 1;
  Rates r;
  std::size_t flagged = 0, found = 0;
  for (std::size_t i = 0; i < plane.size(); ++i) {
    const double rim = crass::test::rimDistance(plane[i], holes());
    if (rim > 3.0 && borderDistance(plane[i]) > 4.0) {
      ++r.interior;
      flagged += in[i];
    }
    else if (rim <= 1.5 && exposed(plane, i)) {
      ++r.rim;
      found += in[i];
    }
  }
  r.interior_flagged = double(flagged) / double(r.interior);
  r.rim_recall = double(found) / double(r.rim);
  return r;
}

} // namespace

TEST_CASE("robust selection separates rim from interior on every sampling", "[robust_boundary]")
{
  const Sampling sampling = GENERATE(Sampling::Lattice, Sampling::Poisson, Sampling::Random, Sampling::ScanLines,
                                     Sampling::Noisy);
  CAPTURE(crass::test::toString(sampling));
  const auto plane = crass::test::samplePlane(sampling, kSide, kSide, holes());
  crass::RobustBoundarySelection<pcl::PointNormal> select;
  select.setInputCloud(plane);
  pcl::Indices selected;
  select.filter(selected);
  const Rates r = rates(*plane, selected);
  CAPTURE(r.interior, r.rim, r.interior_flagged, r.rim_recall);
  // Independent uniform points leave real gaps of their own in the interior.
  CHECK(r.interior_flagged <= (sampling == Sampling::Random ? 0.08 : 0.01));
  CHECK(r.rim_recall >= 0.9);

  // The maps: every point measured, void directions in the plane and unit.
  const crass::RimMaps& maps = *select.getMaps();
  REQUIRE(maps.size() == plane->size());
  for (pcl::index_t i : selected) {
    const auto s = static_cast<std::size_t>(i);
    CHECK(maps.strength[s] != 0);
    CHECK(maps.void_direction[s].norm() == Approx(1.0).margin(1e-4));
    CHECK(std::abs(maps.void_direction[s].z()) < 1e-4);
  }
}

TEST_CASE("robust selection points the void direction into the hole", "[robust_boundary]")
{
  const auto plane = crass::test::samplePlane(Sampling::Poisson, kSide, kSide, holes());
  crass::RobustBoundarySelection<pcl::PointNormal> select;
  select.setInputCloud(plane);
  pcl::Indices selected;
  select.filter(selected);
  const crass::RimMaps& maps = *select.getMaps();
  std::size_t rim = 0, inward = 0;
  for (pcl::index_t i : selected) {
    const auto& p = (*plane)[static_cast<std::size_t>(i)];
    for (const Hole& h : holes()) {
      const Eigen::Vector2d to_centre = h.centre - Eigen::Vector2d(p.x, p.y);
      if (to_centre.norm() - h.radius < 1.0) {
        ++rim;
        const Eigen::Vector3f v = maps.void_direction[static_cast<std::size_t>(i)];
        inward += Eigen::Vector2d(v.x(), v.y()).dot(to_centre.normalized()) > 0.7;
      }
    }
  }
  REQUIRE(rim > 100);
  CHECK(double(inward) / double(rim) >= 0.95);
}

TEST_CASE("robust selection without normals uses the neighbours' plane", "[robust_boundary]")
{
  const auto plane = crass::test::samplePlane(Sampling::Poisson, kSide, kSide, holes());
  auto xyz = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::copyPointCloud(*plane, *xyz);
  crass::RobustBoundarySelection<pcl::PointXYZ> select;
  select.setInputCloud(xyz);
  pcl::Indices selected;
  select.filter(selected);
  const Rates r = rates(*plane, selected);
  CAPTURE(r.interior_flagged, r.rim_recall);
  CHECK(r.interior_flagged <= 0.01);
  CHECK(r.rim_recall >= 0.9);
}

TEST_CASE("robust selection: kept + removed == queried, and thread count does not matter", "[robust_boundary]")
{
  const auto plane = crass::test::samplePlane(Sampling::Random, 40.0, 40.0, {{{20.0, 20.0}, 5.0}});
  auto query = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < plane->size(); i += 2)
    query->push_back(static_cast<pcl::index_t>(i));
  crass::RobustBoundarySelection<pcl::PointNormal> select(true);
  select.setInputCloud(plane);
  select.setIndices(query);
  select.setNumberOfThreads(1);
  pcl::Indices one;
  select.filter(one);
  const pcl::Indices removed = *select.getRemovedIndices();
  std::set<pcl::index_t> all(one.begin(), one.end());
  all.insert(removed.begin(), removed.end());
  CHECK(one.size() + removed.size() == query->size());
  CHECK(all == std::set<pcl::index_t>(query->begin(), query->end()));
  select.setNumberOfThreads(2);
  pcl::Indices two;
  select.filter(two);
  CHECK(one == two);
}

TEST_CASE("robust selection survives NaN points, an empty cloud and bad parameters", "[robust_boundary]")
{
  auto plane = crass::test::samplePlane(Sampling::Lattice, 30.0, 30.0, {{{15.0, 15.0}, 4.0}});
  pcl::PointNormal bad;
  bad.x = bad.y = bad.z = std::numeric_limits<float>::quiet_NaN();
  plane->push_back(bad);
  crass::RobustBoundarySelection<pcl::PointNormal> select;
  select.setInputCloud(plane);
  pcl::Indices selected;
  select.filter(selected);
  CHECK(std::find(selected.begin(), selected.end(), static_cast<pcl::index_t>(plane->size() - 1)) == selected.end());
  CHECK(!selected.empty());

  crass::RobustBoundaryParameters p;
  p.neighbours = 1;
  select.setParameters(p);
  const std::string log = crass::test::captureStderr([&] { select.filter(selected); });
  CHECK(selected.empty());
  CHECK(log.find("neighbours") != std::string::npos);

  select.setInputCloud(std::make_shared<pcl::PointCloud<pcl::PointNormal>>());
  select.setParameters(crass::RobustBoundaryParameters{});
  select.filter(selected);
  CHECK(selected.empty());
}
