#include "viewer_fixture.h"

#include <crass/viewer/maps_file.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>

TEST_CASE("loadMaps reads the maps PLY that crass writes", "[maps_file]")
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  const crass::PointMaps maps = crass::loadMaps(demo.maps);
  REQUIRE(maps.size() == demo.points);
  CHECK(maps.has_normals);
  REQUIRE(maps.alpha_max.size() == maps.size());
  REQUIRE(maps.cavity.size() == maps.size());

  const crass::LoadedCloud scan = crass::loadCloud(demo.scan);
  std::size_t boundary = 0, in_cavity = 0, finite_alpha = 0;
  for (std::size_t i = 0; i < maps.size(); ++i) {
    // Same points, in the same order, as the scan the selection ran on.
    REQUIRE(maps.points[i].getVector3fMap() == scan.cloud->at(i).getVector3fMap());
    boundary += maps.boundary[i];
    finite_alpha += std::isfinite(maps.alpha_max[i]);
    if (maps.cavity[i] >= 0) {
      ++in_cavity;
      CHECK(maps.boundary[i] == 1); // only boundary points belong to cavities
    }
    CHECK(std::abs(maps.points[i].getNormalVector3fMap().norm() - 1.0f) < 1e-4f);
  }
  CHECK(finite_alpha == maps.size()); // all_wedge_angles was set
  CHECK(boundary > 0);
  CHECK(in_cavity > 0);
  CHECK(in_cavity <= boundary);
}

namespace {

void
writeText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

const char* kAsciiHeader =
    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
    "property float z\nproperty double alpha_max\nproperty float centroid_offset\n"
    "property uchar boundary\nproperty short cavity\nproperty float "
    "extra\nend_header\n";

} // namespace

TEST_CASE("loadMaps reads ascii and big-endian maps, without normals too",
          "[maps_file]")
{
  crass::test::TempDir dir;
  writeText(dir.file("a.ply"),
            std::string(kAsciiHeader) + "1 2 3 0.5 nan 1 4 9\n4 5 6 nan 0.25 0 -1 9\n");
  const crass::PointMaps a = crass::loadMaps(dir.file("a.ply"));
  REQUIRE(a.size() == 2);
  CHECK(!a.has_normals);
  CHECK(std::isnan(a.points[0].normal_x));
  CHECK(a.points[1].y == 5.0f);
  CHECK(a.alpha_max[0] == 0.5f);
  CHECK(std::isnan(a.alpha_max[1]));
  CHECK(std::isnan(a.centroid_offset[0]));
  CHECK(a.boundary == std::vector<std::uint8_t>{1, 0});
  CHECK(a.cavity == std::vector<int>{4, -1});

  // Big endian: one vertex, float x y z nx ny nz alpha_max centroid_offset, uchar, int.
  std::string data =
      "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty "
      "float y\n"
      "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
      "property float alpha_max\nproperty float centroid_offset\nproperty uchar "
      "boundary\n"
      "property int cavity\nend_header\n";
  const auto be = [&](const void* value, int bytes) {
    const unsigned char* b = static_cast<const unsigned char*>(value);
    for (int k = bytes - 1; k >= 0; --k)
      data.push_back(static_cast<char>(b[k]));
  };
  for (float v : {1.5f, -2.0f, 3.0f, 0.0f, 0.0f, 1.0f, 4.25f, 0.125f})
    be(&v, 4);
  data.push_back(1);
  const int id = 7;
  be(&id, 4);
  writeText(dir.file("b.ply"), data);
  const crass::PointMaps b = crass::loadMaps(dir.file("b.ply"));
  REQUIRE(b.size() == 1);
  CHECK(b.has_normals);
  CHECK(b.points[0].x == 1.5f);
  CHECK(b.points[0].y == -2.0f);
  CHECK(b.points[0].normal_z == 1.0f);
  CHECK(b.alpha_max[0] == 4.25f);
  CHECK(b.centroid_offset[0] == 0.125f);
  CHECK(b.cavity[0] == 7);
}

TEST_CASE("loadMaps refuses bad files with one line naming the file", "[maps_file]")
{
  crass::test::TempDir dir;
  const auto refused = [&](const std::string& name, const std::string& text,
                           const std::string& why) {
    writeText(dir.file(name), text);
    try {
      crass::loadMaps(dir.file(name));
      FAIL("no error for " << name);
    }
    catch (const crass::IoError& e) {
      const std::string message = e.what();
      INFO(message);
      CHECK(message.find(dir.file(name)) == 0);
      CHECK(message.find(why) != std::string::npos);
      CHECK(message.find('\n') == std::string::npos);
    }
  };
  CHECK_THROWS_AS(crass::loadMaps(dir.file("missing.ply")), crass::IoError);
  refused("empty.ply", "", "empty");
  refused("text.ply", "hello\n", "not a PLY");
  refused("noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", "end_header");
  refused("scan.ply",
          "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
          "y\nproperty float z\n"
          "end_header\n1 2 3\n",
          "alpha_max, centroid_offset, boundary, cavity");
  refused("short.ply", std::string(kAsciiHeader) + "1 2 3 0.5 0.1 1 4 9\n",
          "ends early");
  refused("word.ply",
          std::string(kAsciiHeader) + "1 2 3 0.5 0.1 1 4 9\n1 2 x 0.5 0.1 1 4 9\n",
          "not a number");
  std::string truncated = kAsciiHeader;
  truncated.replace(truncated.find("ascii"), 5, "binary_little_endian");
  refused("truncated.ply", truncated + std::string(10, '\0'), "truncated");
  refused("list.ply",
          "ply\nformat ascii 1.0\nelement vertex 0\nproperty list uchar int "
          "x\nend_header\n",
          "list property");
}
