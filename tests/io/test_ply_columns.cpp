#include "fixtures.h"

#include <crass/io/ply_columns.h>
#include <crass/io/ply_reader.h>

#include <cmath>
#include <limits>

using namespace test_io;

TEST_CASE("writePlyColumns and readPlyColumns round-trip every type exactly", "[ply_columns]")
{
  TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> f = {0.1f, -2.5e-8f, nan, 3.0e38f};
  const std::vector<double> d = {0.1, -1.0 / 3.0, 1e300, -0.0};
  const std::vector<std::int8_t> i8 = {-128, 0, 5, 127};
  const std::vector<std::uint8_t> u8 = {0, 1, 200, 255};
  const std::vector<std::int16_t> i16 = {-32768, -1, 0, 32767};
  const std::vector<std::uint16_t> u16 = {0, 1, 40000, 65535};
  const std::vector<std::int32_t> i32 = {-2147483647 - 1, -1, 7, 2147483647};
  const std::vector<std::uint32_t> u32 = {0, 1, 3000000000u, 4294967295u};
  const std::vector<crass::PlyColumn> columns = {crass::plyColumn("f", f),     crass::plyColumn("d", d),
                                                 crass::plyColumn("i8", i8),   crass::plyColumn("u8", u8),
                                                 crass::plyColumn("i16", i16), crass::plyColumn("u16", u16),
                                                 crass::plyColumn("i32", i32), crass::plyColumn("u32", u32)};
  const std::vector<std::string> names = {"u32", "f", "missing", "d", "i8", "u8", "i16", "u16", "i32"};
  for (const bool binary : {true, false}) {
    INFO((binary ? "binary" : "ascii"));
    const std::string path = dir.file(binary ? "b.ply" : "a.ply");
    crass::PlyWriteOptions options;
    options.binary = binary;
    options.comment = "a test";
    crass::writePlyColumns(path, f.size(), columns, options);
    const std::string bytes = readBytes(path);
    CHECK(bytes.find("comment a test\nelement vertex 4\nproperty float f\nproperty "
                     "double d\nproperty char i8\nproperty uchar u8\nproperty short "
                     "i16\nproperty ushort u16\nproperty int i32\nproperty uint "
                     "u32\nend_header\n") != std::string::npos);

    const crass::PlyColumns read = crass::readPlyColumns(path, names);
    REQUIRE(read.count == 4);
    REQUIRE(read.values.size() == names.size());
    CHECK_FALSE(read.values[2].has_value()); // not in the file: no error
    for (std::size_t k : {0, 1, 3, 4, 5, 6, 7, 8})
      REQUIRE(read.values[k].has_value());
    for (std::size_t i = 0; i < 4; ++i) {
      CHECK((*read.values[0])[i] == double(u32[i]));
      CHECK(std::isnan((*read.values[1])[i]) == std::isnan(f[i]));
      if (!std::isnan(f[i]))
        CHECK(float((*read.values[1])[i]) == f[i]);
      CHECK((*read.values[3])[i] == d[i]);
      CHECK((*read.values[4])[i] == double(i8[i]));
      CHECK((*read.values[5])[i] == double(u8[i]));
      CHECK((*read.values[6])[i] == double(i16[i]));
      CHECK((*read.values[7])[i] == double(u16[i]));
      CHECK((*read.values[8])[i] == double(i32[i]));
    }
  }
}

TEST_CASE("plyColumn reads a member of the points without a copy", "[ply_columns]")
{
  TempDir dir;
  const Cloud cloud = makeCloud(50);
  crass::writePlyColumns(dir.file("c.ply"), cloud.size(),
                         {crass::plyColumn("x", cloud, &pcl::PointXYZRGBNormal::x),
                          crass::plyColumn("green", cloud, &pcl::PointXYZRGBNormal::g),
                          crass::plyColumn("nz", cloud, &pcl::PointXYZRGBNormal::normal_z)});
  // The columns hold what the points held.
  const crass::PlyColumns read = crass::readPlyColumns(dir.file("c.ply"), {"nz", "green"});
  REQUIRE(read.count == cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    CHECK(float((*read.values[0])[i]) == cloud[i].normal_z);
    CHECK((*read.values[1])[i] == double(cloud[i].g));
  }
  const pcl::PointCloud<pcl::PointXYZRGBNormal> empty;
  CHECK(crass::plyColumn("x", empty, &pcl::PointXYZRGBNormal::x).data == nullptr);
  CHECK_THROWS_AS(crass::writePlyColumns(dir.file("e.ply"), 1,
                                         {crass::plyColumn("x", empty, &pcl::PointXYZRGBNormal::x)}),
                  crass::IoError);
}

TEST_CASE("readPlyColumns skips what it was not asked for and refuses a list asked for", "[ply_columns]")
{
  TempDir dir;
  // A face element before the vertices and a list property among them, in ascii and
  // big-endian binary.
  writeBytes(dir.file("a.ply"), "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                                "element vertex 2\nproperty float a\nproperty list uchar float l\nproperty "
                                "short b\nend_header\n3 0 1 2\n1.5 2 9 9 -4\n2.5 0 7\n");
  Bytes big(true);
  big.put<std::uint8_t>(1).put<std::int32_t>(0); // the face: one index
  big.put(1.5f).put<std::uint8_t>(2).put(9.0f).put(9.0f).put<std::int16_t>(-4);
  big.put(2.5f).put<std::uint8_t>(0).put<std::int16_t>(7);
  writeBytes(dir.file("b.ply"), "ply\nformat binary_big_endian 1.0\nelement face 1\nproperty list uchar int "
                                "vertex_indices\nelement vertex 2\nproperty float a\nproperty list uchar "
                                "float l\nproperty short b\nend_header\n" +
                                    big.str());
  for (const char* name : {"a.ply", "b.ply"}) {
    INFO(name);
    const crass::PlyColumns read = crass::readPlyColumns(dir.file(name), {"b", "a"});
    REQUIRE(read.count == 2);
    CHECK(*read.values[0] == std::vector<double>{-4.0, 7.0});
    CHECK(*read.values[1] == std::vector<double>{1.5, 2.5});
    CHECK_THROWS_WITH(crass::readPlyColumns(dir.file(name), {"l"}),
                      Catch::Contains(dir.file(name)) && Catch::Contains("'l' is a list"));
  }
  // A truncated binary file is refused as loadPly refuses it.
  writeBytes(dir.file("t.ply"), "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float "
                                "a\nend_header\n" +
                                    std::string(8, '\0'));
  CHECK_THROWS_WITH(crass::readPlyColumns(dir.file("t.ply"), {"a"}), Catch::Contains("truncated"));
}
