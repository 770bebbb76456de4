#include "fixtures.h"

#include <crass/assess/assessment.h>

#include <catch2/catch.hpp>

using namespace crass;
using crass::test::Cloud;

namespace {

AssessmentParameters
analyticSphere(double radius)
{
  AssessmentParameters p;
  p.analytic = parseAnalyticSurface("sphere:" + std::to_string(radius));
  return p;
}

/// A flat hexagonal disc closing each cavity: the plane of its rim (the chord plane at
/// height h = sqrt(R^2 - a^2)), points one spacing apart out to the rim radius a.
Cloud
flatDiscs(const test::CutSphere& s, std::vector<double>& rim_radius)
{
  Cloud out;
  for (const ArtificialCavity& c : s.cut.cavities) {
    // The rim: the removed points farthest from the cavity axis.
    double a = 0.0;
    for (std::size_t i = 0; i < s.cut.removed.size(); ++i)
      if (s.cut.removed_cavity[i] == c.id) {
        const Eigen::Vector3d p = s.cut.removed[i].getVector3fMap().cast<double>();
        a = std::max(a, (p - p.dot(c.normal) * c.normal).norm());
      }
    rim_radius.push_back(a);
    const double h = std::sqrt(s.radius * s.radius - a * a);
    const Eigen::Vector3d x = c.axis;
    const Eigen::Vector3d y = c.normal.cross(x);
    const Cloud grid = makeHexPlane(2.0 * a, 2.0 * a, s.spacing);
    for (const pcl::PointNormal& g : grid) {
      const double u = g.x - a;
      const double v = g.y - a;
      if (u * u + v * v > a * a)
        continue;
      pcl::PointNormal p;
      p.getVector3fMap() = (h * c.normal + u * x + v * y).cast<float>();
      p.getNormalVector3fMap() = c.normal.cast<float>();
      out.push_back(p);
    }
  }
  return out;
}

} // namespace

TEST_CASE("summarize: min, max, mean, median", "[assessment]")
{
  const Statistics s = summarize({3.0, 1.0, 2.0, 10.0});
  CHECK(s.count == 4);
  CHECK(s.min == 1.0);
  CHECK(s.max == 10.0);
  CHECK(s.mean == Approx(4.0));
  CHECK(s.median == Approx(2.5));
  CHECK(summarize({5.0, 1.0, 3.0}).median == 3.0);
  CHECK(std::isnan(summarize({}).mean));
}

TEST_CASE("parseAnalyticSurface", "[assessment]")
{
  const AnalyticSurface s = parseAnalyticSurface("sphere:50@1,2,3");
  CHECK(s.kind == AnalyticSurface::Kind::Sphere);
  CHECK(s.signedDistance(Eigen::Vector3d(1, 2, 63)) == Approx(10.0));
  const AnalyticSurface p = parseAnalyticSurface("plane:z=2");
  CHECK(p.signedDistance(Eigen::Vector3d(5, 5, 1)) == Approx(-1.0));
  const AnalyticSurface q = parseAnalyticSurface("plane:0,0,2,4");
  CHECK(q.signedDistance(Eigen::Vector3d(0, 0, 3)) == Approx(1.0));
  CHECK_THROWS_AS(parseAnalyticSurface("cube:3"), std::invalid_argument);
  CHECK_THROWS_AS(parseAnalyticSurface("sphere:-1"), std::invalid_argument);
  CHECK_THROWS_AS(parseAnalyticSurface("plane:1,2"), std::invalid_argument);
}

TEST_CASE("oracle fill: no shape error, full coverage, the paper metric's sampling floor", "[assessment]")
{
  const test::CutSphere s = test::cutSphere();
  REQUIRE(s.cut.removed.size() > 500);
  const Cloud oracle = test::oracleFill(s);
  const Cloud filled = test::filledWith(s, oracle);
  const Assessment a = test::assess(s, filled, analyticSphere(s.radius));

  CHECK(a.points.size() == oracle.size());
  CHECK(a.new_points_from == "order");
  REQUIRE(a.cavities.size() == 3);
  CHECK(a.overall.shape_error.max < 0.01);
  CHECK(a.overall.coverage == 1.0);
  CHECK(a.overall.paper_error.mean > 0.25);
  CHECK(a.overall.paper_error.mean < 0.45);
  CHECK(a.overall.originals_changed == 0);
  CHECK(a.overall.spill == 0);
  CHECK(a.overall.density_ratio == Approx(1.0).margin(0.25));
  for (const CavityAssessment& c : a.cavities) {
    INFO("cavity " << c.id);
    CHECK(c.coverage == 1.0);
    CHECK(c.shape == "disc");
    CHECK(c.new_points > 0);
    CHECK(c.paper_error.mean > 0.2);
    CHECK(c.paper_error.mean < 0.5);
  }
  // AMD from the cut cloud, as crass fill estimates it (the lattice's nearest
  // neighbours are a little closer than its mean spacing).
  CHECK(a.amd > 0.8 * s.spacing);
  CHECK(a.amd < 1.05 * s.spacing);

  // Without the analytic sphere the PCA plane of the nearest removed originals stands
  // in for it; on this curvature it is off by about the sagitta of a neighbourhood.
  const Assessment pca = test::assess(s, filled);
  CHECK(pca.overall.shape_error.mean < 0.03);
  CHECK(pca.overall.paper_error.mean == Approx(a.overall.paper_error.mean).margin(1e-9));
}

TEST_CASE("flat disc fill on the sphere: the shape error is the sagitta", "[assessment]")
{
  const test::CutSphere s = test::cutSphere();
  std::vector<double> rim;
  const Cloud discs = flatDiscs(s, rim);
  const Cloud filled = test::filledWith(s, discs);
  const Assessment a = test::assess(s, filled, analyticSphere(s.radius));
  const Assessment pca = test::assess(s, filled);
  REQUIRE(a.cavities.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    const double R = s.radius;
    const double h = std::sqrt(R * R - rim[k] * rim[k]);
    const double sagitta = (R - h) / a.amd;
    // Mean of R - sqrt(h^2 + rho^2) over the disc, area-uniform.
    const double mean = (R - 2.0 / (3.0 * rim[k] * rim[k]) * (R * R * R - h * h * h)) / a.amd;
    const CavityAssessment& c = a.cavities[k];
    INFO("cavity " << c.id << ": sagitta " << sagitta << " AMD, analytic mean " << mean);
    CHECK(c.shape_error.max == Approx(sagitta).epsilon(0.02));
    CHECK(c.shape_error.mean == Approx(mean).epsilon(0.05));
    CHECK(c.shape_bias == Approx(-mean).epsilon(0.05)); // inside the sphere
    CHECK(pca.cavities[k].shape_error.max == Approx(sagitta).margin(0.05));
  }
}

TEST_CASE("an empty fill covers nothing", "[assessment]")
{
  const test::CutSphere s = test::cutSphere();
  const Assessment a = test::assess(s, s.cut.kept);
  CHECK(a.points.empty());
  CHECK(a.overall.coverage == 0.0);
  CHECK(a.overall.covered == 0);
  CHECK(a.overall.density_ratio == 0.0);
  CHECK(a.overall.paper_error.count == 0);
  CHECK(a.overall.originals_changed == 0);
  for (const CavityAssessment& c : a.cavities)
    CHECK(c.coverage == 0.0);
}

TEST_CASE("a moved or lost original is reported", "[assessment]")
{
  const test::CutSphere s = test::cutSphere();
  const Cloud oracle = test::oracleFill(s);
  Cloud filled = test::filledWith(s, oracle);
  const std::size_t victim = 1234;
  const Eigen::Vector3f n = filled[victim].getNormalVector3fMap();
  const double amd = test::assess(s, filled).amd;
  filled[victim].getVector3fMap() += float(0.5 * amd) * n;
  Assessment a = test::assess(s, filled);
  CHECK(a.overall.originals_changed == 1);
  CHECK(a.overall.originals_moved == 1);
  CHECK(a.overall.originals_missing == 0);
  CHECK(a.overall.displacement.max == Approx(0.5).epsilon(1e-3));
  std::size_t per_cavity = 0;
  for (const CavityAssessment& c : a.cavities)
    per_cavity += c.originals_changed;
  CHECK(per_cavity == 1);

  // With labels, an original slot that holds a new point is missing.
  std::vector<int> labels(filled.size(), -1);
  for (std::size_t i = s.cut.kept.size(); i < filled.size(); ++i)
    labels[i] = 0;
  labels[10] = 3;
  AssessmentInput in;
  in.cut = &s.cut.kept;
  in.filled = &filled;
  in.filled_labels = &labels;
  in.truth = &s.cut.removed;
  in.truth_cavity = &s.cut.removed_cavity;
  a = assessFill(in);
  CHECK(a.new_points_from == "cavity labels");
  CHECK(a.overall.originals_missing == 1);
  CHECK(a.overall.originals_moved == 1);
  CHECK(a.points.size() == oracle.size() + 1);
}

TEST_CASE("new points away from every cavity are spill", "[assessment]")
{
  const test::CutSphere s = test::cutSphere();
  Cloud extra = test::oracleFill(s);
  pcl::PointNormal far;
  far.getVector3fMap() = Eigen::Vector3f(0.0f, 100.0f, 0.0f);
  far.getNormalVector3fMap() = Eigen::Vector3f(0.0f, 1.0f, 0.0f);
  extra.push_back(far);
  const Assessment a = test::assess(s, test::filledWith(s, extra));
  CHECK(a.overall.spill == 1);
  CHECK(a.overall.spill_share == Approx(1.0 / double(extra.size())));
  CHECK(a.overall.spill_distance.max > 10.0);
}

TEST_CASE("assessFill without a cavity list groups the truth by id", "[assessment]")
{
  const test::CutSphere s = test::cutSphere();
  const Cloud filled = test::filledWith(s, test::oracleFill(s));
  AssessmentInput in;
  in.cut = &s.cut.kept;
  in.filled = &filled;
  in.truth = &s.cut.removed;
  in.truth_cavity = &s.cut.removed_cavity;
  const Assessment a = assessFill(in);
  REQUIRE(a.cavities.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(a.cavities[k].id == int(k));
    CHECK(a.cavities[k].removed == s.cut.cavities[k].points);
    // The PCA frame's normal agrees with the cavity's.
    CHECK(a.cavities[k].frame.axes.col(2).dot(s.cut.cavities[k].normal) > 0.99);
  }
  std::vector<int> short_ids(3, 0);
  in.truth_cavity = &short_ids;
  CHECK_THROWS_AS(assessFill(in), std::invalid_argument);
}

TEST_CASE("the table has a row per cavity and an overall row", "[assessment]")
{
  const test::CutSphere s = test::cutSphere();
  const Assessment a = test::assess(s, test::filledWith(s, test::oracleFill(s)));
  const std::string t = formatAssessmentTable(a);
  CHECK(t.find("median") != std::string::npos);
  CHECK(t.find("\nall ") != std::string::npos);
  CHECK(std::count(t.begin(), t.end(), '\n') == 2 + 3 + 1);
}

TEST_CASE("bulges count as off the surface, points beyond the scan as past the rim", "[assessment]")
{
  const test::CutSphere s = test::cutSphere();
  const Cloud oracle = test::oracleFill(s);
  const Assessment clean = test::assess(s, test::filledWith(s, oracle), analyticSphere(s.radius));
  CHECK(clean.overall.off_surface == 0);
  CHECK(clean.overall.off_surface_share == 0.0);
  CHECK(clean.overall.past_rim == 0);

  // Lift the oracle points of cavity 0 by 3 spacings: every one of them is a bulge,
  // above the surface rather than beside it, so none lies past a rim.
  Cloud lifted = oracle;
  std::size_t moved = 0;
  const Eigen::Vector3d top(0, 0, 100);
  for (pcl::PointNormal& p : lifted) {
    const Eigen::Vector3d q = p.getVector3fMap().cast<double>();
    if ((q - top).norm() < 20.0) {
      p.getVector3fMap() = (q * (1.0 + 3.0 * s.spacing / s.radius)).cast<float>();
      ++moved;
    }
  }
  REQUIRE(moved > 50);
  const Assessment bulged = test::assess(s, test::filledWith(s, lifted), analyticSphere(s.radius));
  CHECK(bulged.overall.off_surface == moved);
  CHECK(bulged.overall.off_surface_share == Approx(double(moved) / double(lifted.size())));
  CHECK(bulged.overall.past_rim == 0);
  const auto top_cavity = std::find_if(bulged.cavities.begin(), bulged.cavities.end(),
                                       [](const CavityAssessment& c) { return c.id == 0; });
  REQUIRE(top_cavity != bulged.cavities.end());
  CHECK(top_cavity->off_surface == moved);

  // Points straight out along the normal below the south pole: off the surface, and
  // not past a rim (a closed sphere has none).
  Cloud beyond = oracle;
  for (int k = 0; k < 5; ++k) {
    pcl::PointNormal p;
    p.getVector3fMap() = Eigen::Vector3f(0.0f, 0.0f, -100.0f - 2.0f * float(k + 1));
    p.getNormalVector3fMap() = Eigen::Vector3f(0, 0, -1);
    beyond.push_back(p);
  }
  const Assessment out = test::assess(s, test::filledWith(s, beyond), analyticSphere(s.radius));
  CHECK(out.overall.off_surface == 5);
  CHECK(out.overall.past_rim == 0);
}

TEST_CASE("points beside an open plane's edge lie past its rim", "[assessment]")
{
  // A square hexagonal plane (a partial scan) with one cut disc; new points in the
  // plane beyond its edge are past the rim and on the surface plane (not off it).
  const Cloud plane = makeHexPlane(60.0, 60.0, 1.0);
  ArtificialCavity disc = cavityAt(plane, Eigen::Vector3d(30, 26, 0), CavityShape::Disc, 6.0, 6.0, 1);
  disc.id = 0;
  const ArtificialCut cut = cutArtificialCavities(plane, {disc});
  REQUIRE(cut.removed.size() > 50);
  Cloud filled = cut.kept;
  filled += cut.removed; // a perfect fill
  std::size_t outside = 0;
  for (double x = 70.0; x < 75.0; x += 1.0)
    for (double y = 10.0; y < 20.0; y += 1.0) {
      pcl::PointNormal p;
      p.getVector3fMap() = Eigen::Vector3f(float(x), float(y), 0.0f);
      p.getNormalVector3fMap() = Eigen::Vector3f(0, 0, 1);
      filled.push_back(p);
      ++outside;
    }
  AssessmentInput in;
  in.cut = &cut.kept;
  in.filled = &filled;
  in.truth = &cut.removed;
  in.truth_cavity = &cut.removed_cavity;
  const Assessment a = assessFill(in, AssessmentParameters());
  CHECK(a.overall.past_rim == outside); // 10 to 14 spacings beyond the edge
  CHECK(a.overall.off_surface == 0);
}

namespace {

/// A hexagonal plane (spacing 1, normals +z) with a disc cavity of radius 8 at its
/// middle, cut: the truth and the rim are known exactly.
struct CutPlane {
  Cloud complete;
  ArtificialCut cut;
};

CutPlane
cutPlane()
{
  CutPlane s;
  s.complete = makeHexPlane(60.0, 60.0, 1.0);
  ArtificialCavity c = cavityAt(s.complete, Eigen::Vector3d(30.0, 30.0, 0.0), CavityShape::Disc, 8.0, 0.0, 1);
  c.id = 0;
  s.cut = cutArtificialCavities(s.complete, {c});
  return s;
}

Assessment
assessPlane(const CutPlane& s,
            const Cloud& extra,
            AssessmentParameters p = AssessmentParameters(),
            const SurfaceMesh& mesh = SurfaceMesh())
{
  Cloud filled = s.cut.kept;
  filled += extra;
  p.amd = 1.0;
  return test::assessCut(s.cut, filled, p, mesh);
}

/// The removed originals moved along z by `dz` and their normals tilted by `tilt`
/// radians about x.
Cloud
movedTruth(const CutPlane& s, double dz, double tilt)
{
  Cloud out = s.cut.removed;
  for (pcl::PointNormal& p : out) {
    p.z += static_cast<float>(dz);
    p.normal_x = 0.0f;
    p.normal_y = static_cast<float>(std::sin(tilt));
    p.normal_z = static_cast<float>(std::cos(tilt));
  }
  return out;
}

} // namespace

TEST_CASE("summarize: the 95th percentile interpolates between ranks", "[assessment]")
{
  std::vector<double> v;
  for (int k = 0; k <= 100; ++k)
    v.push_back(double(100 - k));
  CHECK(summarize(v).p95 == Approx(95.0));
  CHECK(summarize({1.0, 2.0}).p95 == Approx(1.95));
  CHECK(summarize({7.0}).p95 == 7.0);
  CHECK(std::isnan(summarize({}).p95));
}

TEST_CASE("parseAnalyticSurface: sphere with the radius last, cylinders", "[assessment]")
{
  const AnalyticSurface s = parseAnalyticSurface("sphere:1,2,3,50");
  CHECK(s.kind == AnalyticSurface::Kind::Sphere);
  CHECK(s.radius == 50.0);
  CHECK(s.signedDistance(Eigen::Vector3d(1, 2, 63)) == Approx(10.0));

  const AnalyticSurface z = parseAnalyticSurface("cylinder:10");
  CHECK(z.kind == AnalyticSurface::Kind::Cylinder);
  CHECK(z.signedDistance(Eigen::Vector3d(3, 4, 1000)) == Approx(-5.0));
  CHECK(z.signedDistance(Eigen::Vector3d(0, 12, -7)) == Approx(2.0));
  CHECK((z.normalAt(Eigen::Vector3d(0, 12, -7)) - Eigen::Vector3d(0, 1, 0)).norm() < 1e-12);

  // Axis along x through (0, 5, 5): the distance ignores x.
  const AnalyticSurface x = parseAnalyticSurface("cylinder:0,5,5,2,0,0,3");
  CHECK(x.signedDistance(Eigen::Vector3d(42, 5, 9)) == Approx(1.0));
  CHECK(x.axis.isApprox(Eigen::Vector3d::UnitX()));
  const AnalyticSurface at = parseAnalyticSurface("cylinder:3@0,5,5,1,0,0");
  CHECK(at.signedDistance(Eigen::Vector3d(-8, 5, 9)) == Approx(1.0));
  CHECK(parseAnalyticSurface("cylinder:3@0,5,5").axis.isApprox(Eigen::Vector3d::UnitZ()));

  CHECK_THROWS_AS(parseAnalyticSurface("cylinder:"), std::invalid_argument);
  CHECK_THROWS_AS(parseAnalyticSurface("cylinder:1,2,3"), std::invalid_argument);
  CHECK_THROWS_AS(parseAnalyticSurface("cylinder:0,0,0,0,0,0,3"), std::invalid_argument);
  CHECK_THROWS_AS(parseAnalyticSurface("sphere:1,2,3,4,5"), std::invalid_argument);
  CHECK_THROWS_AS(parseAnalyticSurface("sphere:0,0,0,-4"), std::invalid_argument);
}

TEST_CASE("shape error: a fill 0.5 AMD off the plane scores 0.5 by every reference", "[assessment]")
{
  const CutPlane s = cutPlane();
  REQUIRE(s.cut.removed.size() > 150);
  const Cloud fill = movedTruth(s, 0.5, 0.0);

  AssessmentParameters analytic;
  analytic.analytic = parseAnalyticSurface("plane:z=0");
  // Two triangles covering the plane, wound so their normal is +z.
  Cloud corners;
  for (const auto& [x, y] : std::vector<std::pair<float, float>>{{-1, -1}, {61, -1}, {61, 61}, {-1, 61}}) {
    pcl::PointNormal q;
    q.x = x;
    q.y = y;
    q.z = 0.0f;
    corners.push_back(q);
  }
  const std::vector<MeshTriangle> triangles{{0, 1, 2}, {0, 2, 3}};
  SurfaceMesh mesh;
  mesh.vertices = &corners;
  mesh.triangles = &triangles;

  const Assessment by_plane = assessPlane(s, fill, analytic);
  const Assessment by_pca = assessPlane(s, fill);
  const Assessment by_mesh = assessPlane(s, fill, AssessmentParameters(), mesh);
  CHECK(by_mesh.shape_reference == "mesh of 2 triangles");
  for (const Assessment* a : {&by_plane, &by_pca, &by_mesh}) {
    INFO(a->shape_reference);
    CHECK(a->overall.shape_error.mean == Approx(0.5).margin(1e-5));
    CHECK(a->overall.shape_error.median == Approx(0.5).margin(1e-5));
    CHECK(a->overall.shape_error.p95 == Approx(0.5).margin(1e-5));
    CHECK(a->overall.shape_bias == Approx(0.5).margin(1e-5));
    CHECK(a->shape_error_cavity_median == Approx(0.5).margin(1e-5));
    CHECK(a->shape_cavities == 1);
  }
}

TEST_CASE("shape error: the per-cavity median is over each cavity's mean", "[assessment]")
{
  // Three cavities filled 0.1, 0.2 and 0.6 AMD off the sphere.
  const test::CutSphere s = test::cutSphere();
  Cloud fill = s.cut.removed;
  for (std::size_t i = 0; i < fill.size(); ++i) {
    const double off = std::vector<double>{0.1, 0.2, 0.6}[std::size_t(s.cut.removed_cavity[i])];
    const Eigen::Vector3f n = fill[i].getNormalVector3fMap();
    fill[i].getVector3fMap() += float(off * s.spacing) * n;
  }
  AssessmentParameters p;
  p.analytic = parseAnalyticSurface("sphere:0,0,0,100");
  p.amd = s.spacing;
  const Assessment a = test::assess(s, test::filledWith(s, fill), p);
  REQUIRE(a.cavities.size() == 3);
  CHECK(a.cavities[2].shape_error.mean == Approx(0.6).margin(1e-3));
  CHECK(a.shape_cavities == 3);
  CHECK(a.shape_error_cavity_median == Approx(0.2).margin(1e-3));
}

TEST_CASE("sampling density: 1 at the scan's own sampling, whatever the coverage", "[assessment]")
{
  const CutPlane s = cutPlane();
  // The removed originals themselves: the scan's own sampling of the hole.
  const Assessment own = assessPlane(s, s.cut.removed);
  CHECK(own.overall.coverage == 1.0);
  CHECK(own.overall.sampling_density == Approx(1.0));

  // Half the hole at the same sampling: the count ratio halves, the density does not.
  Cloud half;
  for (const pcl::PointNormal& p : s.cut.removed)
    if (p.x < 30.0f)
      half.push_back(p);
  const Assessment part = assessPlane(s, half);
  CHECK(part.overall.coverage < 0.75);
  CHECK(part.overall.density_ratio < 0.6);
  // Not exactly 1: the covered removed originals reach 1 AMD past the fill's straight
  // edge, a band of 16 of the half disc's 100 AMD^2.
  CHECK(part.overall.sampling_density == Approx(1.0).margin(0.2));

  // Twice as dense: the originals and the same moved by half a spacing.
  Cloud twice = s.cut.removed;
  for (pcl::PointNormal p : s.cut.removed) {
    p.x += 0.5f;
    twice.push_back(p);
  }
  CHECK(assessPlane(s, twice).overall.sampling_density == Approx(2.0).margin(0.1));
  CHECK(assessPlane(s, Cloud()).overall.sampling_density == 0.0);
}

TEST_CASE("normal jump: normals tilted by 10 degrees jump 10 degrees at the rim", "[assessment]")
{
  const CutPlane s = cutPlane();
  const double tilt = 10.0 * EIGEN_PI / 180.0;
  const Assessment a = assessPlane(s, movedTruth(s, 0.0, tilt));
  // The rim: a ring of kept points around the radius-8 disc, 2 AMD wide.
  CHECK(a.overall.rim_points > 80);
  CHECK(a.overall.rim_points < 160);
  REQUIRE(a.overall.normal_jump.count > 30);
  CHECK(a.overall.normal_jump.median == Approx(10.0).margin(1e-3));
  CHECK(a.overall.normal_jump.max == Approx(10.0).margin(1e-3));
  CHECK(a.normal_jump_cavity_median == Approx(10.0).margin(1e-3));
  // Only points near the rim count: the middle of the disc is more than 2 AMD away.
  CHECK(a.overall.normal_jump.count < a.points.size());
  for (const NewPointError& e : a.points)
    if ((e.position.head<2>() - Eigen::Vector2d(30.0, 30.0)).norm() < 4.0)
      CHECK(std::isnan(e.normal_jump));

  // Flipped normals are the same surface: the angle is unoriented.
  const Assessment flipped = assessPlane(s, movedTruth(s, 0.0, EIGEN_PI - tilt));
  CHECK(flipped.overall.normal_jump.median == Approx(10.0).margin(1e-3));
  // Without normals in the cut, the rim's PCA normal (+z here) stands in.
  CutPlane bare = s;
  for (pcl::PointNormal& p : bare.cut.kept)
    p.normal_x = p.normal_y = p.normal_z = std::numeric_limits<float>::quiet_NaN();
  CHECK(assessPlane(bare, movedTruth(s, 0.0, tilt)).overall.normal_jump.median == Approx(10.0).margin(1e-3));
}

TEST_CASE("shape error against an analytic cylinder", "[assessment]")
{
  const Cloud complete = makeCylinder(40000, 20.0, 80.0);
  // About the lattice's step: 40000 points on 2 pi 20 x 80 at sqrt(3)/2 d^2 each.
  const double amd = std::sqrt(2.0 * EIGEN_PI * 20.0 * 80.0 / (40000.0 * std::sqrt(3.0) / 2.0));
  ArtificialCavity c = cavityAt(complete, Eigen::Vector3d(20.0, 0.0, 0.0), CavityShape::Disc, 8.0 * amd, 0.0, 1);
  c.id = 0;
  const ArtificialCut cut = cutArtificialCavities(complete, {c});
  REQUIRE(cut.removed.size() > 150);
  // The truth pushed out radially by 0.25 AMD.
  Cloud fill = cut.removed;
  for (pcl::PointNormal& p : fill)
    p.getVector3fMap() += float(0.25 * amd) * p.getNormalVector3fMap();
  Cloud filled = cut.kept;
  filled += fill;
  AssessmentInput in;
  in.cut = &cut.kept;
  in.filled = &filled;
  in.truth = &cut.removed;
  in.truth_cavity = &cut.removed_cavity;
  AssessmentParameters p;
  p.amd = amd;
  p.analytic = parseAnalyticSurface("cylinder:20");
  const Assessment a = assessFill(in, p);
  CHECK(a.overall.shape_error.mean == Approx(0.25).margin(1e-4));
  CHECK(a.overall.shape_bias == Approx(0.25).margin(1e-4));
  CHECK(a.overall.coverage == 1.0);
}
