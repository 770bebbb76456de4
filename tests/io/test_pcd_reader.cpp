#include "fixtures.h"

#include <crass/io/pcd_reader.h>

using namespace test_io;

namespace {

std::string
pcdHeader(const std::string& fields,
          const std::string& sizes,
          const std::string& types,
          const std::string& counts,
          std::size_t width,
          std::size_t height,
          const std::string& data)
{
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " +
         types + "\nCOUNT " + counts + "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(width * height) + "\nDATA " + data + "\n";
}

/// The fields of `cloud` as PCL lays them out, with a 2-byte padding field `_` of
/// COUNT 3 between rgb and cavity; `soa` stores them field after field, as
/// binary_compressed does after decompression.
std::string
pclRecords(const Cloud& cloud, const std::vector<int>& labels, bool soa)
{
  std::vector<std::string> columns(9);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    const float values[6] = {p.x, p.y, p.z, p.normal_x, p.normal_y, p.normal_z};
    for (int f = 0; f < 6; ++f)
      columns[f] += Bytes().put(values[f]).str();
    columns[6] +=
        Bytes().put(std::uint32_t(p.a) << 24 | std::uint32_t(p.r) << 16 | std::uint32_t(p.g) << 8 | p.b).str();
    columns[7] += std::string(6, char(0x55));
    columns[8] += Bytes().put(std::int32_t(labels[i])).str();
  }
  std::string out;
  if (soa) {
    for (const std::string& column : columns)
      out += column;
    return out;
  }
  const std::size_t widths[9] = {4, 4, 4, 4, 4, 4, 4, 6, 4};
  for (std::size_t i = 0; i < cloud.size(); ++i)
    for (int f = 0; f < 9; ++f)
      out += columns[f].substr(i * widths[f], widths[f]);
  return out;
}

const char* const pcl_fields = "x y z normal_x normal_y normal_z rgb _ cavity";
const char* const pcl_sizes = "4 4 4 4 4 4 4 2 4";
const char* const pcl_types = "F F F F F F U U I";
const char* const pcl_counts = "1 1 1 1 1 1 1 3 1";

} // namespace

TEST_CASE("PCD ascii as PCL writes it, with skipped and multi-count fields", "[pcd_reader]")
{
  const std::string text = pcdHeader("x y z rgb normal_x normal_y normal_z curvature fpfh _ cavity",
                                     "4 4 4 4 4 4 4 4 4 1 2", "F F F U F F F F F U I", "1 1 1 1 1 1 1 1 3 2 1", 2, 1,
                                     "ascii") +
                           "1 2 3 4278255360 0 0 1 0.5 9 9 9 0 0 5\n"
                           "nan nan nan 16711680 1 0 0 0 1 2 3 4 5 -3\n";
  TempDir dir;
  writeBytes(dir.file("a.pcd"), text);
  const crass::LoadedCloud loaded = crass::loadPcd(dir.file("a.pcd"));
  CHECK(loaded.format == "pcd ascii");
  CHECK(loaded.has_normals);
  CHECK(loaded.has_colour);
  REQUIRE(loaded.cloud->size() == 2);
  const auto& a = loaded.cloud->at(0);
  CHECK(a.z == 3.0f);
  CHECK((int(a.r) == 0 && int(a.g) == 255 && int(a.b) == 0));
  CHECK(a.normal_z == 1.0f);
  CHECK(a.curvature == 0.5f);
  const auto& b = loaded.cloud->at(1);
  CHECK(std::isnan(b.x));
  CHECK((int(b.r) == 255 && int(b.g) == 0 && int(b.b) == 0));
  CHECK(loaded.cavity == std::vector<int>{5, -3});
  CHECK_FALSE(loaded.cloud->is_dense);
}

TEST_CASE("PCD ascii rgb written as a float, as old PCL versions did", "[pcd_reader]")
{
  const std::uint32_t packed = 0x3F0A141Eu; // r 10, g 20, b 30 (the top byte is ignored)
  float as_float;
  std::memcpy(&as_float, &packed, 4);
  std::ostringstream line;
  line.precision(9);
  line << "0.5 -1 2 " << as_float << "\n";
  TempDir dir;
  writeBytes(dir.file("f.pcd"), pcdHeader("x y z rgb", "4 4 4 4", "F F F F", "1 1 1 1", 1, 1, "ascii") + line.str());
  const crass::LoadedCloud loaded = crass::loadPcd(dir.file("f.pcd"));
  REQUIRE(loaded.cloud->size() == 1);
  const auto& p = loaded.cloud->at(0);
  CHECK((int(p.r) == 10 && int(p.g) == 20 && int(p.b) == 30 && int(p.a) == 255));
  CHECK_FALSE(loaded.has_normals);
  CHECK(std::isnan(p.normal_x));
}

TEST_CASE("PCD binary with mixed types and rgba", "[pcd_reader]")
{
  const std::string header = pcdHeader("x y z intensity normal_x normal_y normal_z rgba cavity", "8 4 2 4 4 4 4 4 1",
                                       "F F I F F F F U U", "1 1 1 2 1 1 1 1 1", 2, 1, "binary");
  Bytes body;
  body.put(0.125).put(-7.5f).put(std::int16_t(-12)).put(1.0f).put(2.0f).put(0.0f).put(1.0f).put(0.0f);
  body.put(std::uint32_t(0x80102030u)).put(std::uint8_t(200));
  body.put(1e300).put(0.0f).put(std::int16_t(12)).put(1.0f).put(2.0f).put(0.0f).put(0.0f).put(-1.0f);
  body.put(std::uint32_t(0xFF000000u)).put(std::uint8_t(0));
  TempDir dir;
  writeBytes(dir.file("b.pcd"), header + body.str());
  const crass::LoadedCloud loaded = crass::loadPcd(dir.file("b.pcd"));
  CHECK(loaded.format == "pcd binary");
  REQUIRE(loaded.cloud->size() == 2);
  const auto& a = loaded.cloud->at(0);
  CHECK(a.x == 0.125f);
  CHECK(a.y == -7.5f);
  CHECK(a.z == -12.0f);
  CHECK(a.normal_y == 1.0f);
  CHECK((int(a.r) == 0x10 && int(a.g) == 0x20 && int(a.b) == 0x30 && int(a.a) == 0x80));
  CHECK(std::isinf(loaded.cloud->at(1).x)); // a double beyond float range
  CHECK(loaded.cloud->at(1).normal_z == -1.0f);
  CHECK(loaded.cavity == std::vector<int>{200, 0});
}

TEST_CASE("PCD binary_compressed with back references and with literal runs only", "[pcd_reader]")
{
  Cloud cloud = makeCloud(300);
  cloud[10].x = cloud[10].y = cloud[10].z = std::numeric_limits<float>::quiet_NaN();
  const std::vector<int> labels = makeLabels(cloud.size());
  const std::string soa = pclRecords(cloud, labels, true);
  const std::string header = pcdHeader(pcl_fields, pcl_sizes, pcl_types, pcl_counts, 20, 15, "binary_compressed");

  std::string literal_only;
  for (std::size_t k = 0; k < soa.size(); k += 32) {
    const std::size_t n = std::min<std::size_t>(32, soa.size() - k);
    literal_only += char(n - 1) + soa.substr(k, n);
  }
  const std::string compressed = lzfCompress(soa);
  REQUIRE(compressed.size() < literal_only.size());
  TempDir dir;
  const std::string* const blocks[] = {&compressed, &literal_only};
  for (const std::string* block : blocks) {
    Bytes sizes;
    sizes.put(std::uint32_t(block->size())).put(std::uint32_t(soa.size()));
    writeBytes(dir.file("c.pcd"), header + sizes.str() + *block);
    const crass::LoadedCloud loaded = crass::loadPcd(dir.file("c.pcd"));
    CHECK(loaded.format == "pcd binary_compressed");
    CHECK(loaded.has_normals);
    CHECK(loaded.has_colour);
    checkSameCloud(cloud, *loaded.cloud, true, true);
    CHECK(loaded.cavity == labels);
    CHECK(loaded.cloud->width == 20);
    CHECK(loaded.cloud->height == 15);
  }
  // The same points stored as plain binary give the same cloud.
  writeBytes(dir.file("p.pcd"), pcdHeader(pcl_fields, pcl_sizes, pcl_types, pcl_counts, 300, 1, "binary") +
                                    pclRecords(cloud, labels, false));
  const crass::LoadedCloud plain = crass::loadPcd(dir.file("p.pcd"));
  checkSameCloud(cloud, *plain.cloud, true, true);
  CHECK(plain.cavity == labels);
}

TEST_CASE("bad PCD files raise one-line IoErrors naming the file", "[pcd_reader]")
{
  TempDir dir;
  const auto error = [&](const std::string& name, const std::string& bytes) {
    writeBytes(dir.file(name), bytes);
    const std::string message = ioErrorOf([&] { crass::loadPcd(dir.file(name)); });
    CHECK_THAT(message, Catch::Contains(name));
    return message;
  };
  const std::string xyz_ascii = pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, "ascii"); // 11 lines
  const std::string xyz_binary = pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, "binary");
  const std::string xyz_compressed = pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, "binary_compressed");

  CHECK_THAT(error("empty.pcd", ""), Catch::Contains("empty file"));
  CHECK_THAT(error("ply.pcd", "ply\nformat ascii 1.0\n"), Catch::Contains("line 1") && Catch::Contains("'ply'"));
  CHECK_THAT(error("nodata.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\n"),
             Catch::Contains("no DATA"));
  CHECK_THAT(error("encoding.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA zip\n"),
             Catch::Contains("line 5") && Catch::Contains("zip"));
  CHECK_THAT(error("points.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS "
                                 "5\nDATA ascii\n"),
             Catch::Contains("POINTS 5"));
  CHECK_THAT(error("sizes.pcd", "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n"),
             Catch::Contains("line 2") && Catch::Contains("SIZE"));
  CHECK_THAT(error("types.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F\nWIDTH 1\nDATA ascii\n"), Catch::Contains("TYPE"));
  CHECK_THAT(error("counts.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1\nWIDTH 1\nDATA ascii\n"),
             Catch::Contains("COUNT"));
  CHECK_THAT(error("f2.pcd", "FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nWIDTH 1\nDATA ascii\n"),
             Catch::Contains("'z'") && Catch::Contains("SIZE 2"));
  CHECK_THAT(error("nox.pcd", "FIELDS y z\nSIZE 4 4\nTYPE F F\nWIDTH 1\nDATA ascii\n1 2\n"), Catch::Contains("'x'"));
  CHECK_THAT(error("nowidth.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nDATA ascii\n"), Catch::Contains("WIDTH"));
  CHECK_THAT(error("keyword.pcd", "FIELDS x y z\nSIZES 4 4 4\n"),
             Catch::Contains("line 2") && Catch::Contains("SIZES"));
  CHECK_THAT(error("rgb2.pcd", "FIELDS x y z rgb\nSIZE 4 4 4 2\nTYPE F F F U\nWIDTH 1\nDATA "
                               "ascii\n1 2 3 4\n"),
             Catch::Contains("rgb"));

  CHECK_THAT(error("missing.pcd", xyz_ascii + "1 2 3\n"), Catch::Contains("point 1 of 2"));
  CHECK_THAT(error("few.pcd", xyz_ascii + "1 2 3\n4 5\n"), Catch::Contains("line 13") && Catch::Contains("fewer"));
  CHECK_THAT(error("many.pcd", xyz_ascii + "1 2 3 4\n4 5 6\n"), Catch::Contains("line 12") && Catch::Contains("more"));
  CHECK_THAT(error("word.pcd", xyz_ascii + "1 2 3\n4 5 x6\n"), Catch::Contains("line 13") && Catch::Contains("x6"));
  CHECK_THAT(error("extra.pcd", xyz_ascii + "1 2 3\n4 5 6\n7 8 9\n"),
             Catch::Contains("line 14") && Catch::Contains("after"));

  Bytes six;
  for (int i = 0; i < 6; ++i)
    six.put(float(i));
  CHECK_THAT(error("trunc.pcd", xyz_binary + six.str().substr(0, 23)), Catch::Contains("truncated"));
  writeBytes(dir.file("ok.pcd"), xyz_binary + six.str());
  CHECK(crass::loadPcd(dir.file("ok.pcd")).cloud->size() == 2);

  const std::string literal = char(23) + six.str();
  const auto compressed = [&](std::uint32_t packed, std::uint32_t expanded, const std::string& block) {
    return xyz_compressed + Bytes().put(packed).put(expanded).str() + block;
  };
  CHECK_THAT(error("c_short.pcd", xyz_compressed + "abc"), Catch::Contains("8-byte"));
  CHECK_THAT(error("c_size.pcd", compressed(25, 20, literal)), Catch::Contains("expands to 20"));
  CHECK_THAT(error("c_trunc.pcd", compressed(25, 24, literal.substr(0, 10))), Catch::Contains("truncated"));
  CHECK_THAT(error("c_ratio.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1000, 1, "binary_compressed") +
                                      Bytes().put(std::uint32_t(2)).put(std::uint32_t(12000)).str() + "ab"),
             Catch::Contains("inconsistent"));
  CHECK_THAT(error("c_bad.pcd", compressed(25, 24, char(30) + six.str())), Catch::Contains("bad binary_compressed"));
  CHECK_THAT(error("c_less.pcd", compressed(13, 24, char(11) + six.str().substr(0, 12))),
             Catch::Contains("expands to 12"));
}

TEST_CASE("PCD reader never crashes on any truncation of a valid file", "[pcd_reader]")
{
  const Cloud cloud = makeCloud(30);
  const std::vector<int> labels = makeLabels(cloud.size());
  TempDir dir;
  const std::string soa = pclRecords(cloud, labels, true);
  const std::string packed = lzfCompress(soa);
  const std::string files[] = {
      pcdHeader(pcl_fields, pcl_sizes, pcl_types, pcl_counts, 30, 1, "binary") + pclRecords(cloud, labels, false),
      pcdHeader(pcl_fields, pcl_sizes, pcl_types, pcl_counts, 30, 1, "binary_compressed") +
          Bytes().put(std::uint32_t(packed.size())).put(std::uint32_t(soa.size())).str() + packed};
  for (const std::string& bytes : files)
    for (std::size_t cut = 0; cut < bytes.size(); cut += 5) {
      writeBytes(dir.file("cut.pcd"), bytes.substr(0, cut));
      ioErrorOf([&] { crass::loadPcd(dir.file("cut.pcd")); });
    }
}
