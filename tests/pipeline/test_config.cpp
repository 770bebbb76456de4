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
