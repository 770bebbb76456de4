// The Screened Poisson baseline of crass-quality (tools/crass_quality_poisson.h) on a
// cut sphere: it must keep filling the holes near the true surface, so that the
// benchmark's comparison cannot silently lose its baseline.
#include "crass_quality_poisson.h"

#include <crass/assess/assessment.h>
#include <crass/assess/synthetic.h>

#include <catch2/catch.hpp>

#include <chrono>

using Cloud = pcl::PointCloud<pcl::PointNormal>;

TEST_CASE("the Poisson baseline fills cut sphere cavities near the sphere", "[quality][poisson]")
{
  const double radius = 100.0;
  const Cloud complete = crass::makeSphere(60000, radius);
  const double amd = std::sqrt(4.0 * EIGEN_PI * radius * radius / (60000.0 * std::sqrt(3.0) / 2.0));
  std::vector<crass::ArtificialCavity> cavities;
  const Eigen::Vector3d at[2] = {{0, 0, 100}, {100, 0, 0}};
  for (int k = 0; k < 2; ++k) {
    crass::ArtificialCavity c = crass::cavityAt(complete, at[k], crass::CavityShape::Disc, 10.0 * amd, 0.0, 1);
    c.id = k;
    cavities.push_back(c);
  }
  const crass::ArtificialCut cut = crass::cutArtificialCavities(complete, cavities);

  crass::quality::PoissonParameters p;
  p.depth = 10;
  p.scan_extent = 2.0 * radius;
  p.threads = 1;
  const auto t0 = std::chrono::steady_clock::now();
  const crass::quality::PoissonFill fill = crass::quality::poissonFill(cut.kept, cut.cavities, amd, p);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("Poisson baseline: " << fill.points.size() << " points from " << fill.triangles << " triangles, crops at depth "
                            << fill.crop_depth_min << "-" << fill.crop_depth_max << ", " << seconds << " s");
  CHECK(fill.reconstructed == 2);
  CHECK(fill.skipped == 0);
  REQUIRE(fill.points.size() == fill.cavity.size());
  // A depth-10 cell of the sphere's 220-wide cube is 0.215; the crops, about 62 wide,
  // reach that at depth 9.
  CHECK(fill.crop_depth_max == 9);
  CHECK(fill.crop_depth_min == 9);

  Cloud filled = cut.kept;
  filled += fill.points;
  std::vector<int> labels(cut.kept.size(), -1);
  labels.insert(labels.end(), fill.cavity.begin(), fill.cavity.end());
  crass::AssessmentInput in;
  in.cut = &cut.kept;
  in.filled = &filled;
  in.filled_labels = &labels;
  in.truth = &cut.removed;
  in.truth_cavity = &cut.removed_cavity;
  in.cavities = &cut.cavities;
  crass::AssessmentParameters ap;
  ap.amd = amd;
  ap.analytic = crass::parseAnalyticSurface("sphere:100");
  const crass::Assessment a = crass::assessFill(in, ap);
  CHECK(a.overall.coverage > 0.95);
  // Poisson flattens a hole a little (about 0.2 AMD on these 10 AMD caps): bounds
  // that catch a broken baseline, not a quality target.
  CHECK(a.overall.shape_error.mean < 0.35);
  CHECK(a.overall.shape_error.p95 < 0.8);
  CHECK(a.overall.spill == 0);
  CHECK(a.overall.sampling_density > 0.7);
  CHECK(a.overall.sampling_density < 1.3);
  CHECK(a.overall.normal_jump.median < 5.0);
  for (const crass::CavityAssessment& c : a.cavities) {
    INFO("cavity " << c.id);
    CHECK(c.coverage > 0.9);
  }

  // The mesh's vertices instead: fewer points, the same surface.
  p.vertices = true;
  const crass::quality::PoissonFill vertices = crass::quality::poissonFill(cut.kept, cut.cavities, amd, p);
  CHECK(vertices.points.size() > 0);
}
