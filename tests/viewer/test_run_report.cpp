#include "viewer_fixture.h"

#include <crass/viewer/run_report.h>

#include <catch2/catch.hpp>

#include <fstream>

TEST_CASE("loadRunReport reads the report crass writes", "[run_report]")
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  const crass::RunReport r = crass::loadRunReport(demo.report);
  CHECK(r.input == demo.scan);
  CHECK(r.maps == demo.maps);
  CHECK(r.cloud == demo.filled);
  CHECK(r.amd == Approx(0.95).epsilon(0.1)); // the sphere is sampled at about unit spacing
  REQUIRE(r.wedge_angle_threshold);
  CHECK(*r.wedge_angle_threshold == Approx(0.48 * EIGEN_PI));
  REQUIRE(r.distance_threshold);
  CHECK(*r.distance_threshold == Approx(0.3 * r.amd));
  REQUIRE(r.cavities.size() >= demo.cavities_cut);
  std::size_t filled = 0;
  for (std::size_t k = 0; k < r.cavities.size(); ++k) {
    const crass::CavityReport& c = r.cavities[k];
    CHECK(c.id == int(k));
    CHECK(c.boundary_points > 0);
    CHECK(c.centroid.allFinite());
    if (c.status == crass::CavityStatus::Filled) {
      ++filled;
      CHECK(c.points_added > 0);
      CHECK(c.closed);
      CHECK(c.degree_u >= 1); // chosen per cavity
      CHECK(c.degree_u <= 5);
    }
    else
      CHECK(!c.detail.empty());
  }
  CHECK(filled == demo.cavities_cut);
}

TEST_CASE("status names round-trip, bad reports are refused naming the file", "[run_report]")
{
  // Every status, the outer rim and the opening of the robust method included.
  for (crass::CavityStatus s : crass::kCavityStatuses)
    CHECK(crass::cavityStatusFromString(crass::toString(s)) == s);
  CHECK(crass::cavityStatusFromString("outer_rim") == crass::CavityStatus::OuterRim);
  CHECK(crass::cavityStatusFromString("opening") == crass::CavityStatus::Opening);
  CHECK(!crass::cavityStatusFromString("bogus"));

  crass::test::TempDir dir;
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.file(name)) << text;
    return dir.file(name);
  };
  for (const std::string& path : {dir.file("missing.json"), write("broken.json", "{\"cavities\": [ {\"id\": 1,"),
                                  write("other.json", "{\"points\": 3}")}) {
    try {
      crass::loadRunReport(path);
      FAIL("no error for " << path);
    }
    catch (const crass::IoError& e) {
      CHECK(std::string(e.what()).find(path) == 0);
    }
  }
  // A newer status reads as skipped, with its name kept; null (NaN) numbers are 0.
  const crass::RunReport r = crass::loadRunReport(
      write("new.json", "{\"cavities\": [{\"id\": 4, \"status\": \"merged\", \"diameter\": null}]}"));
  REQUIRE(r.cavities.size() == 1);
  CHECK(r.cavities[0].id == 4);
  CHECK(r.cavities[0].status == crass::CavityStatus::Skipped);
  CHECK(r.cavities[0].detail.find("merged") != std::string::npos);
  CHECK(!r.wedge_angle_threshold);
}
