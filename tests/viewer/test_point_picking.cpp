#include "viewer_fixture.h"

#include <crass/viewer/point_picking.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <limits>

TEST_CASE("the nearest point of a picked location, and what picking prints", "[picking]")
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  crass::ViewerInputs in;
  in.cloud = demo.scan;
  in.maps = demo.maps;
  in.report = demo.report;
  in.filled = demo.filled;
  const crass::ViewerData data = crass::loadViewerData(in);
  const crass::PointLocator locator(data);

  // A boundary point of a filled cavity, slightly off its position.
  const crass::ViewerCavity& c = data.cavities.front();
  const std::size_t i = static_cast<std::size_t>(c.points.front());
  const Eigen::Vector3d at = data.cloud->at(i).getVector3fMap().cast<double>() + 0.05 * Eigen::Vector3d::UnitX();
  const crass::PickResult hit = locator.nearest(at, false);
  REQUIRE(hit.found);
  CHECK(!hit.patch);
  CHECK(hit.index == i);
  CHECK(hit.distance == Approx(0.05).margin(1e-6));
  const std::string text = crass::describePick(hit, data);
  INFO(text);
  CHECK(text.find("point " + std::to_string(i) + " (") == 0);
  CHECK(text.find("alpha_max ") != std::string::npos);
  CHECK(text.find(" pi)") != std::string::npos);
  CHECK(text.find("centroid offset ") != std::string::npos);
  CHECK(text.find(" amd)") != std::string::npos);
  CHECK(text.find(", boundary") != std::string::npos);
  // "(status" then ")" or ", kind)" once reports carry kinds.
  CHECK(text.find("cavity " + std::to_string(c.report.id) + " (" + crass::toString(c.report.status)) !=
        std::string::npos);

  // At the centre of a filled cavity the nearest point is a patch point, when patches
  // count.
  const crass::ViewerCavity* filled = nullptr;
  for (const crass::ViewerCavity& v : data.cavities)
    if (v.filled())
      filled = &v;
  REQUIRE(filled);
  const crass::PickResult patch = locator.nearest(filled->centre, true);
  REQUIRE(patch.found);
  CHECK(patch.patch);
  CHECK(data.patch_cavity[patch.index] == filled->report.id);
  CHECK(crass::describePick(patch, data).find("patch point ") == 0);
  CHECK(!locator.nearest(filled->centre, false).patch);
  CHECK(crass::describePick(crass::PickResult(), data) == "nothing picked");
}

TEST_CASE("picking prints the robust test's maps and the cavity's kind", "[picking]")
{
  crass::ViewerInputs in;
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  in.cloud = demo.scan;
  in.maps = crass::test::demoRobustMaps().path;
  in.report = demo.report;
  crass::ViewerData data = crass::loadViewerData(in);
  REQUIRE(!data.strength.empty());
  const crass::PointLocator locator(data);

  // A strong point of a cavity, whose report says it is a hole.
  crass::ViewerCavity& c = data.cavities.front();
  c.kind = "hole";
  const std::size_t i = static_cast<std::size_t>(c.points.front());
  REQUIRE(data.strength[i] == 2);
  const crass::PickResult hit = locator.nearest(data.cloud->at(i).getVector3fMap().cast<double>(), false);
  REQUIRE(hit.index == i);
  std::string text = crass::describePick(hit, data);
  INFO(text);
  char expected[64];
  std::snprintf(expected, sizeof expected, ", empty circle %.3g h", data.empty_circle[i]);
  CHECK(text.find(expected) != std::string::npos);
  CHECK(text.find(", local spacing ") != std::string::npos);
  CHECK(text.find(" amd), boundary, strength strong") != std::string::npos);
  CHECK(text.find("cavity " + std::to_string(c.report.id) + " (" + crass::toString(c.report.status) + ", hole)") !=
        std::string::npos);

  // Not computed, an unknown strength, and maps without them.
  data.empty_circle[i] = std::numeric_limits<float>::quiet_NaN();
  data.strength[i] = 9;
  text = crass::describePick(hit, data);
  CHECK(text.find("empty circle not computed") != std::string::npos);
  CHECK(text.find("strength 9 (unknown)") != std::string::npos);
  data.empty_circle.clear();
  data.local_spacing.clear();
  data.strength.clear();
  text = crass::describePick(hit, data);
  CHECK(text.find("empty circle") == std::string::npos);
  CHECK(text.find("spacing") == std::string::npos);
  CHECK(text.find("strength") == std::string::npos);
  CHECK(text.find(", boundary") != std::string::npos);
}
