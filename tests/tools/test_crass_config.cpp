#include "cli_fixture.h"

#include <catch2/catch.hpp>

#include <iterator>
#include <regex>

using crass::test::Sandbox;

namespace {

/// A config whose line `line` (1-based) is the offending one.
std::string
configWith(const std::string& fill_line)
{
  return "pipeline:\n"              // 1
         "  - stage: boundary_selection\n" // 2
         "    distance_radius: 1.5 amd\n"  // 3
         "  - stage: fill\n"               // 4
         "    degree: [2, 2]\n"            // 5
         "    " + fill_line + "\n";        // 6
}

} // namespace

TEST_CASE("config errors name the file, line, stage and key", "[cli][config]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(10000, 1, 1));

  box.write("unknown.yaml", configWith("sampling_stepp: 1 amd"));
  const auto unknown = box.crass("fill scan.ply -o out.ply -c unknown.yaml");
  CHECK(unknown.status == 2);
  CHECK(unknown.output.find("unknown.yaml:6") != std::string::npos);
  CHECK(unknown.output.find("stage 'fill'") != std::string::npos);
  CHECK(unknown.output.find("unknown key 'sampling_stepp'") != std::string::npos);
  CHECK(unknown.output.find("allowed keys:") != std::string::npos);
  CHECK(unknown.output.find("sampling_step") != std::string::npos);

  box.write("type.yaml", configWith("boundary_weight: heavy"));
  const auto type = box.crass("fill scan.ply -o out.ply -c type.yaml");
  CHECK(type.status == 2);
  CHECK(type.output.find("type.yaml:6") != std::string::npos);
  CHECK(type.output.find("key 'boundary_weight'") != std::string::npos);
  CHECK(type.output.find("expected a number") != std::string::npos);

  box.write("unit.yaml", configWith("sampling_step: 2 parsec"));
  const auto unit = box.crass("fill scan.ply -o out.ply -c unit.yaml");
  CHECK(unit.status == 2);
  CHECK(unit.output.find("unit.yaml:6") != std::string::npos);
  CHECK(unit.output.find("key 'sampling_step'") != std::string::npos);
  CHECK(unit.output.find("bad unit 'parsec'") != std::string::npos);

  // Three distinct one-line messages.
  CHECK(unknown.output != type.output);
  CHECK(type.output != unit.output);
  for (const auto* r : {&unknown, &type, &unit})
    CHECK(std::count(r->output.begin(), r->output.end(), '\n') == 1);
  CHECK(!box.exists("out.ply"));
}

TEST_CASE("unknown stages, sections and --set targets are errors", "[cli][config]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(10000, 1, 1));
  box.write("stage.yaml", "pipeline:\n  - stage: fil\n");
  const auto stage = box.crass("fill scan.ply -o out.ply -c stage.yaml");
  CHECK(stage.status == 2);
  CHECK(stage.output.find("stage.yaml:2") != std::string::npos);
  CHECK(stage.output.find("unknown stage 'fil'") != std::string::npos);

  box.write("section.yaml", "pipeline:\n  - stage: fill\noutput:\n  cloud: x.ply\n");
  const auto section = box.crass("fill scan.ply -o out.ply -c section.yaml");
  CHECK(section.status == 2);
  CHECK(section.output.find("section.yaml:3") != std::string::npos);
  CHECK(section.output.find("unknown section 'output'") != std::string::npos);

  const auto set = box.crass("fill scan.ply -o out.ply --set smoothing.radius=2");
  CHECK(set.status == 2);
  CHECK(set.output.find("no stage 'smoothing'") != std::string::npos);
  const auto bad_set = box.crass("fill scan.ply -o out.ply --set fill.degree=9");
  CHECK(bad_set.status == 2);
  CHECK(bad_set.output.find("key 'degree'") != std::string::npos);
}

TEST_CASE("the embedded default is config/default.yaml, and the presets load", "[cli][config]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(15000, 2, 6));
  REQUIRE(box.crass("fill scan.ply -o builtin.ply -q").status == 0);
  REQUIRE(box.crass("fill scan.ply -o file.ply -q -c " CRASS_SOURCE_DIR "/config/default.yaml").status == 0);
  std::ifstream a(box.path("builtin.ply"), std::ios::binary), b(box.path("file.ply"), std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(a)), {}), sb((std::istreambuf_iterator<char>(b)), {});
  CHECK(!sa.empty());
  CHECK(sa == sb);

  for (const std::string preset : {"default", "human_body", "sphere"}) {
    const auto r = box.crass("amd scan.ply -c " CRASS_SOURCE_DIR "/config/" + preset + ".yaml");
    INFO(preset << ": " << r.output);
    CHECK(r.status == 0);
    CHECK(r.output.find("AMD") != std::string::npos);
    CHECK(r.output.find("wedge_angle_threshold") != std::string::npos);
  }
}

TEST_CASE("crass stages lists every stage, and config/README.md documents every key", "[cli][config]")
{
  Sandbox box;
  const auto r = box.crass("stages");
  REQUIRE(r.status == 0);
  std::ifstream in(CRASS_SOURCE_DIR "/config/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), {});
  // Each stage header is a line of its own, each key line starts with four spaces.
  const std::regex stage_line("^([a-z_]+)$"), key_line("^    ([a-z_]+) ");
  std::size_t stages = 0, keys = 0;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_match(line, m, stage_line)) {
      ++stages;
      CHECK(readme.find("`" + m[1].str() + "`") != std::string::npos);
    }
    else if (std::regex_search(line, m, key_line)) {
      ++keys;
      INFO("key " << m[1].str());
      CHECK(readme.find("`" + m[1].str() + "`") != std::string::npos);
    }
  }
  CHECK(stages == 8);
  CHECK(keys > 30);
}
