#include <crass/viewer/viewer_options.h>

#include <catch2/catch.hpp>

namespace {

crass::ViewerOptions
parse(std::vector<std::string> args)
{
  return crass::parseViewerOptions(args);
}

} // namespace

TEST_CASE("crass-view options: modes and values", "[options]")
{
  const auto o = parse(
      {"scan.ply", "--maps",          "m.ply",   "--report", "r.json",        "--filled",    "f.ply", "--screenshot",
       "out.png",  "--size",          "640x480", "--camera", "cavity:3",      "--layer",     "alpha", "cavities",
       "--layer",  "skipped,patches", "--up",    "z",        "--alpha-range", "0.25pi:1.5pi"});
  CHECK(o.cloud == "scan.ply");
  CHECK(!o.pipelineMode());
  CHECK(o.maps == "m.ply");
  CHECK(o.report == "r.json");
  CHECK(o.filled == "f.ply");
  CHECK(o.screenshot == "out.png");
  CHECK(o.width == 640);
  CHECK(o.height == 480);
  REQUIRE(o.camera);
  CHECK(o.camera->cavity == 3);
  CHECK(o.layers == std::vector<crass::Layer>{crass::Layer::Alpha, crass::Layer::Cavities, crass::Layer::Skipped,
                                              crass::Layer::Patches});
  CHECK(o.up_axis == 2);
  REQUIRE(o.alpha_range);
  CHECK(o.alpha_range->min == Approx(0.25 * EIGEN_PI));
  CHECK(o.alpha_range->max == Approx(1.5 * EIGEN_PI));
  CHECK(o.labels == crass::LabelMode::Filled); // the default
  CHECK(!o.circle_range);

  const auto r = parse({"scan.ply", "--maps", "m.ply", "--layer", "strength", "empty_circle", "spacing", "--labels",
                        "all", "--camera", "bottom", "--circle-range", "0.5:4", "--spacing-range", "0.25:2"});
  CHECK(r.layers == std::vector<crass::Layer>{crass::Layer::Strength, crass::Layer::Circle, crass::Layer::Spacing});
  CHECK(r.labels == crass::LabelMode::All);
  REQUIRE(r.camera);
  CHECK(r.camera->preset == crass::CameraPreset::Bottom);
  REQUIRE(r.circle_range);
  CHECK(r.circle_range->min == 0.5);
  CHECK(r.circle_range->max == 4.0);
  REQUIRE(r.spacing_range);
  CHECK(r.spacing_range->max == 2.0);
  CHECK(parse({"a.ply", "--labels", "none"}).labels == crass::LabelMode::None);
  CHECK(crass::viewerUsage().find("--labels filled|all|none") != std::string::npos);

  // --layer stops at the first word that is not a layer: here the CLOUD.
  const auto p = parse({"--layer", "alpha", "scan.ply", "--config", "c.yaml", "--set", "fill.degree=3", "--set",
                        "amd.seed=1", "--threads", "2"});
  CHECK(p.cloud == "scan.ply");
  CHECK(p.pipelineMode());
  CHECK(p.config == "c.yaml");
  CHECK(p.sets == std::vector<std::string>{"fill.degree=3", "amd.seed=1"});
  CHECK(p.threads == 2);
  CHECK(p.layers == std::vector<crass::Layer>{crass::Layer::Alpha});
  CHECK(parse({"--help"}).help);
  CHECK(crass::viewerUsage().find("--screenshot") != std::string::npos);
}

TEST_CASE("crass-view options: mistakes are usage errors", "[options]")
{
  using Args = std::vector<std::string>;
  for (const Args& bad : {Args{},
                          Args{"a.ply", "b.ply"},
                          Args{"a.ply", "--maps"},
                          Args{"a.ply", "--bogus", "1"},
                          Args{"a.ply", "--maps", "m.ply", "--config", "c.yaml"},
                          Args{"a.ply", "--report", "r.json"},
                          Args{"a.ply", "--maps", "m.ply", "--set", "fill.degree=3"},
                          Args{"a.ply", "--size", "640"},
                          Args{"a.ply", "--size", "0x480"},
                          Args{"a.ply", "--size", "64x"},
                          Args{"a.ply", "--camera", "diagonal"},
                          Args{"a.ply", "--layer", "nope"},
                          Args{"a.ply", "--layer", "alpha,"},
                          Args{"a.ply", "--up", "w"},
                          Args{"a.ply", "--point-size", "0"},
                          Args{"a.ply", "--alpha-range", "2:1"},
                          Args{"a.ply", "--alpha-range", "x:1"},
                          Args{"a.ply", "--threads", "-1"},
                          Args{"a.ply", "--labels", "some"},
                          Args{"a.ply", "--labels"},
                          Args{"a.ply", "--circle-range", "3:1"},
                          Args{"a.ply", "--spacing-range", "1pi:2pi"}})
    CHECK_THROWS_AS(crass::parseViewerOptions(bad), crass::UsageError);
}
