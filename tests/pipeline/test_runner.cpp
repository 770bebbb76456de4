#include <crass/assess/artificial_cavities.h>
#include <crass/assess/synthetic.h>
#include <crass/io/cloud_io.h>
#include <crass/pipeline/runner.h>

#include "../support/temp_dir.h"

#include <catch2/catch.hpp>

#include <filesystem>

namespace {
/// A 20k-point sphere scan with two disc cavities cut out, with normals.
pcl::PointCloud<pcl::PointXYZRGBNormal>
cutSphere(std::uint64_t seed)
{
  const auto sphere = crass::makeSphere(20000, crass::sphereRadiusForSpacing(20000, 1.0));
  const auto cut = crass::cutCavities(sphere, crass::randomDiscCavities(sphere, 2, 4.0, 6.0, 14.0, seed));
  pcl::PointCloud<pcl::PointXYZRGBNormal> scan;
  pcl::copyPointCloud(cut.kept, scan);
  return scan;
}
} // namespace

TEST_CASE("output patterns expand the input's parts", "[runner]")
{
  CHECK(crass::expandOutputPattern("{stem}_filled.ply", "scans/a.b.xyz") == "a.b_filled.ply");
  CHECK(crass::expandOutputPattern("{dir}/{name}.{ext}.out", "scans/a.ply") == "scans/a.ply.ply.out");
  CHECK(crass::expandOutputPattern("{dir}/x", "a.ply") == "./x");
}

TEST_CASE("runScan fills a scan, writes its outputs and reports failures", "[runner]")
{
  namespace fs = std::filesystem;
  char pattern[] = "/tmp/crass_runner_XXXXXX";
  const fs::path dir = ::mkdtemp(pattern);
  const auto scan = cutSphere(3);
  crass::saveCloud((dir / "scan.pcd").string(), scan);

  crass::PipelineConfig config = crass::parseConfig(crass::defaultConfigText(), "default");
  config.outputs.cloud = (dir / "{stem}_out.ply").string();
  config.outputs.report = (dir / "{stem}_out.json").string();
  config.outputs.maps = (dir / "{stem}_maps.ply").string();
  std::vector<std::string> stages;
  crass::RunOptions options;
  options.threads = 1;
  options.stage_finished = [&](const std::string& stage, double) { stages.push_back(stage); };
  const crass::ScanSummary s = crass::runScan(config, (dir / "scan.pcd").string(), options);
  INFO(s.error);
  REQUIRE(s.ok);
  CHECK(s.filled == 2);
  CHECK(s.output_points == scan.size() + s.added);
  CHECK(fs::exists(dir / "scan_out.ply"));
  CHECK(fs::exists(dir / "scan_out.json"));
  const crass::LoadedCloud maps = crass::loadCloud((dir / "scan_maps.ply").string());
  CHECK(maps.cloud->size() == scan.size());
  CHECK(stages.front() == "load");
  CHECK(stages.back() == "save");

  // The same run with two threads writes the same cloud.
  config.outputs.cloud = (dir / "{stem}_two.ply").string();
  options.threads = 2;
  REQUIRE(crass::runScan(config, (dir / "scan.pcd").string(), options).ok);
  const auto one = crass::loadCloud((dir / "scan_out.ply").string());
  const auto two = crass::loadCloud((dir / "scan_two.ply").string());
  REQUIRE(one.cloud->size() == two.cloud->size());
  CHECK(one.cavity == two.cavity);
  for (std::size_t i = 0; i < one.cloud->size(); ++i)
    REQUIRE(one.cloud->at(i).getVector3fMap() == two.cloud->at(i).getVector3fMap());

  const crass::ScanSummary missing = crass::runScan(config, (dir / "nothere.ply").string(), options);
  CHECK(!missing.ok);
  CHECK(missing.error.find("nothere.ply") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("runScan refuses, before any stage, values the scan's AMD puts out of range", "[runner]")
{
  namespace fs = std::filesystem;
  char pattern[] = "/tmp/crass_runner_XXXXXX";
  const fs::path dir = ::mkdtemp(pattern);
  const auto sphere = crass::makeSphere(3000, crass::sphereRadiusForSpacing(3000, 1.0));
  pcl::PointCloud<pcl::PointXYZRGBNormal> scan;
  pcl::copyPointCloud(sphere, scan);
  crass::saveCloud((dir / "scan.pcd").string(), scan);

  // Issue 11: 1e-6 in cloud units on a scan of AMD ~1 asked for 10^17 patch samples.
  crass::PipelineConfig config = crass::parseConfig(crass::defaultConfigText(), "default",
                                                    {"fill.fit=paper", "fill.sampling_step=1e-6"});
  config.outputs.cloud = (dir / "{stem}_out.ply").string();
  config.outputs.report = (dir / "{stem}_out.json").string();
  std::vector<std::string> stages;
  crass::RunOptions options;
  options.threads = 1;
  options.stage_finished = [&](const std::string& stage, double) { stages.push_back(stage); };
  const crass::ScanSummary s = crass::runScan(config, (dir / "scan.pcd").string(), options);
  CHECK(!s.ok);
  CHECK(s.config_error);
  CHECK_THAT(s.error, Catch::Contains("--set 'fill.sampling_step=1e-6': stage 'fill': key 'sampling_step'") &&
                          Catch::Contains("patch samples per cavity"));
  CHECK(stages == std::vector<std::string>{"load", "amd"});
  CHECK(!fs::exists(dir / "scan_out.ply"));
  CHECK(!fs::exists(dir / "scan_out.json"));

  const crass::ScanSummary leaf = crass::runScan(
      crass::parseConfig("pipeline:\n  - stage: voxel_grid\n    leaf_size: 0\n", "v.yaml"), (dir / "scan.pcd").string(),
      options);
  CHECK(!leaf.ok);
  CHECK(leaf.config_error);
  CHECK_THAT(leaf.error, Catch::Contains("v.yaml:3: stage 'voxel_grid': key 'leaf_size'"));
  fs::remove_all(dir);
}

TEST_CASE("runCloud on a cloud in memory gives what runScan writes for its file", "[runner]")
{
  const crass::test::TempDir dir("crass_runcloud");
  const std::string input = dir.file("scan.ply");
  crass::saveCloud(input, cutSphere(5));

  const crass::PipelineConfig config = crass::parseConfig(crass::defaultConfigText(), "default");
  crass::RunOptions options;
  options.threads = 1;
  options.cloud_path = dir.file("out.ply");
  options.report_path = dir.file("out.json");
  const crass::ScanSummary file_run = crass::runScan(config, input, options);
  INFO(file_run.error);
  REQUIRE(file_run.ok);
  CHECK(!file_run.exception);

  crass::LoadedCloud memory = crass::loadCloud(input);
  memory.format = "memory";
  const crass::CloudRun run = crass::runCloud(config, memory, "<memory>", options);
  const crass::LoadedCloud written = crass::loadCloud(options.cloud_path);
  REQUIRE(run.state.cloud->size() == written.cloud->size());
  CHECK(run.state.labels == written.cavity);
  for (std::size_t i = 0; i < written.cloud->size(); ++i) {
    REQUIRE(run.state.cloud->at(i).getVector3fMap() == written.cloud->at(i).getVector3fMap());
    REQUIRE(run.state.cloud->at(i).getNormalVector3fMap() == written.cloud->at(i).getNormalVector3fMap());
  }
  CHECK(run.summary.ok);
  CHECK(run.summary.filled == file_run.filled);
  CHECK(run.summary.added == file_run.added);
  CHECK(run.report.at("input").at("path").dump() == "\"<memory>\"\n");
  CHECK(run.report.at("input").at("format").dump() == "\"memory\"\n");
  CHECK(run.report.at("cavities").dump() ==
        crass::runCloud(config, crass::loadCloud(input), "x", options).report.at("cavities").dump());

  // Too few points: RunError naming the input; a failed runScan keeps the exception.
  crass::LoadedCloud tiny;
  tiny.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBNormal>>();
  tiny.cloud->resize(3);
  CHECK_THROWS_WITH(crass::runCloud(config, tiny, "tiny"), Catch::Contains("tiny: 3 finite points"));
  const crass::ScanSummary missing = crass::runScan(config, dir.file("nothere.ply"), options);
  REQUIRE(missing.exception);
  CHECK_THROWS_AS(std::rethrow_exception(missing.exception), crass::IoError);
}
