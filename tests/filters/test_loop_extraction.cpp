#include "samplings.h"

#include <crass/filters/cavity_filling.h>
#include <crass/filters/loop_extraction.h>
#include <crass/filters/robust_boundary_selection.h>

#include <catch2/catch.hpp>

using crass::test::Hole;
using crass::test::Sampling;

namespace {

template <typename Cloud>
std::vector<crass::Cavity>
loopsOf(const Cloud& cloud)
{
  crass::RobustBoundarySelection<pcl::PointNormal> select;
  select.setInputCloud(cloud);
  auto boundary = std::make_shared<pcl::Indices>();
  select.filter(*boundary);
  crass::LoopExtraction<pcl::PointNormal> loops;
  loops.setInputCloud(cloud);
  loops.setIndices(boundary);
  loops.setRimMaps(select.getMaps());
  std::vector<crass::Cavity> out;
  loops.extract(out);
  return out;
}

bool
fillable(const crass::Cavity& c)
{
  return c.closed && (c.kind == crass::CavityKind::Hole || c.kind == crass::CavityKind::SamplingGap);
}

/// Index of the hole whose rim holds at least 80 % of the loop's points, or -1.
int
holeOfLoop(const pcl::PointCloud<pcl::PointNormal>& cloud, const crass::Cavity& loop, const std::vector<Hole>& holes)
{
  for (std::size_t h = 0; h < holes.size(); ++h) {
    std::size_t on = 0;
    for (pcl::index_t i : loop.boundary) {
      const auto& p = cloud[static_cast<std::size_t>(i)];
      on += (Eigen::Vector2d(p.x, p.y) - holes[h].centre).norm() - holes[h].radius < 2.5;
    }
    if (double(on) >= 0.8 * double(loop.boundary.size()))
      return static_cast<int>(h);
  }
  return -1;
}

} // namespace

TEST_CASE("one closed hole loop per hole, the outer border never a hole", "[loop_extraction]")
{
  const Sampling sampling = GENERATE(Sampling::Lattice, Sampling::Poisson, Sampling::Random, Sampling::ScanLines,
                                     Sampling::Noisy);
  CAPTURE(crass::test::toString(sampling));
  const std::vector<Hole> holes{{{22.0, 22.0}, 4.0}, {{56.0, 26.0}, 8.0}, {{36.0, 58.0}, 12.0}};
  const auto plane = crass::test::samplePlane(sampling, 80.0, 80.0, holes);
  const auto loops = loopsOf(plane);
  std::vector<int> found(holes.size(), 0);
  for (const auto& loop : loops) {
    if (!fillable(loop))
      continue;
    const int h = holeOfLoop(*plane, loop, holes);
    CAPTURE(loop.id, loop.boundary.size(), crass::toString(loop.kind), loop.reason);
    // Independent uniform points leave real gaps of their own; elsewhere a fillable
    // loop that is no cut hole may only be a small gap of the sampling itself.
    if (h < 0 && sampling != Sampling::Random)
      CHECK(loop.kind == crass::CavityKind::SamplingGap);
    else if (h >= 0)
      ++found[static_cast<std::size_t>(h)];
  }
  CHECK(found == std::vector<int>(holes.size(), 1));
}

TEST_CASE("two holes close together stay two loops", "[loop_extraction]")
{
  // Rims 2.5 spacings apart.
  const std::vector<Hole> holes{{{30.0, 30.0}, 6.0}, {{44.5, 30.0}, 6.0}};
  const auto plane = crass::test::samplePlane(Sampling::Poisson, 70.0, 60.0, holes);
  std::vector<int> found(holes.size(), 0);
  for (const auto& loop : loopsOf(plane))
    if (fillable(loop)) {
      const int h = holeOfLoop(*plane, loop, holes);
      REQUIRE(h >= 0);
      ++found[static_cast<std::size_t>(h)];
    }
  CHECK(found == std::vector<int>{1, 1});
}

TEST_CASE("a bent hole is one loop with an ordered outline, and is filled only inside", "[loop_extraction]")
{
  // A C-shaped hole: discs of radius 3 along a half circle of radius 12.
  std::vector<Hole> arc;
  for (int k = 0; k <= 12; ++k) {
    const double a = EIGEN_PI * k / 12.0;
    arc.push_back({{40.0 + 12.0 * std::cos(a), 30.0 + 12.0 * std::sin(a)}, 3.0});
  }
  const auto plane = crass::test::samplePlane(Sampling::Poisson, 80.0, 70.0, arc);
  int holes = 0;
  for (const auto& loop : loopsOf(plane)) {
    if (fillable(loop)) {
      ++holes;
      CHECK(loop.polyline.size() >= 20);
    }
  }
  CHECK(holes == 1);

  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(plane);
  pcl::PointCloud<pcl::PointNormal> out;
  fill.filter(out);
  REQUIRE(out.size() > plane->size());
  std::size_t outside = 0, added = out.size() - plane->size();
  for (std::size_t i = plane->size(); i < out.size(); ++i) {
    CHECK(std::abs(out[i].z) < 0.05); // on the plane
    if (crass::test::rimDistance(out[i], arc) > 1.0)
      ++outside;
  }
  // Nothing in the concave middle of the C (a convex-hull clip would fill it).
  CHECK(double(outside) <= 0.03 * double(added));
  // The hole itself is covered: every lattice site of the hole has a patch point near.
  std::size_t sites = 0, covered = 0;
  for (double x = 20.0; x <= 60.0; x += 0.5)
    for (double y = 20.0; y <= 50.0; y += 0.5) {
      pcl::PointNormal p;
      p.x = float(x);
      p.y = float(y);
      if (crass::test::rimDistance(p, arc) > -0.5)
        continue;
      ++sites;
      for (std::size_t i = plane->size(); i < out.size(); ++i)
        if (std::hypot(out[i].x - x, out[i].y - y) <= 1.0) {
          ++covered;
          break;
        }
    }
  CHECK(double(covered) >= 0.95 * double(sites));
}

TEST_CASE("the open border of a partial scan is never filled and nothing is added past it", "[loop_extraction]")
{
  const auto plane = crass::test::samplePlane(Sampling::Poisson, 60.0, 50.0, {{{30.0, 25.0}, 6.0}});
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(plane);
  pcl::PointCloud<pcl::PointNormal> out;
  fill.filter(out);
  for (std::size_t i = plane->size(); i < out.size(); ++i) {
    CHECK(out[i].x > 0.5f);
    CHECK(out[i].x < 59.5f);
    CHECK(out[i].y > 0.5f);
    CHECK(out[i].y < 49.5f);
  }
  std::size_t filled = 0;
  for (const auto& r : fill.getReport())
    filled += r.status == crass::CavityStatus::Filled;
  CHECK(filled == 1);
}

TEST_CASE("an opening where the surface curls inward is reported, filled only on request", "[loop_extraction]")
{
  // A plane with a hole of radius 8 that continues into a tube 12 deep: the open
  // end of the tube is the rim, with normals in the rim's own plane.
  auto cloud = crass::test::samplePlane(Sampling::Lattice, 60.0, 60.0, {{{30.0, 30.0}, 8.0}});
  const int around = 50;
  for (double z = -0.5; z >= -12.0; z -= 0.9)
    for (int k = 0; k < around; ++k) {
      const double a = 2.0 * EIGEN_PI * (k + 0.5 * (int(-z / 0.9) % 2)) / around;
      pcl::PointNormal p;
      p.x = float(30.0 + 8.0 * std::cos(a));
      p.y = float(30.0 + 8.0 * std::sin(a));
      p.z = float(z);
      p.normal_x = float(-std::cos(a)); // the tube's wall faces its axis
      p.normal_y = float(-std::sin(a));
      p.normal_z = 0.0f;
      cloud->push_back(p);
    }
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointNormal> out;
  fill.filter(out);
  std::size_t openings = 0;
  for (const auto& r : fill.getReport()) {
    CHECK(r.status != crass::CavityStatus::Filled);
    openings += r.kind == crass::CavityKind::Opening;
  }
  CHECK(openings >= 1);
  CHECK(out.size() == cloud->size());

  crass::CavityFillingParameters p;
  p.fill_openings = true;
  p.max_boundary_normal_angle = EIGEN_PI; // the height-field gate would still refuse it
  fill.setParameters(p);
  fill.filter(out);
  // The open end of the tube passes the kind gate now; the band fit does not fill it
  // all the same: the tube's wall turns away from the loop's plane (max_rim_tilt),
  // and over the tube's own unrolled cylinder the end is no hole in the surface.
  for (const auto& r : fill.getReport())
    if (r.kind == crass::CavityKind::Opening) {
      INFO(crass::toString(r.status) << ": " << r.detail);
      CHECK(r.status != crass::CavityStatus::Filled);
      CHECK(r.status != crass::CavityStatus::Opening);
    }
  p.fit = crass::FitMethod::Paper; // the paper's fit caps it
  fill.setParameters(p);
  fill.filter(out);
  CHECK(out.size() > cloud->size());
}

TEST_CASE("a rim broken by stray points inside the hole is still one closed loop", "[loop_extraction]")
{
  const std::vector<Hole> holes{{{30.0, 30.0}, 10.0}};
  auto plane = crass::test::samplePlane(Sampling::Poisson, 60.0, 60.0, holes);
  // A ragged stretch of rim: six stray points just inside the hole on one side.
  for (int k = 0; k < 6; ++k) {
    const double a = 0.25 * k;
    pcl::PointNormal p;
    p.x = float(30.0 + 9.0 * std::cos(a));
    p.y = float(30.0 + 9.0 * std::sin(a));
    p.z = 0.0f;
    p.normal_x = p.normal_y = 0.0f;
    p.normal_z = 1.0f;
    plane->push_back(p);
  }
  int found = 0;
  for (const auto& loop : loopsOf(plane))
    if (fillable(loop) && holeOfLoop(*plane, loop, holes) == 0)
      ++found;
  CHECK(found == 1);
}

TEST_CASE("a gap in the sampling is filled only on the surface, inside the gap", "[loop_extraction]")
{
  // A small unsampled patch, as a large triangle of a decimated mesh leaves.
  const std::vector<Hole> gap{{{30.0, 30.0}, 1.8}};
  const auto plane = crass::test::samplePlane(Sampling::Poisson, 60.0, 60.0, gap);
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(plane);
  pcl::PointCloud<pcl::PointNormal> out;
  fill.filter(out);
  for (std::size_t i = plane->size(); i < out.size(); ++i) {
    CHECK(std::abs(out[i].z) < 0.05);
    CHECK(crass::test::rimDistance(out[i], gap) < 1.5); // within about a spacing of the gap
  }
  // The outer border of the scan is never filled.
  for (const auto& r : fill.getReport())
    if (r.status == crass::CavityStatus::Filled)
      CHECK((r.kind == crass::CavityKind::Hole || r.kind == crass::CavityKind::SamplingGap));
}

namespace {

/// The side of a cylinder of radius 10 round the z axis, z in [-30, 30], at spacing
/// about 0.5 (rings offset by half a step), normals pointing out, without the points
/// that `cut` (angle round the axis, z) takes.
template <typename Cut>
pcl::PointCloud<pcl::PointNormal>::Ptr
cylinderSide(Cut cut)
{
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  const int around = 126;
  for (int ring = 0; ring <= 120; ++ring)
    for (int k = 0; k < around; ++k) {
      const double a = 2.0 * EIGEN_PI * (k + 0.5 * (ring % 2)) / around - EIGEN_PI;
      const double z = -30.0 + 0.5 * ring;
      if (cut(a, z))
        continue;
      pcl::PointNormal p;
      p.getVector3fMap() = Eigen::Vector3f(float(10.0 * std::cos(a)), float(10.0 * std::sin(a)), float(z));
      p.getNormalVector3fMap() = Eigen::Vector3f(float(std::cos(a)), float(std::sin(a)), 0.0f);
      cloud->push_back(p);
    }
  return cloud;
}

} // namespace

TEST_CASE("a hole wrapped round a limb is a hole; a tube's open end is an outer rim", "[loop_extraction]")
{
  // A hole 240 degrees round the cylinder and 12 long: its rim normals spread past 80
  // degrees off their mean, as an opening's do, but they face away from the rim's
  // centre, and they leave a third of the turn round the axis empty.
  const auto cloud = cylinderSide(
      [](double a, double z) { return std::abs(a) < 2.0 * EIGEN_PI / 3.0 && std::abs(z) < 6.0; });
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointNormal> out;
  fill.filter(out);
  std::size_t holes = 0, ends = 0;
  for (const auto& r : fill.getReport()) {
    INFO(crass::toString(r.kind) << " " << r.kind_reason << " / " << crass::toString(r.status) << ": " << r.detail);
    CHECK(r.kind != crass::CavityKind::Opening);
    if (std::abs(r.centroid.z()) > 25.0) {
      // The cylinder's two open ends: normals all round the axis, facing away.
      ++ends;
      CHECK(r.kind == crass::CavityKind::OuterRim);
      CHECK(r.points_added == 0);
    }
    else if (r.kind == crass::CavityKind::Hole) {
      ++holes;
      CHECK(r.status == crass::CavityStatus::Filled);
    }
  }
  CHECK(holes == 1);
  CHECK(ends == 2);
  // Filled over the unrolled cylinder: on its surface, inside the cut.
  REQUIRE(out.size() > cloud->size() + 500);
  for (std::size_t i = cloud->size(); i < out.size(); ++i) {
    const Eigen::Vector3f p = out[i].getVector3fMap();
    CHECK(std::abs(p.head<2>().norm() - 10.0f) < 0.1f);
    CHECK(std::abs(p.z()) < 6.5f);
    CHECK(std::abs(std::atan2(p.y(), p.x())) < 2.0f * float(EIGEN_PI) / 3.0f + 0.1f);
  }
}

TEST_CASE("the open ends of a tapered tube are outer rims, never filled", "[loop_extraction]")
{
  // A frustum r = 10 + s z, z in [0, 30], sampled about 0.5 apart, normals out: its
  // rim normals lean 90 - atan(s) degrees off the axis, spread round it and face away
  // from each end's centre. Steep and gentle tapers alike: no point added.
  for (double slope : {0.1, 0.3, 0.5}) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
    const double lean = std::sqrt(1.0 + slope * slope);
    const double step = 0.5 / lean; // along z: 0.5 along the slant
    for (int ring = 0; ring * step <= 30.0; ++ring) {
      const double z = ring * step;
      const double r = 10.0 + slope * z;
      const int around = static_cast<int>(2.0 * EIGEN_PI * r / 0.5);
      for (int k = 0; k < around; ++k) {
        const double a = 2.0 * EIGEN_PI * (k + 0.5 * (ring % 2)) / around;
        pcl::PointNormal p;
        p.getVector3fMap() = Eigen::Vector3f(float(r * std::cos(a)), float(r * std::sin(a)), float(z));
        p.getNormalVector3fMap() = Eigen::Vector3f(float(std::cos(a) / lean), float(std::sin(a) / lean),
                                                   float(-slope / lean));
        cloud->push_back(p);
      }
    }
    crass::CavityFilling<pcl::PointNormal> fill;
    fill.setInputCloud(cloud);
    pcl::PointCloud<pcl::PointNormal> out;
    fill.filter(out);
    INFO("slope " << slope);
    std::size_t ends = 0;
    for (const auto& r : fill.getReport()) {
      INFO(crass::toString(r.kind) << " " << r.kind_reason << " / " << crass::toString(r.status) << ": " << r.detail);
      CHECK(r.status != crass::CavityStatus::Filled);
      ends += r.kind == crass::CavityKind::OuterRim;
    }
    CHECK(ends == 2);
    CHECK(out.size() == cloud->size());
  }
}
