#include "../support/temp_dir.h"

#include <crass/assess/cavity_list.h>
#include <crass/io/atomic_file.h>

#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <vector>

using namespace crass;

namespace {

std::vector<ArtificialCavity>
sampleCavities()
{
  ArtificialCavity disc;
  disc.id = 0;
  disc.shape = CavityShape::Disc;
  disc.centre = Eigen::Vector3d(1.5, -2.25, 100.0);
  disc.normal = Eigen::Vector3d(0.0, 0.0, 1.0);
  disc.axis = Eigen::Vector3d(1.0, 0.0, 0.0);
  disc.radius = disc.radius2 = 4.5;
  disc.points = 120;
  ArtificialCavity blob;
  blob.id = 7;
  blob.shape = CavityShape::Blob;
  blob.centre = Eigen::Vector3d(-10.0, 0.125, 3.0);
  blob.normal = Eigen::Vector3d(0.0, 1.0, 0.0);
  blob.axis = Eigen::Vector3d(0.0, 0.0, -1.0);
  blob.radius = blob.radius2 = 6.0;
  blob.harmonics = {0.25, -0.125, 0.0625};
  blob.phases = {0.5, 1.5, 2.75};
  blob.points = 333;
  ArtificialCavity ellipse;
  ellipse.id = 3;
  ellipse.shape = CavityShape::Ellipse;
  ellipse.centre = Eigen::Vector3d(0.0, 0.0, 0.0);
  ellipse.normal = Eigen::Vector3d(1.0, 0.0, 0.0);
  ellipse.axis = Eigen::Vector3d(0.0, 1.0, 0.0);
  ellipse.radius = 8.0;
  ellipse.radius2 = 2.5;
  ellipse.points = 41;
  return {disc, blob, ellipse};
}

void
writeText(const std::string& path, const std::string& text)
{
  std::ofstream(path) << text;
}

/// The message of the IoError readCavityList throws for `text`.
std::string
readError(const test::TempDir& dir, const std::string& text)
{
  const std::string path = dir.file("bad.json");
  writeText(path, text);
  try {
    readCavityList(path);
  }
  catch (const IoError& e) {
    return e.what();
  }
  return "(no error)";
}

} // namespace

TEST_CASE("the cavity list reads back what was written", "[cavity_list]")
{
  const test::TempDir dir("crass_cavity_list");
  const std::vector<ArtificialCavity> written = sampleCavities();
  writeCavityList(dir.file("c.json"), written, "scan.ply", 0.75);
  const std::vector<ArtificialCavity> read = readCavityList(dir.file("c.json"));
  REQUIRE(read.size() == written.size());
  for (std::size_t k = 0; k < read.size(); ++k) {
    const ArtificialCavity& w = written[k];
    const ArtificialCavity& r = read[k];
    INFO("cavity " << w.id);
    CHECK(r.id == w.id);
    CHECK(r.shape == w.shape);
    CHECK(r.centre == w.centre);
    CHECK(r.normal == w.normal);
    CHECK(r.axis == w.axis);
    CHECK(r.radius == w.radius);
    CHECK(r.radius2 == w.radius2);
    CHECK(r.harmonics == w.harmonics);
    CHECK(r.phases == w.phases);
    CHECK(r.points == w.points);
  }
}

TEST_CASE("the cavity list JSON names the source and the AMD", "[cavity_list]")
{
  const std::string text = cavityListJson(sampleCavities(), "scan.ply", 0.75);
  CHECK(text.find("\"source\": \"scan.ply\"") != std::string::npos);
  CHECK(text.find("\"amd\": 0.75") != std::string::npos);
  CHECK(text.back() == '\n');
  // Harmonics and phases only for blobs.
  CHECK(text.find("\"harmonics\"") == text.rfind("\"harmonics\""));
}

TEST_CASE("a cavity list with only the required fields takes the defaults", "[cavity_list]")
{
  const test::TempDir dir("crass_cavity_list");
  writeText(dir.file("min.json"), R"({"cavities": [{"id": 4, "centre": [1, 2, 3], "normal": [0, 0, 1]}]})");
  const std::vector<ArtificialCavity> read = readCavityList(dir.file("min.json"));
  REQUIRE(read.size() == 1);
  CHECK(read[0].id == 4);
  CHECK(read[0].shape == CavityShape::Disc);
  CHECK(read[0].axis.dot(read[0].normal) == Approx(0.0).margin(1e-12));
  CHECK(read[0].axis.norm() == Approx(1.0));
}

TEST_CASE("a bad cavity list is one IoError line naming the file", "[cavity_list]")
{
  const test::TempDir dir("crass_cavity_list");
  const std::string path = dir.file("bad.json");
  const std::vector<std::string> bad{
      "{\"cavities\": [",                                                 // broken JSON
      "42",                                                               // no object
      "[1, 2]",                                                           // a list
      "{\"holes\": []}",                                                  // no cavities
      "{\"cavities\": [{\"centre\": [0, 0, 0], \"normal\": [0, 0, 1]}]}", // no id
      "{\"cavities\": [{\"id\": 1, \"centre\": [0, 0], \"normal\": [0, 0, 1]}]}",
      "{\"cavities\": [{\"id\": \"x\", \"centre\": [0, 0, 0], \"normal\": [0, 0, 1]}]}",
      "{\"cavities\": [{\"id\": 1, \"shape\": \"star\", \"centre\": [0, 0, 0], \"normal\": [0, 0, 1]}]}",
  };
  for (const std::string& text : bad) {
    INFO(text);
    const std::string message = readError(dir, text);
    CHECK(message.rfind(path + ": ", 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
  }
  CHECK_THROWS_AS(readCavityList(dir.file("missing.json")), IoError);
}
