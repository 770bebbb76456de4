#include "fixtures.h"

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
originalsUntouched(const pcl::PointCloud<pcl::PointNormal>& input,
                   const pcl::PointCloud<pcl::PointNormal>& output)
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
    REQUIRE((out22[static_cast<std::size_t>(i)].getVector3fMap().cast<double>() - centre).norm() <=
            30.0 + 3.0 * amd);
  REQUIRE(originalsUntouched(*sc.cut, out22));
  REQUIRE(out22.size() == sc.cut->size() + fill.getAddedIndices().size());
  REQUIRE(fill.getCavityLabels().size() == out22.size());

  const FillScore s22 = score(out22, fill.getAddedIndices(), sc.removed, amd);
  INFO("degree (2,2): coverage " << s22.coverage << ", mean error " << s22.mean_error
                                 << " AMD, worst normal " << s22.worst_normal << " deg");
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
  INFO("degree (4,4): coverage " << s44.coverage << ", mean error " << s44.mean_error
                                 << " AMD, worst normal " << s44.worst_normal << " deg");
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
      CHECK(row.rim_normal_jump_deg < 2.0);       // tangent continuity with the sphere
    }
  WARN("sphere: AMD " << amd << "; (2,2) mean " << s22.mean_error << ", (4,4) mean " << s44.mean_error
                      << ", band fit, degree chosen: " << chosen.mean_error);
}
