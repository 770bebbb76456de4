#include <crass/pipeline/cavity_override.h>
#include <crass/pipeline/errors.h>

#include <catch2/catch.hpp>

TEST_CASE("cavity overrides select by id, sphere and box", "[cavity_override]")
{
  const auto overrides = crass::parseCavityOverrides(
      YAML::Load("- {id: 3, degree: [4, 4]}\n"
                 "- {sphere: {centre: [0, 0, 0], radius: 2 amd}, skip: true}\n"
                 "- {box: {min: [10, 10, 10], max: [0, 0, 0]}, sampling_step: 0.5 amd}\n"),
      "o.yaml");
  REQUIRE(overrides.size() == 3);
  crass::Cavity c3;
  c3.id = 3;
  crass::Cavity c4;
  c4.id = 4;
  const Eigen::Vector3d far(100, 0, 0), near(1, 0, 0), inside(5, 5, 5);
  CHECK(overrides[0].selects(c3, far, 1.0));
  CHECK(!overrides[0].selects(c4, far, 1.0));
  CHECK(overrides[1].selects(c4, near, 1.0));
  CHECK(!overrides[1].selects(c4, near, 0.4));  // radius 2 amd = 0.8 < 1
  CHECK(overrides[2].selects(c4, inside, 1.0)); // corners given in any order
  CHECK(!overrides[2].selects(c4, far, 1.0));

  crass::PatchParameters p;
  overrides[0].apply(p, 1.0);
  CHECK(p.degree_u == 4);
  CHECK(p.degree_v == 4);
  CHECK(!p.skip);
  overrides[1].apply(p, 1.0);
  CHECK(p.skip);
  overrides[2].apply(p, 1.0);
  CHECK(p.sampling_step.isAmd());
  CHECK(p.sampling_step.value == Approx(0.5));
}

TEST_CASE("bad cavity overrides are errors naming the line", "[cavity_override]")
{
  CHECK_THROWS_WITH(crass::parseCavityOverrides(YAML::Load("- {degree: 3}\n"), "o.yaml"),
                    Catch::Contains("exactly one of"));
  CHECK_THROWS_WITH(crass::parseCavityOverrides(YAML::Load("- id: 1\n  colour: red\n"), "o.yaml"),
                    Catch::Contains("o.yaml:2") && Catch::Contains("unknown key 'colour'"));
  CHECK_THROWS_WITH(crass::parseCavityOverrides(YAML::Load("- {sphere: {centre: [0, 0]}}\n"), "o.yaml"),
                    Catch::Contains("sphere"));
  CHECK_THROWS(crass::parseCavityOverrides(YAML::Load("{id: 1}"), "o.yaml"));
}
