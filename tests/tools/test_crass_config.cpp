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
  return "pipeline:\n"                     // 1
         "  - stage: boundary_selection\n" // 2
         "    distance_radius: 1.5 amd\n"  // 3
         "  - stage: fill\n"               // 4
         "    degree: [2, 2]\n"            // 5
         "    " +
         fill_line + "\n"; // 6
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

TEST_CASE("crass stages lists every section and stage; --markdown is docs/parameters.md", "[cli][config]")
{
  Sandbox box;
  const auto r = box.crass("stages");
  REQUIRE(r.status == 0);
  std::ifstream in(CRASS_SOURCE_DIR "/docs/parameters.md", std::ios::binary);
  const std::string docs((std::istreambuf_iterator<char>(in)), {});
  std::ifstream readme_in(CRASS_SOURCE_DIR "/config/README.md");
  const std::string readme((std::istreambuf_iterator<char>(readme_in)), {});
  // Each section or stage header is a line of its own, each key line starts with four spaces.
  const std::regex stage_line("^([a-z_]+)$"), key_line("^    ([a-z_]+) ");
  std::size_t stages = 0, keys = 0;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_match(line, m, stage_line)) {
      ++stages;
      CHECK(readme.find("`" + m[1].str() + "`") != std::string::npos);
      CHECK(docs.find("### `" + m[1].str() + "`") != std::string::npos);
    }
    else if (std::regex_search(line, m, key_line)) {
      ++keys;
      INFO("key " << m[1].str());
      CHECK(docs.find("| `" + m[1].str() + "` |") != std::string::npos);
    }
  }
  CHECK(stages == 11); // amd, outputs, 8 stages, cavities
  CHECK(keys > 60);

  // The committed docs are the generated ones (regenerate: crass stages --markdown > docs/parameters.md).
  const auto markdown = box.crass("stages --markdown");
  REQUIRE(markdown.status == 0);
  CHECK(markdown.output == docs);
}

TEST_CASE("hostile values of issue 11 are one-line usage errors naming key and value", "[cli][config]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(10000, 1, 1));
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases{
      // Lengths in cloud units are checked against the scan's AMD, before any stage runs.
      {"--set fill.fit=paper --set fill.sampling_step=1e-6", "key 'sampling_step': 1e-06 allows up to"},
      {"--set fill.fit=paper --set 'fill.sampling_step=0.001 amd'", "key 'sampling_step': 0.001 amd allows up to"},
      {"--set fill.fit=paper --set 'fill.sampling_step=1e-300 amd'", "key 'sampling_step': 1e-300 amd allows"},
      {"--set fill.sampling_spacing=1e-4", "key 'sampling_spacing': 0.0001 allows up to"},
      {"--set fill.max_cavity_diameter=5e4", "key 'max_cavity_diameter': 50000 allows up to"},
      {"--set fill.uv_margin=1e300", "key 'uv_margin': '1e300' is out of range [0, 2]"},
      {"--set amd.sample_size=1e300", "key 'sample_size': '1e300' is out of range"},
      {"--set amd.seed=-1", "key 'seed': '-1' is out of range"},
      {"--set fill.min_cavity_points=-1", "key 'min_cavity_points': '-1' is out of range"},
      {"-c pre.yaml --set voxel_grid.leaf_size=0", "key 'leaf_size': 0 (0 amd for this scan's AMD"},
      {"-c pre.yaml --set simplification.min_distance=1e30", "key 'min_distance': 1e+30"},
      {"-c pre.yaml --set statistical_outlier_removal.mean_k=-5", "key 'mean_k': '-5' is out of range"},
      {"-c pre.yaml --set radius_outlier_removal.min_neighbours=-1", "key 'min_neighbours': '-1' is out of range"},
      {"-c override.yaml", "override.yaml:5: cavities entry: key 'uv_margin': '1e300' is out of range"},
      {"-c override_step.yaml", "override_step.yaml:6: cavities entry: key 'sampling_step': 1e-06 allows"},
  };
  box.write("pre.yaml", "pipeline:\n  - stage: voxel_grid\n  - stage: statistical_outlier_removal\n"
                        "  - stage: radius_outlier_removal\n  - stage: simplification\n  - stage: fill\n");
  box.write("override.yaml", "pipeline:\n  - stage: fill\ncavities:\n  - id: 1\n    uv_margin: 1e300\n");
  box.write("override_step.yaml",
            "pipeline:\n  - stage: fill\n    fit: paper\ncavities:\n  - id: 1\n    sampling_step: 1e-6\n");
  for (const Case& c : cases) {
    const auto r = box.crass("fill scan.ply -o out.ply -q --threads 2 " + c.args);
    INFO(c.args << ": " << r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(c.expected) != std::string::npos);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
  CHECK(!box.exists("out.ply"));

  // crass run: the same, exit status 2.
  box.write("batch.yaml",
            "pipeline:\n  - stage: fill\n    max_cavity_diameter: 5e4\noutputs:\n  cloud: \"{stem}_x.ply\"\n");
  const auto run = box.crass("run batch.yaml scan.ply -q");
  CHECK(run.status == 2);
  CHECK(run.output.find("batch.yaml:3: stage 'fill': key 'max_cavity_diameter'") != std::string::npos);
  CHECK(!box.exists("scan_x.ply"));
}

TEST_CASE("strict YAML on the command line: duplicates, non-scalar keys, --set, control bytes", "[cli][config]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(10000, 1, 1));
  box.write("dup.yaml", "pipeline:\n  - stage: fill\n    degree: 2\n    degree: 3\n");
  box.write("sections.yaml", "pipeline:\n  - stage: fill\npipeline:\n  - stage: voxel_grid\n");
  box.write("key.yaml", "pipeline:\n  - stage: fill\n    [a, b]: 3\n");
  box.write("evil.yaml", "pipeline:\n  - stage: fill\n    deg\x1b[2J\x1b]0;x\x07ree: 3\n");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"-c dup.yaml", "dup.yaml:4: stage 'fill': key 'degree' given twice (first on line 3)"},
      {"-c sections.yaml", "sections.yaml:3: section 'pipeline' given twice"},
      {"-c key.yaml", "key.yaml:3: stage 'fill': a key must be a plain name"},
      {"--set fill.degree=x", "--set 'fill.degree=x': stage 'fill': key 'degree'"},
      {"-c evil.yaml", "unknown key 'deg\\x1B[2J\\x1B]0;x\\x07ree'"},
  };
  for (const auto& [args, expected] : cases) {
    const auto r = box.crass("fill scan.ply -o out.ply " + args);
    INFO(args << ": " << r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(expected) != std::string::npos);
    CHECK(r.output.find("bad conversion") == std::string::npos);
    CHECK(r.output.find("built-in default") == std::string::npos);
    for (char c : r.output) // control bytes from the file are escaped
      CHECK((c == '\n' || static_cast<unsigned char>(c) >= 0x20));
  }
  CHECK(!box.exists("out.ply"));
}
