#include "fixtures.h"

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/synthetic.h>

#include <catch2/catch.hpp>

#include <set>

using namespace crass;
using crass::test::Cloud;

namespace {

/// Two hexagonal planes `gap` apart, the lower one at z = 0; normals +z on top, and
/// -z (a thin shell) or +z (two stacked sheets) below.
Cloud
twoSheets(double gap, bool shell)
{
  Cloud top = makeHexPlane(60.0, 60.0, 1.0);
  Cloud bottom = top;
  for (auto& p : top)
    p.z = float(gap);
  if (shell)
    for (auto& p : bottom)
      p.normal_z = -1.0f;
  top += bottom;
  return top;
}

std::size_t
total(const std::vector<ArtificialCavity>& cavities)
{
  std::size_t n = 0;
  for (const auto& c : cavities)
    n += c.points;
  return n;
}

} // namespace

TEST_CASE("cutArtificialCavities: removed + kept == input, in order", "[artificial_cavities]")
{
  const test::CutSphere s = test::cutSphere();
  const ArtificialCut& cut = s.cut;
  CHECK(cut.kept.size() + cut.removed.size() == s.complete.size());
  CHECK(cut.removed.size() == total(cut.cavities));
  CHECK(cut.removed_cavity.size() == cut.removed.size());
  REQUIRE(cut.point_cavity.size() == s.complete.size());
  std::size_t k = 0;
  std::size_t r = 0;
  for (std::size_t i = 0; i < s.complete.size(); ++i) {
    const auto& p = cut.point_cavity[i] < 0 ? cut.kept[k++] : cut.removed[r++];
    REQUIRE(p.getVector3fMap() == s.complete[i].getVector3fMap());
  }
  // About pi r^2 worth of points each (projected disc of radius 8 spacings).
  for (const ArtificialCavity& c : cut.cavities)
    CHECK(double(c.points) == Approx(EIGEN_PI * 64.0 / (std::sqrt(3.0) / 2.0)).epsilon(0.1));
}

TEST_CASE("cutArtificialCavities never crosses to the far side of a thin shell", "[artificial_cavities]")
{
  for (bool shell : {true, false}) {
    INFO((shell ? "opposite normals" : "stacked sheets, same normals"));
    const Cloud sheets = twoSheets(2.0, shell);
    ArtificialCavity c = cavityAt(sheets, Eigen::Vector3d(30, 30, 2), CavityShape::Disc, 10.0, 0.0, 1);
    const ArtificialCut cut = cutArtificialCavities(sheets, {c});
    REQUIRE(cut.removed.size() > 300);
    for (const auto& p : cut.removed)
      REQUIRE(p.z == 2.0f);
    CHECK(cut.kept.size() + cut.removed.size() == sheets.size());
  }
}

TEST_CASE("cutArtificialCavities keeps the far hemisphere of a sphere", "[artificial_cavities]")
{
  const Cloud sphere = makeSphere(20000, 10.0);
  // An outline wider than the sphere: only the facing half may go.
  const ArtificialCavity c = cavityAt(sphere, Eigen::Vector3d(0, 0, 10), CavityShape::Disc, 30.0, 0.0, 1);
  const ArtificialCut cut = cutArtificialCavities(sphere, {c});
  CHECK(cut.removed.size() > 9000);
  for (const auto& p : cut.removed)
    REQUIRE(p.getNormalVector3fMap().cast<double>().dot(c.normal) > 0.0);
}

TEST_CASE("ellipses, blobs and random cavities", "[artificial_cavities]")
{
  const Cloud plane = makeHexPlane(200.0, 200.0, 1.0);
  const double per_point = std::sqrt(3.0) / 2.0;
  SECTION("an ellipse removes pi a b of area")
  {
    const ArtificialCavity c = cavityAt(plane, Eigen::Vector3d(100, 100, 0), CavityShape::Ellipse, 20.0, 8.0, 1);
    CHECK(c.reach() == 20.0);
    CHECK(c.contains(19.0, 0.0));
    CHECK_FALSE(c.contains(0.0, 9.0));
    const ArtificialCut cut = cutArtificialCavities(plane, {c});
    CHECK(double(cut.removed.size()) == Approx(EIGEN_PI * 20.0 * 8.0 / per_point).epsilon(0.05));
  }
  SECTION("a blob stays within its reach")
  {
    const ArtificialCavity c = cavityAt(plane, Eigen::Vector3d(100, 100, 0), CavityShape::Blob, 15.0, 0.0, 7);
    REQUIRE(c.harmonics.size() == 3);
    CHECK(c.reach() <= 15.0 * 1.3 + 1e-9);
    const ArtificialCut cut = cutArtificialCavities(plane, {c});
    for (const auto& p : cut.removed)
      REQUIRE(Eigen::Vector2d(p.x - c.centre.x(), p.y - c.centre.y()).norm() <= c.reach() + 1e-4);
    CHECK(double(cut.removed.size()) == Approx(EIGEN_PI * 225.0 / per_point).epsilon(0.25));
  }
  SECTION("random cavities do not overlap and are deterministic")
  {
    RandomCavityOptions o;
    o.count = 8;
    o.min_radius = 5.0;
    o.max_radius = 12.0;
    o.gap = 10.0;
    o.seed = 5;
    const auto cavities = randomArtificialCavities(plane, o);
    REQUIRE(cavities.size() == 8);
    std::set<CavityShape> shapes;
    for (std::size_t i = 0; i < cavities.size(); ++i) {
      CHECK(cavities[i].id == int(i));
      shapes.insert(cavities[i].shape);
      for (std::size_t j = 0; j < i; ++j)
        CHECK((cavities[i].centre - cavities[j].centre).norm() >= cavities[i].reach() + cavities[j].reach() + 10.0);
    }
    CHECK(shapes.size() == 3);
    const auto again = randomArtificialCavities(plane, o);
    CHECK(again[3].centre == cavities[3].centre);
    const ArtificialCut cut = cutArtificialCavities(plane, cavities);
    CHECK(cut.kept.size() + cut.removed.size() == plane.size());
    for (const auto& c : cut.cavities)
      CHECK(c.points > 0);
  }
}

TEST_CASE("cavity shapes by name", "[artificial_cavities]")
{
  for (CavityShape s : {CavityShape::Disc, CavityShape::Ellipse, CavityShape::Blob})
    CHECK(cavityShapeFromString(toString(s)) == s);
  CHECK_THROWS_AS(cavityShapeFromString("square"), std::invalid_argument);
}
