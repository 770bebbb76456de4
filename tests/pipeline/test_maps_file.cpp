#include <crass/io/atomic_file.h>
#include <crass/pipeline/maps_file.h>

#include "../support/temp_dir.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

namespace {

void
writeText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

const char* kAsciiHeader = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                           "property float z\nproperty double alpha_max\nproperty float centroid_offset\n"
                           "property uchar boundary\nproperty short cavity\nproperty float "
                           "extra\nend_header\n";

} // namespace

TEST_CASE("loadMaps reads ascii and big-endian maps, without normals too", "[maps_file]")
{
  crass::test::TempDir dir;
  writeText(dir.file("a.ply"), std::string(kAsciiHeader) + "1 2 3 0.5 nan 1 4 9\n4 5 6 nan 0.25 0 -1 9\n");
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
  std::string data = "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty "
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
  const auto refused = [&](const std::string& name, const std::string& text, const std::string& why) {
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
  refused("short.ply", std::string(kAsciiHeader) + "1 2 3 0.5 0.1 1 4 9\n", "unexpected end of file");
  refused("word.ply", std::string(kAsciiHeader) + "1 2 3 0.5 0.1 1 4 9\n1 2 x 0.5 0.1 1 4 9\n", "bad value 'x'");
  std::string truncated = kAsciiHeader;
  truncated.replace(truncated.find("ascii"), 5, "binary_little_endian");
  refused("truncated.ply", truncated + std::string(10, '\0'), "truncated");
  refused("list.ply",
          "ply\nformat ascii 1.0\nelement vertex 0\nproperty list uchar int "
          "x\nend_header\n",
          "'x' is a list");
}

TEST_CASE("loadMaps reads the robust test's maps where the file has them", "[maps_file]")
{
  crass::test::TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  crass::PointMaps written;
  written.points.resize(4);
  for (std::size_t i = 0; i < 4; ++i) {
    pcl::PointNormal& p = written.points[i];
    p.x = float(i);
    p.y = 2.0f * float(i);
    p.z = -1.0f;
    p.normal_x = p.normal_y = 0.0f;
    p.normal_z = 1.0f;
  }
  written.alpha_max = {0.5f, 4.5f, nan, 1.0f};
  written.centroid_offset = {0.1f, 0.2f, 0.3f, nan};
  written.boundary = {0, 1, 1, 0};
  written.cavity = {-1, 3, -1, -1};
  written.empty_circle = {0.75f, 3.25f, nan, 1.5f};
  written.local_spacing = {0.9f, nan, 1.125f, 2.0f};
  written.strength = {0, 2, 1, 0};

  for (const bool ascii : {false, true}) {
    INFO((ascii ? "ascii" : "binary"));
    const std::string path = dir.file(ascii ? "robust_a.ply" : "robust_b.ply");
    crass::saveMaps(path, written.points, written, !ascii);
    const crass::PointMaps m = crass::loadMaps(path);
    REQUIRE(m.size() == 4);
    REQUIRE(m.empty_circle.size() == 4);
    REQUIRE(m.local_spacing.size() == 4);
    REQUIRE(m.strength.size() == 4);
    for (std::size_t i = 0; i < 4; ++i) {
      INFO("point " << i);
      // Values round-trip exactly, NaN stays NaN.
      CHECK(std::isnan(m.empty_circle[i]) == std::isnan(written.empty_circle[i]));
      if (!std::isnan(written.empty_circle[i]))
        CHECK(m.empty_circle[i] == written.empty_circle[i]);
      CHECK(std::isnan(m.local_spacing[i]) == std::isnan(written.local_spacing[i]));
      if (!std::isnan(written.local_spacing[i]))
        CHECK(m.local_spacing[i] == written.local_spacing[i]);
      CHECK(m.strength[i] == written.strength[i]);
      // The fields before them are still read from their own columns.
      CHECK(m.points[i].y == written.points[i].y);
      CHECK(m.boundary[i] == written.boundary[i]);
      CHECK(m.cavity[i] == written.cavity[i]);
    }
    CHECK(std::isnan(m.alpha_max[2]));
    CHECK(m.alpha_max[1] == 4.5f);
  }

  // The same maps without the new properties (what crass wrote before): loaded, and
  // the new maps are absent.
  crass::PointMaps old = written;
  old.empty_circle.clear();
  old.local_spacing.clear();
  old.strength.clear();
  crass::saveMaps(dir.file("old.ply"), old.points, old);
  const crass::PointMaps o = crass::loadMaps(dir.file("old.ply"));
  REQUIRE(o.size() == 4);
  CHECK(o.empty_circle.empty());
  CHECK(o.local_spacing.empty());
  CHECK(o.strength.empty());
  CHECK(o.cavity == written.cavity);

  // Any one of them alone, in any type; a strength outside 0-255 reads as unknown.
  writeText(dir.file("some.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty "
                                  "float y\nproperty float z\nproperty float alpha_max\nproperty float "
                                  "centroid_offset\nproperty uchar boundary\nproperty int cavity\nproperty "
                                  "int strength\nend_header\n0 0 0 1 0 0 -1 2\n1 0 0 1 0 0 -1 300\n"
                                  "2 0 0 1 0 0 -1 -1\n");
  const crass::PointMaps some = crass::loadMaps(dir.file("some.ply"));
  CHECK(some.empty_circle.empty());
  CHECK(some.local_spacing.empty());
  CHECK(some.strength == std::vector<std::uint8_t>{2, 255, 255});
}

TEST_CASE("saveMaps and loadMaps agree on every property", "[maps_file]")
{
  crass::test::TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  pcl::PointCloud<pcl::PointXYZRGBNormal> points;
  points.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    points[i].x = 0.1f * float(i);
    points[i].y = -3.0f;
    points[i].z = 1e-7f * float(i + 1);
    points[i].normal_x = 1.0f;
    points[i].normal_y = points[i].normal_z = 0.0f;
    points[i].r = 7; // not written
  }
  crass::MapsValues values;
  values.alpha_max = {0.25f, nan, 3.0f};
  values.centroid_offset = {nan, 0.5f, 0.125f};
  values.boundary = {1, 0, 1};
  values.cavity = {2, -1, -1};

  for (const bool binary : {true, false}) {
    INFO((binary ? "binary" : "ascii"));
    const std::string path = dir.file(binary ? "b.ply" : "a.ply");
    crass::saveMaps(path, points, values, binary);
    const crass::PointMaps m = crass::loadMaps(path);
    REQUIRE(m.size() == 3);
    CHECK(m.has_normals);
    CHECK(m.empty_circle.empty()); // no robust maps given, none written
    CHECK(m.strength.empty());
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(m.points[i].x == points[i].x);
      CHECK(m.points[i].z == points[i].z);
      CHECK(m.points[i].normal_x == 1.0f);
      CHECK(std::isnan(m.alpha_max[i]) == std::isnan(values.alpha_max[i]));
      CHECK(std::isnan(m.centroid_offset[i]) == std::isnan(values.centroid_offset[i]));
    }
    CHECK(m.alpha_max[2] == 3.0f);
    CHECK(m.centroid_offset[2] == 0.125f);
    CHECK(m.boundary == values.boundary);
    CHECK(m.cavity == values.cavity);
  }

  // The comment names the units of what the file holds, the robust maps only when
  // written.
  std::ifstream in(dir.file("b.ply"), std::ios::binary);
  std::string header, line;
  while (std::getline(in, line) && line != "end_header")
    header += line + "\n";
  CHECK(header.find("comment crass maps: alpha_max (radians), centroid_offset (cloud "
                    "units), boundary (0/1), cavity (-1 or the cavity id of a boundary "
                    "point)\n") != std::string::npos);
  CHECK(header.find("strength") == std::string::npos);

  // A value vector that does not match the points is refused, naming the file.
  crass::MapsValues short_values = values;
  short_values.cavity.pop_back();
  CHECK_THROWS_WITH(crass::saveMaps(dir.file("c.ply"), points, short_values),
                    Catch::Contains(dir.file("c.ply")) && Catch::Contains("cavity"));
  crass::MapsValues half_robust = values;
  half_robust.strength = {0, 1, 2}; // without empty_circle and local_spacing
  CHECK_THROWS_AS(crass::saveMaps(dir.file("d.ply"), points, half_robust), crass::IoError);
}
