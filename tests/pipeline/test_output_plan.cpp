#include "../support/temp_dir.h"

#include <crass/pipeline/config.h>
#include <crass/pipeline/output_plan.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

crass::PipelineConfig
defaults()
{
  return crass::parseConfig(crass::defaultConfigText(), "default");
}

/// Creates small files under `root`.
void
touch(const fs::path& root, std::initializer_list<const char*> names)
{
  for (const char* name : names) {
    fs::create_directories((root / name).parent_path());
    std::ofstream(root / name) << "x";
  }
}

std::string
messageOf(const crass::PipelineConfig& config,
          const std::vector<std::string>& inputs,
          const crass::OutputPlanOptions& options = {})
{
  try {
    crass::planOutputs(config, inputs, options);
  }
  catch (const crass::OutputError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("outputs go next to each input, or mirror the inputs under --output-dir", "[output_plan]")
{
  crass::test::TempDir dir;
  const fs::path root = dir.path();
  touch(root, {"a/x.ply", "b/x.ply"});
  const std::vector<std::string> inputs{(root / "a/x.ply").string(), (root / "b/x.ply").string()};
  const auto plan = crass::planOutputs(defaults(), inputs, {});
  REQUIRE(plan.size() == 2);
  CHECK(plan[0].cloud == (root / "a/x_filled.ply").string());
  CHECK(plan[1].cloud == (root / "b/x_filled.ply").string());
  CHECK(plan[0].report == (root / "a/x_report.json").string());

  crass::OutputPlanOptions options;
  options.output_dir = (root / "out").string();
  const auto mirrored = crass::planOutputs(defaults(), inputs, options);
  CHECK(mirrored[0].cloud == (root / "out/a/x_filled.ply").string());
  CHECK(mirrored[1].cloud == (root / "out/b/x_filled.ply").string());
  CHECK(fs::is_directory(root / "out/a")); // created once every check passed
}

TEST_CASE("colliding outputs and outputs that are inputs are refused before any work", "[output_plan]")
{
  crass::test::TempDir dir;
  const fs::path root = dir.path();
  touch(root, {"a/x.ply", "b/x.ply", "a.ply", "a_filled.ply"});
  crass::PipelineConfig flat = defaults();
  flat.outputs.cloud = (root / "{stem}_filled.ply").string(); // absolute: flattens
  CHECK_THAT(messageOf(flat, {(root / "a/x.ply").string(), (root / "b/x.ply").string()}),
             Catch::Contains("name the same file"));
  // a.ply's output is the input a_filled.ply.
  CHECK_THAT(messageOf(defaults(), {(root / "a.ply").string(), (root / "a_filled.ply").string()}),
             Catch::Contains("is the input"));

  crass::OutputPlanOptions same;
  same.cloud_path = (root / "o.ply").string();
  same.report_path = (root / "./o.ply").string();
  CHECK_THAT(messageOf(defaults(), {(root / "a.ply").string()}, same), Catch::Contains("name the same file"));

  crass::PipelineConfig maps = defaults();
  maps.outputs.maps = "o.ply";
  crass::OutputPlanOptions cloud;
  cloud.cloud_path = (root / "o.ply").string();
  CHECK_THAT(messageOf(maps, {(root / "a.ply").string()}, cloud), Catch::Contains("name the same file"));

  // A hard link to the input is the input, whatever its name.
  REQUIRE(::link((root / "a.ply").c_str(), (root / "hard.ply").c_str()) == 0);
  crass::OutputPlanOptions hard;
  hard.cloud_path = (root / "hard.ply").string();
  hard.overwrite = true;
  CHECK_THAT(messageOf(defaults(), {(root / "a.ply").string()}, hard), Catch::Contains("is the input"));
}

TEST_CASE("existing outputs are kept unless --overwrite; --skip-existing resumes", "[output_plan]")
{
  crass::test::TempDir dir;
  const fs::path root = dir.path();
  touch(root, {"a.ply", "b.ply", "a_filled.ply", "a_report.json"});
  const std::vector<std::string> inputs{(root / "a.ply").string(), (root / "b.ply").string()};
  CHECK_THAT(messageOf(defaults(), inputs), Catch::Contains("exists (give --overwrite"));
  crass::OutputPlanOptions overwrite;
  overwrite.overwrite = true;
  CHECK(messageOf(defaults(), inputs, overwrite).empty());
  crass::OutputPlanOptions resume;
  resume.skip_existing = true;
  const auto plan = crass::planOutputs(defaults(), inputs, resume);
  CHECK(plan[0].skip);
  CHECK(!plan[1].skip);
}

TEST_CASE("missing or read-only output directories are named before any work", "[output_plan]")
{
  crass::test::TempDir dir;
  const fs::path root = dir.path();
  touch(root, {"a.ply"});
  crass::OutputPlanOptions missing;
  missing.cloud_path = (root / "nothere/o.ply").string();
  CHECK_THAT(messageOf(defaults(), {(root / "a.ply").string()}, missing),
             Catch::Contains("the output directory " + (root / "nothere").string() + " does not exist"));
  if (::geteuid() != 0) { // root writes everywhere
    fs::create_directories(root / "ro");
    ::chmod((root / "ro").c_str(), 0555);
    crass::OutputPlanOptions read_only;
    read_only.cloud_path = (root / "ro/o.ply").string();
    CHECK_THAT(messageOf(defaults(), {(root / "a.ply").string()}, read_only), Catch::Contains("is not writable"));
    ::chmod((root / "ro").c_str(), 0755);
  }
  crass::OutputPlanOptions empty_report;
  empty_report.cloud_path = (root / "o.ply").string();
  empty_report.report_path = "-";
  CHECK_THAT(messageOf(defaults(), {(root / "a.ply").string()}, empty_report),
             Catch::Contains("only the cloud can go to standard output"));
}
