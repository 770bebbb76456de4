#include "fixtures.h"
#include "samplings.h"

#include <crass/filters/cavity_filling.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

namespace {

constexpr double kRadius = 100.0;
constexpr double kPi = EIGEN_PI;

struct SphereCase {
  pcl::PointCloud<pcl::PointNormal>::Ptr cut;
  pcl::PointCloud<pcl::PointNormal> removed;
};

/// The paper's sphere (R 100, 500k points, exact normals) with one disc cavity of
/// radius 30, built once for all sections.
const SphereCase&
sphereCase()
{
  static const SphereCase instance = [] {
    const auto sphere = crass::makeSphere(500000, kRadius);
    crass::DiscCavity cavity;
    cavity.normal = Eigen::Vector3d(1.0, 2.0, 0.5).normalized();
    cavity.centre = kRadius * cavity.normal;
    cavity.radius = 30.0;
    auto cut = crass::cutCavities(sphere, {cavity});
    return SphereCase{cut.kept.makeShared(), cut.removed};
  }();
  return instance;
}

struct FillScore {
  double coverage = 0.0;     // removed points with a new point within 1 AMD
  double mean_error = 0.0;   // mean distance of new points to the sphere, AMD
  double worst_normal = 0.0; // largest normal deviation, degrees
};

FillScore
score(const pcl::PointCloud<pcl::PointNormal>& filled,
      const pcl::Indices& added,
      const pcl::PointCloud<pcl::PointNormal>& removed,
      double amd)
{
  FillScore s;
  pcl::PointCloud<pcl::PointNormal>::Ptr patch(new pcl::PointCloud<pcl::PointNormal>);
  for (auto i : added)
    patch->push_back(filled[static_cast<std::size_t>(i)]);
  REQUIRE(!patch->empty());
  for (const auto& p : *patch) {
    const Eigen::Vector3d x = p.getVector3fMap().cast<double>();
    s.mean_error += std::abs(x.norm() - kRadius) / amd;
    const double c = p.getNormalVector3fMap().cast<double>().normalized().dot(x.normalized());
    s.worst_normal = std::max(s.worst_normal, std::acos(std::min(1.0, c)) * 180.0 / kPi);
  }
  s.mean_error /= double(patch->size());
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(patch);
  pcl::Indices nn(1);
  std::vector<float> d2(1);
  std::size_t covered = 0;
  for (const auto& p : removed)
    if (tree.nearestKSearch(p, 1, nn, d2) == 1 && d2[0] <= amd * amd)
      ++covered;
  s.coverage = double(covered) / double(removed.size());
  return s;
}

bool
originalsUntouched(const pcl::PointCloud<pcl::PointNormal>& input, const pcl::PointCloud<pcl::PointNormal>& output)
{
  return output.size() >= input.size() &&
         std::memcmp(input.data(), output.data(), input.size() * sizeof(pcl::PointNormal)) == 0;
}

} // namespace

TEST_CASE("a disc cavity on the sphere is filled close to the sphere", "[cavity_filling][sphere]")
{
  const SphereCase& sc = sphereCase();
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(sc.cut);
  pcl::PointCloud<pcl::PointNormal> out22;
  {
    auto fixed = fill.getParameters(); // the paper's (2,2), not the per-cavity choice
    fixed.patch.degree_u = fixed.patch.degree_v = 2;
    fill.setParameters(fixed);
  }
  fill.filter(out22);
  const double amd = fill.getResolvedAmd();
  REQUIRE(amd > 0.0);

  // One cavity is filled; anything else the selection found (the irregular lattice at
  // the poles) must have been gated, not patched.
  std::size_t filled = 0, reported_added = 0;
  for (const auto& row : fill.getReport()) {
    filled += row.status == crass::CavityStatus::Filled;
    reported_added += row.points_added;
  }
  REQUIRE(filled == 1);
  REQUIRE(reported_added == fill.getAddedIndices().size());
  const Eigen::Vector3d centre = Eigen::Vector3d(1.0, 2.0, 0.5).normalized() * kRadius;
  for (auto i : fill.getAddedIndices())
    REQUIRE((out22[static_cast<std::size_t>(i)].getVector3fMap().cast<double>() - centre).norm() <= 30.0 + 3.0 * amd);
  REQUIRE(originalsUntouched(*sc.cut, out22));
  REQUIRE(out22.size() == sc.cut->size() + fill.getAddedIndices().size());
  REQUIRE(fill.getCavityLabels().size() == out22.size());

  const FillScore s22 = score(out22, fill.getAddedIndices(), sc.removed, amd);
  INFO("degree (2,2): coverage " << s22.coverage << ", mean error " << s22.mean_error << " AMD, worst normal "
                                 << s22.worst_normal << " deg");
  CHECK(s22.coverage >= 0.99);
  CHECK(s22.mean_error <= 0.3);
  CHECK(s22.worst_normal <= 5.0);

  // Degree (4,4) on the same cavities: a sphere cap needs the r^4 term.
  auto parameters = fill.getParameters();
  parameters.patch.degree_u = parameters.patch.degree_v = 4;
  fill.setParameters(parameters);
  fill.setCavities(fill.getCavities());
  pcl::PointCloud<pcl::PointNormal> out44;
  fill.filter(out44);
  REQUIRE(originalsUntouched(*sc.cut, out44));
  const FillScore s44 = score(out44, fill.getAddedIndices(), sc.removed, amd);
  INFO("degree (4,4): coverage " << s44.coverage << ", mean error " << s44.mean_error << " AMD, worst normal "
                                 << s44.worst_normal << " deg");
  CHECK(s44.coverage >= 0.99);
  CHECK(s44.mean_error <= 0.05);
  CHECK(s44.worst_normal <= 5.0);
  CHECK(s44.mean_error < s22.mean_error);

  // The per-cavity choice (the default) does at least as well as (2,2) here.
  parameters.patch.degree_u = parameters.patch.degree_v = 0;
  fill.setParameters(parameters);
  pcl::PointCloud<pcl::PointNormal> out_auto;
  fill.filter(out_auto);
  const FillScore chosen = score(out_auto, fill.getAddedIndices(), sc.removed, amd);
  INFO("chosen degree " << fill.getReport().front().degree_u << ": mean error " << chosen.mean_error);
  CHECK(chosen.coverage >= 0.99);
  CHECK(chosen.mean_error <= s22.mean_error);
  CHECK(chosen.mean_error <= 0.03); // issue 10's target for the sphere
  CHECK(chosen.worst_normal <= 5.0);
  for (const auto& row : fill.getReport())
    if (row.status == crass::CavityStatus::Filled) {
      CHECK(row.degree_chosen);
      CHECK(row.degree_u >= 1);
      CHECK(row.degree_u == row.degree_v);
      CHECK(row.held_out_residual_amd >= row.rms_residual_amd * 0.5);
      CHECK(row.fit_points > row.boundary_points); // the band, not the rim alone
      CHECK(row.rim_normal_jump_deg < 2.0);        // tangent continuity with the sphere
    }
  WARN("sphere: AMD " << amd << "; (2,2) mean " << s22.mean_error << ", (4,4) mean " << s44.mean_error
                      << ", band fit, degree chosen: " << chosen.mean_error);
}

namespace {

/// Lifts a Poisson-disk sampling of [0, 60]^2 onto the height field z = height(x, y),
/// with exact upward normals from its gradient (z_x, z_y); the points within 12 of (30,
/// 30) in xy are the cavity (`removed`), the others the scan (`cut`).
template <typename Height, typename Gradient>
void
liftPlane(const Height& height,
          const Gradient& gradient,
          pcl::PointCloud<pcl::PointNormal>& cut,
          pcl::PointCloud<pcl::PointNormal>& removed)
{
  const auto flat = crass::test::samplePlane(crass::test::Sampling::Poisson, 60.0, 60.0, {});
  for (pcl::PointNormal p : *flat) {
    const double dx = p.x - 30.0, dy = p.y - 30.0;
    p.z = float(height(p.x, p.y));
    const Eigen::Vector2d g = gradient(p.x, p.y);
    const Eigen::Vector3d n = Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
    p.normal_x = float(n.x());
    p.normal_y = float(n.y());
    p.normal_z = float(n.z());
    (dx * dx + dy * dy < 12.0 * 12.0 ? removed : cut).push_back(p);
  }
}

/// Runs `fill` on `cut` into `out` and returns the report of the hole round (30, 30)
/// (the square's border, centred there too, is the outer rim), never null; every loop
/// must have been decided, an AMD resolved and the originals left untouched.
const crass::CavityReport*
fillHole(crass::CavityFilling<pcl::PointNormal>& fill,
         const pcl::PointCloud<pcl::PointNormal>::Ptr& cut,
         pcl::PointCloud<pcl::PointNormal>& out)
{
  fill.setInputCloud(cut);
  fill.filter(out);
  const crass::CavityReport* hole = nullptr;
  for (const auto& r : fill.getReport()) {
    CHECK(r.status != crass::CavityStatus::NotAssessed);
    if ((r.centroid.head<2>() - Eigen::Vector2d(30.0, 30.0)).norm() < 3.0 && r.diameter < 30.0)
      hole = &r;
  }
  REQUIRE(fill.getResolvedAmd() > 0.0);
  REQUIRE(originalsUntouched(*cut, out));
  REQUIRE(hole != nullptr);
  return hole;
}

/// A rounded cone (a dome whose flanks slope at `slope`, like a shoulder): z = -slope *
/// sqrt(r^2 + w^2) round (30, 30), lifted by liftPlane.
struct DomeCase {
  pcl::PointCloud<pcl::PointNormal>::Ptr cut{new pcl::PointCloud<pcl::PointNormal>};
  pcl::PointCloud<pcl::PointNormal> removed;
  double slope = 0.0;
  double w = 12.0; // the rounding: as wide as the hole, so the rim sees the dome's curve

  double
  height(double x, double y) const
  {
    return -slope * std::sqrt((x - 30.0) * (x - 30.0) + (y - 30.0) * (y - 30.0) + w * w);
  }
};

DomeCase
domeCase(double slope)
{
  DomeCase d;
  d.slope = slope;
  const auto gradient = [&d](double x, double y) {
    const double dx = x - 30.0, dy = y - 30.0;
    const double s = std::sqrt(dx * dx + dy * dy + d.w * d.w);
    return Eigen::Vector2d(-d.slope * dx / s, -d.slope * dy / s);
  };
  liftPlane([&d](double x, double y) { return d.height(x, y); }, gradient, *d.cut, d.removed);
  return d;
}

} // namespace

TEST_CASE("a cavity on a steep dome is a height field over the rim normals' cone axis", "[cavity_filling][steep]")
{
  // Flanks at 46 degrees far out: the rim normals tilt 36 degrees from the cavity
  // plane's normal (past max_rim_tilt), spread round every azimuth (no cylinder).
  const DomeCase d = domeCase(std::tan(46.0 * kPi / 180.0));
  crass::CavityFilling<pcl::PointNormal> fill;
  pcl::PointCloud<pcl::PointNormal> out;
  const crass::CavityReport* dome = fillHole(fill, d.cut, out);
  const double amd = fill.getResolvedAmd();
  INFO(crass::toString(dome->status) << ": " << dome->detail);
  REQUIRE(dome->status == crass::CavityStatus::Filled);
  CHECK(dome->detail.find("narrowest cone") != std::string::npos);

  // On the dome, covering the hole, at the scan's density, meeting the rim smoothly.
  const auto& added = fill.getAddedIndices();
  REQUIRE(added.size() == dome->points_added);
  double error = 0.0;
  for (auto i : added) {
    const auto& p = out[static_cast<std::size_t>(i)];
    error += std::abs(p.z - d.height(p.x, p.y)) / amd;
    CHECK(std::hypot(p.x - 30.0, p.y - 30.0) <= 12.0 + 2.0 * amd);
  }
  error /= double(added.size());
  const FillScore covered = score(out, added, d.removed, amd);
  INFO("mean height error " << error << " AMD, coverage " << covered.coverage << ", " << added.size() << " new for "
                            << d.removed.size() << " removed");
  CHECK(error <= 0.08); // 0.03 measured
  CHECK(covered.coverage >= 0.97);
  const double density = double(added.size()) / double(d.removed.size());
  CHECK(density >= 0.85);
  CHECK(density <= 1.2);
  CHECK(dome->rim_normal_jump_deg <= 5.0);

  // Refused when the options say so (this cavity is small: the small-cavity tilt
  // would take it too), and the cloud left as it was.
  auto parameters = fill.getParameters();
  parameters.max_height_field_tilt = 0.0;
  parameters.max_small_cavity_tilt = 0.0;
  fill.setParameters(parameters);
  pcl::PointCloud<pcl::PointNormal> refused;
  const crass::CavityReport* hole = fillHole(fill, d.cut, refused);
  CHECK(hole->status == crass::CavityStatus::NotHeightField);
  CHECK(hole->detail.find("max_height_field_tilt") != std::string::npos);
  CHECK(refused.size() == d.cut->size());
}

TEST_CASE("a wide cavity on a sphere or in a bowl is a height field over the directions from a centre",
          "[cavity_filling][steep][dome]")
{
  // A cap of half-angle 56 degrees cut out of a sphere (R 100, exact normals): its rim
  // normals tilt 56 degrees from the cavity plane's normal, past max_rim_tilt and
  // max_height_field_tilt, round every azimuth (no cylinder). Seen from outside it is a
  // dome; with the normals turned inward (the inside of a shell) a bowl.
  const double half_angle = 56.0 * kPi / 180.0;
  for (const bool bowl : {false, true}) {
    DYNAMIC_SECTION((bowl ? "bowl" : "dome"))
    {
      auto sphere = crass::makeSphere(60000, kRadius);
      crass::DiscCavity cavity;
      cavity.normal = Eigen::Vector3d(0.3, -0.5, 1.0).normalized();
      cavity.centre = kRadius * cavity.normal;
      cavity.radius = 2.0 * kRadius * std::sin(0.5 * half_angle); // the chord to the rim
      if (bowl) {
        for (auto& p : sphere)
          p.getNormalVector3fMap() = -p.getNormalVector3fMap();
        cavity.normal = -cavity.normal;
      }
      const auto cut = crass::cutCavities(sphere, {cavity});
      const auto input = cut.kept.makeShared();
      crass::CavityFilling<pcl::PointNormal> fill;
      auto parameters = fill.getParameters();
      parameters.max_cavity_diameter = crass::Length::amd(200.0); // the cap is ~115 AMD wide
      fill.setParameters(parameters);
      fill.setInputCloud(input);
      pcl::PointCloud<pcl::PointNormal> out;
      fill.filter(out);
      const double amd = fill.getResolvedAmd();
      REQUIRE(amd > 0.0);
      REQUIRE(originalsUntouched(*input, out));

      const crass::CavityReport* cap = nullptr;
      for (const auto& r : fill.getReport())
        if ((r.centroid.normalized() - (bowl ? -cavity.normal : cavity.normal)).norm() < 0.1)
          cap = &r;
      REQUIRE(cap != nullptr);
      INFO(crass::toString(cap->status) << ": " << cap->detail);
      REQUIRE(cap->status == crass::CavityStatus::Filled);
      CHECK(cap->detail.find(bowl ? "outside the surface" : "inside the surface") != std::string::npos);

      // On the sphere, over the whole cap, at the scan's density, with its normals.
      const auto& added = fill.getAddedIndices();
      REQUIRE(added.size() == cap->points_added);
      const FillScore s = score(out, added, cut.removed, amd);
      double facing = 0.0; // the new normals face the way the scan's do
      for (auto i : added) {
        const auto& p = out[static_cast<std::size_t>(i)];
        facing += p.getNormalVector3fMap().cast<double>().dot(p.getVector3fMap().cast<double>().normalized());
      }
      facing /= double(added.size());
      const double density = double(added.size()) / double(cut.removed.size());
      INFO("coverage " << s.coverage << ", mean error " << s.mean_error << " AMD, worst normal " << s.worst_normal
                       << " deg, density " << density << ", mean facing " << facing);
      CHECK(s.coverage >= 0.97);
      CHECK(s.mean_error <= 0.05);
      CHECK(density >= 0.85);
      CHECK(density <= 1.2);
      CHECK(cap->rim_normal_jump_deg <= 3.0);
      if (bowl)
        CHECK(facing <= -0.99);
      else
        CHECK(facing >= 0.99);

      // max_height_field_tilt 0 refuses it, as it does the steep plane.
      parameters.max_height_field_tilt = 0.0;
      fill.setParameters(parameters);
      pcl::PointCloud<pcl::PointNormal> refused;
      fill.filter(refused);
      CHECK(refused.size() == input->size());
    }
  }
}

namespace {

/// A rounded ridge along y that saddles along it: z = -s sqrt((x - 30)^2 + w^2) +
/// c (y - 30)^2, lifted by liftPlane.
struct RidgeCase {
  pcl::PointCloud<pcl::PointNormal>::Ptr cut{new pcl::PointCloud<pcl::PointNormal>};
  pcl::PointCloud<pcl::PointNormal> removed;
  double s = 0.0, w = 3.0, c = 0.01;

  double
  height(double x, double y) const
  {
    return -s * std::sqrt((x - 30.0) * (x - 30.0) + w * w) + c * (y - 30.0) * (y - 30.0);
  }
};

RidgeCase
ridgeCase(double slope)
{
  RidgeCase d;
  d.s = slope;
  const auto gradient = [&d](double x, double y) {
    const double dx = x - 30.0;
    return Eigen::Vector2d(-d.s * dx / std::sqrt(dx * dx + d.w * d.w), 2.0 * d.c * (y - 30.0));
  };
  liftPlane([&d](double x, double y) { return d.height(x, y); }, gradient, *d.cut, d.removed);
  return d;
}

} // namespace

TEST_CASE("a small cavity over a steep ridge is a height field over its rim normals' cone", "[cavity_filling][steep]")
{
  // Flanks at 60 degrees across the ridge, a saddle along it: the rim normals spread
  // past max_height_field_tilt, round no cylinder, their lines meet in no centre the
  // rim faces (no dome); the cavity is 24 units across, within small_cavity_diameter.
  const RidgeCase d = ridgeCase(std::tan(60.0 * kPi / 180.0));
  crass::CavityFilling<pcl::PointNormal> fill;
  pcl::PointCloud<pcl::PointNormal> out;
  const crass::CavityReport* hole = fillHole(fill, d.cut, out);
  const double amd = fill.getResolvedAmd();
  INFO(crass::toString(hole->status) << ": " << hole->detail << "; " << hole->diameter / amd << " AMD across");
  REQUIRE(hole->status == crass::CavityStatus::Filled);
  CHECK(hole->detail.find("narrowest cone") != std::string::npos);

  // The crest runs across the hole, sharper than the patch can know from the rim; the
  // steep plane follows it as closely as the cavity's own plane would (max_rim_tilt at
  // 90 degrees keeps every cavity on its own plane), where the defaults refused it.
  const auto errorOf = [&](const crass::CavityFilling<pcl::PointNormal>& f,
                           const pcl::PointCloud<pcl::PointNormal>& o) {
    double e = 0.0;
    for (auto i : f.getAddedIndices()) {
      const auto& p = o[static_cast<std::size_t>(i)];
      e += std::abs(p.z - d.height(p.x, p.y)) / amd;
    }
    return f.getAddedIndices().empty() ? 1e9 : e / double(f.getAddedIndices().size());
  };
  const double error = errorOf(fill, out);
  const FillScore covered = score(out, fill.getAddedIndices(), d.removed, amd);
  crass::CavityFilling<pcl::PointNormal> flat;
  auto flat_parameters = fill.getParameters();
  flat_parameters.max_rim_tilt = 0.5 * kPi;
  flat.setParameters(flat_parameters);
  flat.setInputCloud(d.cut);
  pcl::PointCloud<pcl::PointNormal> flat_out;
  flat.filter(flat_out);
  const double flat_error = errorOf(flat, flat_out);
  const FillScore flat_covered = score(flat_out, flat.getAddedIndices(), d.removed, amd);
  INFO("mean height error " << error << " AMD (cavity plane: " << flat_error << "), coverage " << covered.coverage
                            << " (" << flat_covered.coverage << ")");
  CHECK(error <= 0.5); // 0.38 measured
  CHECK(error <= 1.2 * flat_error);
  CHECK(covered.coverage >= 0.7); // 0.73
  CHECK(covered.coverage >= 0.9 * flat_covered.coverage);

  // Wider than small_cavity_diameter, or with the small tilt at 45 degrees, it is
  // refused, the reason naming the parameter.
  for (const bool narrow_diameter : {true, false}) {
    auto parameters = fill.getParameters();
    if (narrow_diameter)
      parameters.small_cavity_diameter = crass::Length::amd(0.5 * hole->diameter / amd);
    else
      parameters.max_small_cavity_tilt = 45.0 * kPi / 180.0;
    crass::CavityFilling<pcl::PointNormal> refusing;
    refusing.setParameters(parameters);
    pcl::PointCloud<pcl::PointNormal> refused;
    const crass::CavityReport* again = fillHole(refusing, d.cut, refused);
    REQUIRE(again != nullptr);
    INFO(again->detail);
    CHECK(again->status == crass::CavityStatus::NotHeightField);
    if (!narrow_diameter)
      CHECK(again->detail.find("max_small_cavity_tilt") != std::string::npos);
  }
}
