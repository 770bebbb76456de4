// `crass synth body --sampling relaxed|poisson|random|scanlines|adaptive` and the
// options that go with the modes (--relax, --line-spacing, --contrast, --noise).
#include "cli_fixture.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>

using crass::test::Sandbox;

namespace {

std::string
bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Nearest-neighbour distances' coefficient of variation (std / mean), brute force.
double
spacingSpread(const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud)
{
  std::vector<double> d(cloud.size(), 1e30);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    for (std::size_t j = i + 1; j < cloud.size(); ++j) {
      const double e = (cloud[i].getVector3fMap() - cloud[j].getVector3fMap()).norm();
      d[i] = std::min(d[i], e);
      d[j] = std::min(d[j], e);
    }
  double sum = 0.0, sum2 = 0.0;
  for (const double x : d) {
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / double(d.size());
  return std::sqrt(std::max(0.0, sum2 / double(d.size()) - mean * mean)) / mean;
}

} // namespace

TEST_CASE("crass synth body writes every sampling mode", "[cli][synth]")
{
  Sandbox box;
  std::map<std::string, double> spread;
  for (const char* mode : {"relaxed", "poisson", "random", "scanlines", "adaptive"}) {
    INFO(mode);
    const std::string out = std::string(mode) + ".ply";
    const auto r = box.crass("synth body -o " + out + " --points 5000 --sampling " + mode);
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK(r.output.find(std::string("sampling ") + mode) != std::string::npos);
    const crass::LoadedCloud body = crass::loadCloud(box.path(out));
    CHECK(body.cloud->size() == 5000);
    CHECK(body.has_normals);
    spread[mode] = spacingSpread(*body.cloud);
  }
  // The modes differ the way `crass synth --help` says (std/mean of the spacing on 1M
  // points: relaxed 4 %, Poisson 9 %, adaptive 20 %, random 52 %).
  CHECK(spread["relaxed"] < spread["poisson"]);
  CHECK(spread["poisson"] < spread["adaptive"]);
  CHECK(spread["adaptive"] < spread["random"]);
  CHECK(spread["random"] > 0.4);

  // Poisson is the dart throwing of relaxed without the repulsion steps.
  const auto r = box.crass("synth body -o r0.ply --points 5000 --sampling relaxed --relax 0 --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(bytes(box.path("poisson.ply")) == bytes(box.path("r0.ply")));
}

TEST_CASE("crass synth body rejects bad sampling options with one line naming the option", "[cli][synth]")
{
  Sandbox box;
  const std::vector<std::pair<std::string, std::string>> bad{
      {"body --sampling bogus", "--sampling"},
      {"body --sampling POISSON", "--sampling"},
      {"body --sampling", "--sampling"},
      {"sphere --sampling poisson", "--sampling"},
      {"plane --sampling random", "--sampling"},
      {"body --sampling scanlines --line-spacing 0.1", "--line-spacing"},
      {"body --sampling scanlines --line-spacing 30", "--line-spacing"},
      {"body --sampling scanlines --line-spacing wide", "--line-spacing"},
      {"body --sampling poisson --line-spacing 3", "--line-spacing"},
      {"body --sampling adaptive --contrast 0.5", "--contrast"},
      {"body --sampling adaptive --contrast 200", "--contrast"},
      {"body --contrast 4", "--contrast"},
      {"body --sampling random --relax 4", "--relax"},
      {"body --relax -2", "--relax"},
      {"body --sampling poisson --noise -1", "--noise"},
      {"body --sampling poisson --noise loud", "--noise"},
  };
  for (const auto& [args, option] : bad) {
    INFO("crass synth " << args << " -o out.ply");
    const std::size_t space = args.find(' ');
    const auto r = box.crass("synth " + args.substr(0, space) + " -o out.ply --points 3000" + args.substr(space));
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(option) != std::string::npos);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_FALSE(box.exists("out.ply"));
  }
}

TEST_CASE("an option whose value is left out is named, not fed the next option", "[cli][synth]")
{
  Sandbox box;
  const auto r = box.crass("synth body -o out.ply --sampling --quiet");
  CHECK(r.status == 2);
  CHECK(r.output.find("option --sampling needs a value") != std::string::npos);
  CHECK(!std::ifstream(box.path("out.ply")).good());
}
