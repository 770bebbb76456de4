#include "cli_fixture.h"

#include <catch2/catch.hpp>

#include <filesystem>

using crass::test::Sandbox;

namespace {

void
checkMeasures(const YAML::Node& node)
{
  for (const char* key : {"coverage", "density_ratio", "spill", "originals_changed", "paper_error", "shape_error"}) {
    INFO(key);
    REQUIRE(node[key]);
    for (const char* stat : {"min", "max", "mean", "median"})
      CHECK(node[key][stat]);
  }
}

} // namespace

TEST_CASE("crass synth, cut, fill and assess chained on a small sphere", "[cli][assess]")
{
  Sandbox box;
  auto r = box.crass("synth sphere -o sphere.ply --points 30000");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("30000 points") != std::string::npos);

  r = box.crass("cut sphere.ply -o cut.ply --truth truth.ply --cavities cavities.json --random 3 "
                "--radius 5amd:7amd --seed 4");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const crass::LoadedCloud cut = crass::loadCloud(box.path("cut.ply"));
  const crass::LoadedCloud truth = crass::loadCloud(box.path("truth.ply"));
  CHECK(cut.cloud->size() + truth.cloud->size() == 30000);
  CHECK(truth.has_normals);
  REQUIRE(truth.cavity.size() == truth.cloud->size());
  const YAML::Node list = YAML::LoadFile(box.path("cavities.json"));
  REQUIRE(list["cavities"].size() == 3);
  std::size_t listed = 0;
  for (const YAML::Node& c : list["cavities"]) {
    listed += c["points"].as<std::size_t>();
    CHECK(c["centre"].size() == 3);
    CHECK(c["radii"].size() == 2);
  }
  CHECK(listed == truth.cloud->size());

  r = box.crass("fill cut.ply -o filled.ply --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);

  r = box.crass("assess --cut cut.ply --truth truth.ply --cavities cavities.json --filled filled.ply "
                "--json report.json --analytic sphere:100");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("median") != std::string::npos);
  const YAML::Node report = YAML::LoadFile(box.path("report.json"));
  checkMeasures(report);
  REQUIRE(report["cavities"].size() == 3);
  for (const YAML::Node& c : report["cavities"])
    checkMeasures(c);
  CHECK(report["new_points_from"].as<std::string>() == "cavity labels");
  CHECK(report["coverage"]["value"].as<double>() > 0.9);
  CHECK(report["paper_error"]["mean"].as<double>() < 1.0);
  CHECK(report["shape_error"]["mean"].as<double>() < 0.5);
  CHECK(report["originals_changed"]["count"].as<int>() == 0);
  CHECK(report["density_ratio"]["value"].as<double>() > 0.5);

  // Without the cavity list the truth's groups are the cavities.
  r = box.crass("assess --cut cut.ply --truth truth.ply --filled filled.ply --json plain.json --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node plain = YAML::LoadFile(box.path("plain.json"));
  CHECK(plain["cavities"].size() == 3);
  CHECK(plain["coverage"]["value"].as<double>() == report["coverage"]["value"].as<double>());

  // The cut itself as the "fill": nothing covered.
  r = box.crass("assess --cut cut.ply --truth truth.ply --filled cut.ply --json empty.json --quiet");
  REQUIRE(r.status == 0);
  CHECK(YAML::LoadFile(box.path("empty.json"))["coverage"]["value"].as<double>() == 0.0);
}

TEST_CASE("crass cut --at removes the facing sheet around given centres", "[cli][assess]")
{
  Sandbox box;
  REQUIRE(box.crass("synth plane -o plane.xyz --points 20000 --quiet").status == 0);
  const auto r = box.crass("cut plane.xyz -o cut.pcd --truth truth.ply --cavities c.json --at 40,40,0:8 "
                           "--at 90,60,0:10,5 --at 50,100,0:9:blob --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node list = YAML::LoadFile(box.path("c.json"));
  REQUIRE(list["cavities"].size() == 3);
  CHECK(list["cavities"][0]["shape"].as<std::string>() == "disc");
  CHECK(list["cavities"][1]["shape"].as<std::string>() == "ellipse");
  CHECK(list["cavities"][2]["shape"].as<std::string>() == "blob");
  const crass::LoadedCloud truth = crass::loadCloud(box.path("truth.ply"));
  const crass::LoadedCloud cut = crass::loadCloud(box.path("cut.pcd"));
  CHECK(truth.cloud->size() + cut.cloud->size() == crass::loadCloud(box.path("plane.xyz")).cloud->size());
  CHECK(double(truth.cloud->size()) > 0.8 * (64.0 + 50.0 + 81.0) * EIGEN_PI / 0.866);
}

TEST_CASE("crass synth body writes a closed torso with normals", "[cli][assess]")
{
  Sandbox box;
  const auto r = box.crass("synth body -o body.ply --points 20000 --relax 4 --noise 0.25 --seed 2");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("landmark navel") != std::string::npos);
  const crass::LoadedCloud body = crass::loadCloud(box.path("body.ply"));
  CHECK(body.cloud->size() == 20000);
  CHECK(body.has_normals);
}

TEST_CASE("crass assess --plots writes PNG files", "[cli][assess]")
{
  Sandbox box;
  REQUIRE(box.crass("synth sphere -o s.ply --points 30000 --quiet").status == 0);
  REQUIRE(box.crass("cut s.ply -o cut.ply --truth t.ply --cavities c.json --at 0,0,100:12 --quiet").status == 0);
  REQUIRE(box.crass("fill cut.ply -o f.ply --quiet").status == 0);
  const auto r = box.crass("assess --cut cut.ply --truth t.ply --filled f.ply --plots plots --quiet");
  if (r.status != 0 && r.output.find("X display") != std::string::npos) {
    WARN("skipped: " << r.output);
    return;
  }
  if (r.status == 2 && r.output.find("without VTK") != std::string::npos) {
    WARN("skipped: " << r.output);
    return;
  }
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (const char* png : {"overall_histogram.png", "overall_map.png", "cavity_0_histogram.png", "cavity_0_map.png"}) {
    INFO(png);
    REQUIRE(box.exists(std::string("plots/") + png));
    CHECK(std::filesystem::file_size(box.path(std::string("plots/") + png)) > 1000);
  }
}

TEST_CASE("crass synth, cut and assess reject bad usage", "[cli][assess]")
{
  Sandbox box;
  CHECK(box.crass("synth cube -o x.ply").status == 2);
  CHECK(box.crass("synth sphere").status == 2);
  REQUIRE(box.crass("synth sphere -o s.ply --points 5000 --quiet").status == 0);
  CHECK(box.crass("cut s.ply -o c.ply --truth t.ply --cavities c.json").status == 2);
  CHECK(box.crass("cut s.ply -o c.ply --truth t.ply --cavities c.json --at 1,2:3").status == 2);
  CHECK(box.crass("cut s.ply -o c.ply --truth t.ply --cavities c.json --random 2").status == 2);
  CHECK(box.crass("assess --cut s.ply --truth s.ply").status == 2);
  // A truth without the cavity field.
  const auto r = box.crass("assess --cut s.ply --truth s.ply --filled s.ply");
  CHECK(r.status == 2);
  CHECK(r.output.find("cavity") != std::string::npos);
  CHECK(box.crass("assess --cut s.ply --truth s.ply --filled s.ply --analytic cone:3").status == 2);
}
