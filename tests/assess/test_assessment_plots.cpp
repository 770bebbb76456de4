#include "../support/temp_dir.h"
#include "fixtures.h"

#include <crass/assess/assessment_plots.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace crass;

namespace {

std::string
slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

using crass::test::TempDir;

} // namespace

TEST_CASE("writeAssessmentPlots writes a histogram and a map per cavity and overall", "[assessment_plots]")
{
  const test::CutSphere s = test::cutSphere();
  const Assessment oracle = test::assess(s, test::filledWith(s, test::oracleFill(s)));
  // A second, worse fill: the oracle pushed out by 1 AMD.
  test::Cloud pushed = test::oracleFill(s);
  for (auto& p : pushed)
    p.getVector3fMap() += float(oracle.amd) * p.getNormalVector3fMap();
  const Assessment worse = test::assess(s, test::filledWith(s, pushed));

  TempDir a, b;
  std::vector<std::string> first, second;
  try {
    first = writeAssessmentPlots(oracle, (a.path() / "plots").string());
    second = writeAssessmentPlots(worse, (b.path() / "plots").string());
  }
  catch (const std::runtime_error& e) {
    if (std::string(e.what()).find("X display") != std::string::npos) {
      WARN("skipped: " << e.what());
      return;
    }
    throw;
  }
  REQUIRE(first.size() == 2 + 2 * 3);
  REQUIRE(second.size() == first.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    INFO(first[k]);
    const std::string x = slurp(first[k]);
    const std::string y = slurp(second[k]);
    REQUIRE(x.size() > 1000);
    CHECK(x.compare(1, 3, "PNG") == 0);
    CHECK(std::filesystem::path(first[k]).filename() == std::filesystem::path(second[k]).filename());
    CHECK(x != y);
  }
  CHECK(std::filesystem::path(first[0]).filename() == "overall_histogram.png");
  CHECK(std::filesystem::path(first[1]).filename() == "overall_map.png");
  CHECK(std::filesystem::path(first[2]).filename() == "cavity_0_histogram.png");
  CHECK(std::filesystem::path(first[3]).filename() == "cavity_0_map.png");
}
