#include "cli_fixture.h"

#include <catch2/catch.hpp>

#include <cstring>
#include <iterator>

using crass::test::Sandbox;

namespace {

std::string
slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The common checks of a filled output against its input.
void
checkFilled(const pcl::PointCloud<pcl::PointXYZRGBNormal>& input,
            const crass::LoadedCloud& out,
            float tolerance,
            bool labels)
{
  REQUIRE(out.cloud->size() > input.size());
  for (std::size_t i = 0; i < input.size(); ++i) {
    const auto& a = input[i];
    const auto& b = (*out.cloud)[i];
    if (tolerance == 0.0f)
      REQUIRE(std::memcmp(a.data, b.data, 3 * sizeof(float)) == 0);
    else
      REQUIRE((a.getVector3fMap() - b.getVector3fMap()).norm() <= tolerance);
  }
  if (labels) {
    REQUIRE(out.cavity.size() == out.cloud->size());
    for (std::size_t i = 0; i < out.cloud->size(); ++i)
      REQUIRE((out.cavity[i] >= 0) == (i >= input.size()));
  }
}

} // namespace

TEST_CASE("crass fill keeps every input point and labels the new ones", "[cli][fill]")
{
  Sandbox box;
  const auto scan = crass::test::scanWithHoles(30000, 3, 11);
  crass::test::writeScan(box.path("scan.ply"), *scan);
  const auto r = box.crass("fill scan.ply -o out.ply --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const crass::LoadedCloud out = crass::loadCloud(box.path("out.ply"));
  checkFilled(*scan, out, 0.0f, true);
  REQUIRE(out.has_normals);

  REQUIRE(box.exists("out_report.json"));
  const YAML::Node report = YAML::LoadFile(box.path("out_report.json"));
  CHECK(report["input"]["points"].as<std::size_t>() == scan->size());
  CHECK(report["input"]["normals"].as<std::string>() == "file");
  CHECK(report["amd"]["value"].as<double>() > 0.5);
  CHECK(report["summary"]["filled"].as<int>() == 3);
  std::size_t added = 0;
  for (const auto& c : report["cavities"])
    added += c["points_added"].as<std::size_t>();
  CHECK(added == out.cloud->size() - scan->size());
  CHECK(report["output"]["points_added"].as<std::size_t>() == added);
  CHECK(report["timings_s"]["load"].as<double>() >= 0.0);
  CHECK(report["parameters"]["3 fill"]["max_extension_distance"].as<double>() ==
        Approx(10.0 * report["amd"]["value"].as<double>()));
  CHECK(r.output.find("filled 3") != std::string::npos);
}

TEST_CASE("a set option changes a parameter and the report shows it", "[cli][fill]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(30000, 2, 5));
  const auto r = box.crass(
      "fill scan.ply -o out.ply -q --set fill.degree=3 --set boundary_selection.distance_threshold=\"0.35 amd\"");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node report = YAML::LoadFile(box.path("out_report.json"));
  CHECK(report["parameters"]["3 fill"]["degree"][0].as<int>() == 3);
  CHECK(report["parameters"]["2 boundary_selection"]["distance_threshold"].as<double>() ==
        Approx(0.35 * report["amd"]["value"].as<double>()));
  for (const auto& c : report["cavities"])
    CHECK(c["degree"][1].as<int>() == 3);
}

TEST_CASE("a per-cavity override changes that cavity's degree only", "[cli][fill][overrides]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(30000, 3, 7));
  REQUIRE(box.crass("fill scan.ply -o first.ply -q").status == 0);
  const YAML::Node first = YAML::LoadFile(box.path("first_report.json"));
  int target = -1;
  for (const auto& c : first["cavities"])
    if (c["status"].as<std::string>() == "filled")
      target = c["id"].as<int>();
  REQUIRE(target >= 0);

  std::string config = slurp(CRASS_SOURCE_DIR "/config/default.yaml");
  config.replace(config.find("cavities: []"), 12,
                 "cavities:\n  - id: " + std::to_string(target) + "\n    degree: [4, 4]\n");
  box.write("override.yaml", config);
  const auto r = box.crass("fill scan.ply -o second.ply -q -c override.yaml");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node second = YAML::LoadFile(box.path("second_report.json"));
  REQUIRE(second["cavities"].size() == first["cavities"].size());
  for (std::size_t k = 0; k < second["cavities"].size(); ++k) {
    const YAML::Node c = second["cavities"][k];
    const int expected = c["id"].as<int>() == target ? 4 : first["cavities"][k]["degree"][0].as<int>();
    CHECK(c["degree"][0].as<int>() == expected);
    CHECK(c["degree"][1].as<int>() == expected);
  }
}

TEST_CASE("a cloud without normals gets estimated, outward normals", "[cli][fill][normals]")
{
  Sandbox box;
  const auto scan = crass::test::scanWithHoles(30000, 2, 3);
  crass::test::writeScan(box.path("scan.xyz"), *scan, false); // x y z only
  const auto r = box.crass("fill scan.xyz -o out.ply -q");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node report = YAML::LoadFile(box.path("out_report.json"));
  CHECK(report["input"]["normals"].as<std::string>() == "estimated");
  CHECK(report["summary"]["filled"].as<int>() == 2);
  const crass::LoadedCloud out = crass::loadCloud(box.path("out.ply"));
  REQUIRE(out.has_normals);
  std::size_t outward = 0;
  for (const auto& p : *out.cloud)
    outward += p.getNormalVector3fMap().dot(p.getVector3fMap().normalized()) > 0.9f;
  CHECK(double(outward) >= 0.99 * double(out.cloud->size()));
}

TEST_CASE("every format round-trips through crass fill", "[cli][fill][formats]")
{
  const auto scan = crass::test::scanWithHoles(20000, 2, 9);
  for (const std::string ext : {"ply", "pcd", "obj", "xyz"}) {
    DYNAMIC_SECTION("format " << ext)
    {
      Sandbox box;
      crass::test::writeScan(box.path("scan." + ext), *scan);
      const auto r = box.crass("fill scan." + ext + " -o out." + ext + " -q");
      INFO(r.output);
      REQUIRE(r.status == 0);
      const crass::LoadedCloud in = crass::loadCloud(box.path("scan." + ext));
      REQUIRE(in.cloud->size() == scan->size());
      REQUIRE(in.has_normals);
      const crass::LoadedCloud out = crass::loadCloud(box.path("out." + ext));
      const bool text = ext == "obj" || ext == "xyz";
      checkFilled(*in.cloud, out, text ? 1e-3f : 0.0f, ext != "obj");
      CHECK(out.has_normals);
    }
  }
}

TEST_CASE("an output path equal to the input is refused and nothing is lost", "[cli][fill]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(20000, 1, 2));
  const std::string before = slurp(box.path("scan.ply"));
  const auto r = box.crass("fill scan.ply -o ./scan.ply -q");
  CHECK(r.status != 0);
  CHECK(r.output.find("refusing") != std::string::npos);
  CHECK(slurp(box.path("scan.ply")) == before);
  CHECK(!box.exists("scan_report.json"));
}

TEST_CASE("a failing run leaves no output behind", "[cli][fill]")
{
  Sandbox box;
  box.write("tiny.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  const auto r = box.crass("fill tiny.xyz -o out.ply -q");
  CHECK(r.status == 1);
  CHECK(r.output.find("tiny.xyz") != std::string::npos);
  CHECK(!box.exists("out.ply"));
  CHECK(!box.exists("out_report.json"));
  for (const auto& entry : std::filesystem::directory_iterator(box.path("")))
    CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
}

TEST_CASE("crass prints its version and help and rejects bad usage", "[cli]")
{
  Sandbox box;
  const auto version = box.crass("--version");
  CHECK(version.status == 0);
  CHECK(version.output.find("crass 0.") != std::string::npos);
  for (const std::string command : {"fill", "run", "stages", "amd"}) {
    const auto help = box.crass(command + " --help");
    CHECK(help.status == 0);
    CHECK(help.output.find("usage: crass " + command) != std::string::npos);
  }
  const auto bad = box.crass("fill");
  CHECK(bad.status == 2);
  CHECK(bad.output.find("input") != std::string::npos);
  CHECK(box.crass("frobnicate").status == 2);
}
