#include "cli_fixture.h"

#include <catch2/catch.hpp>

using crass::test::Sandbox;

TEST_CASE("a batch with one corrupt scan processes the others and fails", "[cli][run]")
{
  Sandbox box;
  crass::test::writeScan(box.path("a.ply"), *crass::test::scanWithHoles(20000, 2, 1));
  crass::test::writeScan(box.path("b.pcd"), *crass::test::scanWithHoles(20000, 2, 2));
  box.write("bad.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\n"
                       "property float y\nproperty float z\nend_header\n\x01\x02");
  box.write("batch.yaml", "pipeline:\n  - stage: fill\noutputs:\n  cloud: \"{stem}_out.ply\"\n"
                          "  report: \"{stem}_out.json\"\n");
  const auto r = box.crass("run batch.yaml a.ply bad.ply b.pcd --jobs 2 --quiet");
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK(box.exists("a_out.ply"));
  CHECK(box.exists("a_out.json"));
  CHECK(box.exists("b_out.ply"));
  CHECK(!box.exists("bad_out.ply"));
  CHECK(!box.exists("bad_out.json"));
  CHECK(r.output.find("FAILED") != std::string::npos);
  CHECK(r.output.find("bad.ply") != std::string::npos);
  CHECK(r.output.find("3 scans, 2 ok, 1 failed") != std::string::npos);
}

TEST_CASE("a batch takes its inputs from the config's glob patterns", "[cli][run]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan1.ply"), *crass::test::scanWithHoles(15000, 1, 3));
  crass::test::writeScan(box.path("scan2.ply"), *crass::test::scanWithHoles(15000, 1, 4));
  box.write("batch.yaml", "inputs: [\"scan*.ply\"]\npipeline:\n  - stage: fill\n    degree: 3\n"
                          "outputs:\n  cloud: \"{stem}_filled.pcd\"\n  maps: \"{stem}_maps.ply\"\n");
  const auto r = box.crass("run batch.yaml");
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (const std::string stem : {"scan1", "scan2"}) {
    CHECK(box.exists(stem + "_filled.pcd"));
    CHECK(box.exists(stem + "_report.json"));
    CHECK(box.exists(stem + "_maps.ply"));
    const YAML::Node report = YAML::LoadFile(box.path(stem + "_report.json"));
    CHECK(report["summary"]["filled"].as<int>() == 1);
  }
  CHECK(r.output.find("2 scans, 2 ok, 0 failed") != std::string::npos);
}
