#include <crass/pipeline/config.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/stage_registry.h>

#include <catch2/catch.hpp>

TEST_CASE("the built-in default configuration is valid and complete", "[config]")
{
  const crass::PipelineConfig c = crass::parseConfig(crass::defaultConfigText(), "default");
  REQUIRE(c.stages.size() == 3);
  CHECK(c.stages[2].stage() == "fill");
  CHECK(c.stages[2].get("degree").degree[0] == 0); // auto
  CHECK(c.stages[2].get("fit").text == "band");
  CHECK(c.stages[1].number("wedge_angle_threshold") == Approx(0.48 * EIGEN_PI));
  CHECK(c.amd.sample_size == 5000);
  CHECK(c.outputs.cloud == "{stem}_filled.ply");
}

TEST_CASE("every built-in stage's defaults are valid", "[config]")
{
  for (const crass::StageInfo& info : crass::builtinStages()) {
    INFO(info.name);
    const auto config = crass::parseStageConfig(info, YAML::Load("{stage: " + info.name + "}"), "t.yaml");
    CHECK(info.make(config) != nullptr);
    CHECK(!info.doc.empty());
    for (const auto& key : info.keys)
      CHECK(!key.doc.empty());
  }
}

TEST_CASE("set overrides reach the right stage and section", "[config]")
{
  const auto c = crass::parseConfig(crass::defaultConfigText(), "default",
                                    {"fill.degree=[3, 4]", "amd.seed=7", "outputs.cloud=x.pcd"});
  CHECK(c.stages[2].get("degree").degree == std::array<int, 2>{{3, 4}});
  CHECK(c.amd.seed == 7);
  CHECK(c.outputs.cloud == "x.pcd");
  CHECK_THROWS_WITH(crass::parseConfig(crass::defaultConfigText(), "default", {"fill=3"}),
                    Catch::Contains("expected stage.key=value"));
  CHECK_THROWS_WITH(crass::parseConfig(crass::defaultConfigText(), "default", {"nosuch.key=3"}),
                    Catch::Contains("unknown stage"));
}

TEST_CASE("structural errors carry the line", "[config]")
{
  CHECK_THROWS_WITH(crass::parseConfig("pipeline: []\n", "a.yaml"), Catch::Contains("non-empty list"));
  CHECK_THROWS_WITH(crass::parseConfig("pipeline:\n  - degree: 2\n", "b.yaml"),
                    Catch::Contains("b.yaml:2") && Catch::Contains("stage: NAME"));
  CHECK_THROWS_WITH(crass::parseConfig("pipeline:\n  - stage: fill\n  - stage: fill\n", "c.yaml"),
                    Catch::Contains("c.yaml:3") && Catch::Contains("only one fill"));
  CHECK_THROWS_WITH(crass::parseConfig("pipeline:\n  - stage: fill\n  - stage: voxel_grid\n", "d.yaml"),
                    Catch::Contains("d.yaml:3"));
  CHECK_THROWS_WITH(crass::parseConfig("pipeline: [\n", "e.yaml"), Catch::Contains("not valid YAML"));
  CHECK_THROWS_WITH(crass::parseConfig("amd:\n  sead: 3\npipeline:\n  - stage: fill\n", "f.yaml"),
                    Catch::Contains("f.yaml:2") && Catch::Contains("unknown key 'sead'"));
  CHECK_THROWS_WITH(crass::parseConfig("pipeline:\n  - stage: normals\n    orientation: sideways\n", "g.yaml"),
                    Catch::Contains("orientation"));
}

namespace {

/// The ConfigError message of parsing `yaml` as x.yaml with `sets` (empty: none thrown).
std::string
errorOf(const std::string& yaml, const std::vector<std::string>& sets = {})
{
  try {
    crass::parseConfig(yaml, "x.yaml", sets);
  }
  catch (const crass::ConfigError& e) {
    return e.what();
  }
  return "";
}

/// The error of the AMD-dependent checks of a valid config, for a scan of this AMD.
std::string
errorForAmd(const std::string& yaml, double amd)
{
  const crass::PipelineConfig c = crass::parseConfig(yaml, "x.yaml");
  try {
    crass::checkForAmd(c, amd);
  }
  catch (const crass::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string
fillWith(const std::string& line)
{
  return "pipeline:\n  - stage: fill\n    " + line + "\n"; // the line is line 3
}

std::string
stageWith(const std::string& stage, const std::string& line)
{
  return "pipeline:\n  - stage: " + stage + "\n    " + line + "\n  - stage: fill\n";
}

} // namespace

TEST_CASE("values out of range name the file, line, stage, key, value and range (issue 11)", "[config]")
{
  using Catch::Contains;
  // Each item of issue 11 points 1 and 2.
  CHECK_THAT(errorOf(fillWith("uv_margin: 1e300")),
             Contains("x.yaml:3: stage 'fill': key 'uv_margin': '1e300' is out of range [0, 2]"));
  CHECK_THAT(errorOf(fillWith("min_cavity_points: -1")),
             Contains("x.yaml:3: stage 'fill': key 'min_cavity_points': '-1' is out of range [1, 1000000]"));
  CHECK_THAT(errorOf(stageWith("statistical_outlier_removal", "mean_k: -5")),
             Contains("x.yaml:3: stage 'statistical_outlier_removal': key 'mean_k': '-5' is out of range [1, 1000]"));
  CHECK_THAT(errorOf(stageWith("radius_outlier_removal", "min_neighbours: -2")),
             Contains("key 'min_neighbours': '-2' is out of range [0, 1000]"));
  CHECK_THAT(errorOf(stageWith("voxel_grid", "leaf_size: 0 amd")),
             Contains("x.yaml:3: stage 'voxel_grid': key 'leaf_size': '0 amd' is out of range [0.1, 10] amd"));
  CHECK_THAT(errorOf("amd:\n  sample_size: 1e300\npipeline:\n  - stage: fill\n"),
             Contains("x.yaml:2: amd: key 'sample_size': '1e300' is out of range [1, 100000000]"));
  CHECK_THAT(errorOf("amd:\n  seed: -1\npipeline:\n  - stage: fill\n"),
             Contains("x.yaml:2: amd: key 'seed': '-1' is out of range [0, 4294967295]"));
  CHECK_THAT(errorOf(fillWith("max_degree: 7")), Contains("key 'max_degree': '7' is out of range [1, 6]"));
  CHECK_THAT(errorOf(fillWith("max_void_turn: 3 pi")), Contains("'3 pi' is out of range (0, 1] pi"));
  CHECK_THAT(errorOf(stageWith("normals", "viewpoint: [0, 1e300, 0]")),
             Contains("key 'viewpoint': coordinate '1e300' is out of range"));
  // An angle in degrees may land on a bound by rounding.
  CHECK(errorOf(stageWith("boundary_selection", "strong_gap_angle: 360 deg")).empty());

  // Lengths in cloud units: checked against the range (in AMD) once the AMD is known.
  CHECK(errorOf(stageWith("voxel_grid", "leaf_size: 0")).empty());
  CHECK_THAT(errorForAmd(stageWith("voxel_grid", "leaf_size: 0"), 2.0),
             Contains("x.yaml:3: stage 'voxel_grid': key 'leaf_size': 0 (0 amd for this scan's AMD 2) is out of "
                      "range [0.1, 10] amd"));
  CHECK_THAT(errorForAmd(stageWith("simplification", "min_distance: 1e30"), 0.5),
             Contains("key 'min_distance': 1e+30 (2e+30 amd for this scan's AMD 0.5) is out of range (0, 10] amd"));
  CHECK(errorForAmd(stageWith("simplification", "min_distance: 0.4"), 1.0).empty());
  // With a fixed AMD the file alone decides.
  CHECK_THAT(errorOf("amd: {value: 0.5}\n" + stageWith("simplification", "min_distance: 1e30")),
             Contains("key 'min_distance'"));
}

TEST_CASE("patch samples per cavity are bounded before allocation, naming the key", "[config]")
{
  using Catch::Contains;
  // The paper fit: (max_cavity_diameter x (1 + uv_margin) / sampling_step)^2.
  const auto paper = [](const std::string& line) { return fillWith("fit: paper\n    " + line); }; // line 4
  // Both in AMD: known from the file.
  const std::string amd = errorOf(paper("sampling_step: 0.001 amd"));
  CHECK_THAT(amd, Contains("x.yaml:4: stage 'fill': key 'sampling_step': 0.001 amd allows up to 2.72e+10 patch "
                           "samples per cavity"));
  CHECK_THAT(amd, Contains("more than 4e+06"));
  CHECK_THAT(errorOf(paper("sampling_step: 1e-300 amd")), Contains("key 'sampling_step'"));
  CHECK_THAT(errorOf(paper("max_cavity_diameter: 100000 amd")),
             Contains("x.yaml:4: stage 'fill': key 'max_cavity_diameter': 100000 amd allows up to"));
  CHECK(errorOf(paper("sampling_step: 0.2 amd")).empty()); // 825^2 samples
  // In cloud units: once the AMD is known.
  CHECK(errorOf(paper("sampling_step: 1e-6")).empty());
  CHECK_THAT(errorForAmd(paper("sampling_step: 1e-6"), 1.0),
             Contains("x.yaml:4: stage 'fill': key 'sampling_step': 1e-06 allows up to"));
  CHECK_THAT(errorForAmd(paper("sampling_step: 1e-6"), 1.0), Contains("for this scan's AMD 1"));
  CHECK(errorForAmd(paper("sampling_step: 0.5"), 1.0).empty());
  // The band fit (the default) does not sample at sampling_step ...
  CHECK(errorForAmd(fillWith("sampling_step: 1e-6"), 1.0).empty());
  // ... but at sampling_spacing local spacings: ((max_cavity_diameter + 2 rim_band) / sampling_spacing h)^2.
  CHECK_THAT(errorOf(fillWith("sampling_spacing: 0.0001")),
             Contains("x.yaml:3: stage 'fill': key 'sampling_spacing': 0.0001 allows up to 2.5e+12 patch samples"));
  CHECK_THAT(errorOf(fillWith("max_cavity_diameter: 100000 amd")), Contains("key 'max_cavity_diameter'"));
  CHECK(errorOf(fillWith("max_cavity_diameter: 1500 amd")).empty());
  CHECK(errorOf(fillWith("max_cavity_diameter: 1e9")).empty()); // cloud units: depends on the AMD
  CHECK_THAT(errorForAmd(fillWith("max_cavity_diameter: 1e4"), 1.0),
             Contains("key 'max_cavity_diameter': 10000 allows up to"));
  CHECK(errorForAmd(fillWith("max_cavity_diameter: 1e4"), 10.0).empty());

  // The same through per-cavity overrides, naming the entry's line.
  const std::string fill = "pipeline:\n  - stage: fill\n    fit: paper\ncavities:\n  - id: 2\n";
  CHECK_THAT(errorOf(fill + "    uv_margin: 1e300\n"),
             Contains("x.yaml:6: cavities entry: key 'uv_margin': '1e300' is out of range [0, 2]"));
  CHECK_THAT(errorOf(fill + "    sampling_step: 0.001 amd\n"),
             Contains("x.yaml:6: cavities entry: key 'sampling_step': 0.001 amd allows up to"));
  CHECK_THAT(errorForAmd(fill + "    sampling_step: 1e-5\n", 1.0),
             Contains("x.yaml:6: cavities entry: key 'sampling_step': 1e-05 allows up to"));
  CHECK_THAT(errorForAmd(fill + "    sampling_step: 1e30\n", 1.0), Contains("is out of range (0, 100] amd"));
  CHECK_THAT(errorOf("pipeline:\n  - stage: fill\ncavities:\n  - id: -3\n"),
             Contains("x.yaml:4: cavities entry: key 'id': '-3' is out of range"));
  CHECK_THAT(errorOf("pipeline:\n  - stage: fill\ncavities:\n  - id: 2\n    sampling_spacing: 1e-4\n"),
             Contains("x.yaml:5: cavities entry: key 'sampling_spacing': 0.0001 allows up to"));
}

TEST_CASE("duplicate keys and sections are errors naming the file and line", "[config]")
{
  using Catch::Contains;
  CHECK_THAT(errorOf("pipeline:\n  - stage: fill\n    degree: 2\n    degree: 3\n"),
             Contains("x.yaml:4: stage 'fill': key 'degree' given twice (first on line 3)"));
  CHECK_THAT(errorOf("pipeline:\n  - stage: fill\npipeline:\n  - stage: smoothing\n"),
             Contains("x.yaml:3: section 'pipeline' given twice (first on line 1)"));
  CHECK_THAT(errorOf("amd:\n  seed: 1\n  seed: 2\npipeline:\n  - stage: fill\n"),
             Contains("x.yaml:3: amd: key 'seed' given twice"));
  CHECK_THAT(errorOf("pipeline:\n  - stage: fill\ncavities:\n  - id: 1\n    skip: true\n    skip: false\n"),
             Contains("x.yaml:6: cavities entry: key 'skip' given twice"));
  CHECK_THAT(errorOf("pipeline:\n  - stage: fill\ncavities:\n  - sphere: {centre: [0, 0, 0], radius: 1, radius: 2}\n"),
             Contains("x.yaml:4: cavities entry sphere: key 'radius' given twice"));
  CHECK_THAT(errorOf("pipeline:\n  - stage: fill\n    stage: fill\n"), Contains("key 'stage' given twice"));
}

TEST_CASE("non-scalar keys and values give file, line, stage and key, never a yaml-cpp message", "[config]")
{
  using Catch::Contains;
  const auto no_yaml_cpp = [](const std::string& message) {
    CHECK(!message.empty());
    CHECK(message.find("yaml-cpp") == std::string::npos);
    CHECK(message.find("bad conversion") == std::string::npos);
  };
  const std::string key_list = errorOf("pipeline:\n  - stage: fill\n    [a, b]: 3\n");
  CHECK_THAT(key_list, Contains("x.yaml:3: stage 'fill': a key must be a plain name, got a list"));
  no_yaml_cpp(key_list);
  const std::string root_map = errorOf("? {a: 1}\n: 3\npipeline:\n  - stage: fill\n");
  CHECK_THAT(root_map, Contains("x.yaml:1: a key must be a plain name, got a map"));
  no_yaml_cpp(root_map);
  no_yaml_cpp(errorOf("amd:\n  [1]: 2\npipeline:\n  - stage: fill\n"));
  no_yaml_cpp(errorOf("pipeline:\n  - stage: fill\ncavities:\n  - {id: 1, {x: 1}: 2}\n"));
  const std::string value_map = errorOf(fillWith("degree: {a: 1}"));
  CHECK_THAT(value_map, Contains("x.yaml:3: stage 'fill': key 'degree'") && Contains("got a map"));
  CHECK_THAT(errorOf(fillWith("uv_margin: [1]")),
             Contains("x.yaml:3: stage 'fill': key 'uv_margin': expected a number, got a list"));
  CHECK_THAT(errorOf(fillWith("method: [robust]")), Contains("key 'method': expected one of robust, paper"));
  CHECK_THAT(errorOf("outputs:\n  cloud: {a: 1}\npipeline:\n  - stage: fill\n"),
             Contains("x.yaml:2: outputs: key 'cloud': expected text, got a map"));
}

TEST_CASE("errors of --set overrides name the override, not a line of the file", "[config]")
{
  using Catch::Contains;
  const std::string degree = errorOf(crass::defaultConfigText(), {"fill.degree=x"});
  CHECK_THAT(degree, Contains("--set 'fill.degree=x': stage 'fill': key 'degree'"));
  CHECK(degree.find("x.yaml") == std::string::npos);
  CHECK(degree.find("built-in default") == std::string::npos);
  CHECK_THAT(errorOf(crass::defaultConfigText(), {"amd.seed=-1"}),
             Contains("--set 'amd.seed=-1': amd: key 'seed': '-1' is out of range"));
  CHECK_THAT(errorOf(crass::defaultConfigText(), {"fill.uv_margin=1e300"}),
             Contains("--set 'fill.uv_margin=1e300': stage 'fill': key 'uv_margin'"));
  CHECK_THAT(errorOf(crass::defaultConfigText(), {"fill.fit=paper", "fill.sampling_step=0.001 amd"}),
             Contains("--set 'fill.sampling_step=0.001 amd': stage 'fill': key 'sampling_step': 0.001 amd allows"));
  CHECK_THAT(errorOf(crass::defaultConfigText(), {"fill.sampling_spacing=1e-4"}),
             Contains("--set 'fill.sampling_spacing=1e-4': stage 'fill': key 'sampling_spacing': 0.0001 allows"));
  CHECK_THAT(errorOf(crass::defaultConfigText(), {"fill.colour=3"}),
             Contains("--set 'fill.colour=3': stage 'fill': unknown key 'colour'"));
  CHECK_THAT(errorOf(crass::defaultConfigText(), {"outputs.colour=3"}),
             Contains("--set 'outputs.colour=3': outputs: unknown key 'colour'"));
  CHECK_THAT(errorOf(crass::defaultConfigText(), {"fill.degree=[2"}),
             Contains("--set 'fill.degree=[2': the value is not valid YAML"));
  // An override is applied after the file: it wins, and a valid one passes.
  const auto c = crass::parseConfig(fillWith("uv_margin: 0.2"), "x.yaml", {"fill.uv_margin=0.3"});
  CHECK(c.stages[0].number("uv_margin") == Approx(0.3));
  CHECK(c.stages[0].get("uv_margin").where.text.find("--set") == 0);
  CHECK(crass::parseConfig(crass::defaultConfigText(), "d", {"outputs.maps="}).outputs.maps.empty());
}

TEST_CASE("control bytes from a file or an override are escaped in messages", "[config]")
{
  const auto clean = [](const std::string& message) {
    CHECK(!message.empty());
    for (char c : message)
      CHECK((static_cast<unsigned char>(c) >= 0x20 && c != 0x7f));
  };
  const std::string key = errorOf("pipeline:\n  - stage: fill\n    deg\x1b[31mree: 3\n");
  clean(key);
  CHECK_THAT(key, Catch::Contains("unknown key 'deg\\x1B[31mree'"));
  clean(errorOf("pipeline:\n  - stage: \"fi\\x1b]0;pwned\\x07ll\"\n"));
  clean(errorOf(fillWith("uv_margin: \"1\\r2\"")));
  clean(errorOf(fillWith("method: \"rob\\x9bust\"")));
  clean(errorOf("se\x1b[2Jction: 1\npipeline:\n  - stage: fill\n"));
  clean(errorOf(crass::defaultConfigText(), {"fi\x1b[0mll.degree=3"}));
  clean(errorOf(crass::defaultConfigText(), {"fill.degree=\x1b"}));
  try {
    crass::parseConfig(fillWith("degree: 3"), "evil\x1b[1m.yaml", {"fill.nokey=1"});
  }
  catch (const crass::ConfigError& e) {
    clean(e.what());
  }
}

namespace {

/// "FILE|LINE|STAGE|KEY" of the ConfigError of parsing `yaml` as x.yaml with `sets`,
/// or of the AMD-dependent checks for `amd` > 0 ("" when none is thrown).
std::string
placeOf(const std::string& yaml, const std::vector<std::string>& sets = {}, double amd = 0.0)
{
  try {
    const crass::PipelineConfig c = crass::parseConfig(yaml, "x.yaml", sets);
    if (amd > 0.0)
      crass::checkForAmd(c, amd);
  }
  catch (const crass::ConfigError& e) {
    const crass::ConfigPlace& p = e.place();
    return p.file + "|" + std::to_string(p.line) + "|" + p.stage + "|" + p.key;
  }
  return "";
}

} // namespace

TEST_CASE("a ConfigError carries the file, line, stage and key its message names", "[config]")
{
  CHECK(placeOf(fillWith("degre: 3")) == "x.yaml|3|fill|degre");
  CHECK(placeOf(fillWith("uv_margin: 1e300")) == "x.yaml|3|fill|uv_margin");
  CHECK(placeOf(stageWith("fil", "a: 1")) == "x.yaml|2|fil|");
  CHECK(placeOf("amd:\n  seed: -1\npipeline:\n  - stage: fill\n") == "x.yaml|2|amd|seed");
  CHECK(placeOf("colour: red\npipeline:\n  - stage: fill\n") == "x.yaml|1||colour");
  CHECK(placeOf("pipeline: [\n") == "x.yaml|2||");
  CHECK(placeOf("- 1\n") == "x.yaml|0||");
  CHECK(placeOf("inputs: {a: 1}\npipeline:\n  - stage: fill\n") == "x.yaml|1|inputs|");
  CHECK(placeOf(fillWith("degree: 3") + "cavities:\n  - id: 2\n    degree: 9\n") == "x.yaml|6|cavities|degree");
  CHECK(placeOf(fillWith("degree: 3") + "cavities:\n  - sphere: {centre: [0, 0, 0], radius: -1}\n") ==
        "x.yaml|5|cavities|radius");
  CHECK(placeOf(fillWith("degree: 3") + "cavities:\n  - degree: 3\n") == "x.yaml|5|cavities|");
  CHECK(placeOf(stageWith("voxel_grid", "leaf_size: 0"), {}, 2.0) == "x.yaml|3|voxel_grid|leaf_size");
  // Overrides name no line; a missing stage names the file whose pipeline lacks it.
  CHECK(placeOf(fillWith("degree: 3"), {"fill.degre=3"}) == "|0|fill|degre");
  CHECK(placeOf(fillWith("degree: 3"), {"amd.seed=-1"}) == "|0|amd|seed");
  CHECK(placeOf(fillWith("degree: 3"), {"fill.degree=[2"}) == "|0|fill|degree");
  CHECK(placeOf(fillWith("degree: 3"), {"colour.x=1"}) == "|0|colour|x");
  CHECK(placeOf(fillWith("degree: 3"), {"voxel_grid.leaf_size=1"}) == "x.yaml|0|voxel_grid|leaf_size");
  CHECK(placeOf(fillWith("degree: 3"), {"fill"}) == "|0||");
}
