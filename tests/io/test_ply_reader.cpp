#include "fixtures.h"

#include <crass/io/ply_reader.h>

using namespace test_io;

namespace {

std::string
plyHeader(const std::string& encoding, const std::string& elements)
{
  return "ply\nformat " + encoding + " 1.0\ncomment made by a test\nobj_info test 1\n" + elements + "end_header\n";
}

} // namespace

TEST_CASE("PLY big endian with every scalar type", "[ply_reader]")
{
  const std::string header = plyHeader("binary_big_endian",
                                       "element vertex 2\n"
                                       "property double x\n"
                                       "property float32 y\n"
                                       "property int16 z\n"
                                       "property char skip_me\n"
                                       "property float nx\nproperty float ny\nproperty float nz\n"
                                       "property uint8 red\nproperty ushort green\nproperty float blue\n"
                                       "property list uchar int extra\n"
                                       "property uint cavity\n");
  Bytes body(true);
  body.put(1.5).put(-2.25f).put(std::int16_t(-300)).put(std::int8_t(9));
  body.put(0.0f).put(0.6f).put(0.8f);
  body.put(std::uint8_t(200)).put(std::uint16_t(100)).put(0.5f);
  body.put(std::uint8_t(2)).put(std::int32_t(7)).put(std::int32_t(8));
  body.put(std::uint32_t(42));
  body.put(-1e10).put(3.0f).put(std::int16_t(32767)).put(std::int8_t(-1));
  body.put(1.0f).put(0.0f).put(0.0f);
  body.put(std::uint8_t(0)).put(std::uint16_t(999)).put(2.0f);
  body.put(std::uint8_t(0));
  body.put(std::uint32_t(0));
  TempDir dir;
  writeBytes(dir.file("be.ply"), header + body.str());
  const crass::LoadedCloud loaded = crass::loadPly(dir.file("be.ply"));
  CHECK(loaded.format == "ply binary_big_endian");
  CHECK(loaded.has_normals);
  CHECK(loaded.has_colour);
  REQUIRE(loaded.cloud->size() == 2);
  const auto& a = loaded.cloud->at(0);
  const auto& b = loaded.cloud->at(1);
  CHECK(a.x == 1.5f);
  CHECK(a.y == -2.25f);
  CHECK(a.z == -300.0f);
  CHECK(a.normal_y == 0.6f);
  CHECK(int(a.r) == 200);
  CHECK(int(a.g) == 100);
  CHECK(int(a.b) == 128); // float colour 0.5 of 255
  CHECK(b.x == -1e10f);
  CHECK(b.z == 32767.0f);
  CHECK(int(b.g) == 255); // integers above 255 are clamped
  CHECK(int(b.b) == 255); // floats above 1 are clamped
  CHECK(loaded.cavity == std::vector<int>{42, 0});
}

TEST_CASE("PLY ascii with comments, obj_info, CRLF and unknown properties", "[ply_reader]")
{
  const std::string text = "ply\r\nformat ascii 1.0\r\ncomment hello\r\nobj_info num_cols 2\r\n"
                           "element vertex 3\r\nproperty float x\r\nproperty float y\r\n"
                           "property float z\r\nproperty float confidence\r\n"
                           "property list uchar int idx\r\nproperty short cavity\r\nend_header\r\n"
                           "1 2 3 0.5 2 7 8 -1\r\n"
                           "\r\n"
                           "+4.5e1 -5 6e-2 1 0 3\r\n"
                           "nan nan nan 0 1 9 12\r\n";
  TempDir dir;
  writeBytes(dir.file("a.ply"), text);
  const crass::LoadedCloud loaded = crass::loadPly(dir.file("a.ply"));
  CHECK(loaded.format == "ply ascii");
  CHECK_FALSE(loaded.has_normals);
  CHECK_FALSE(loaded.has_colour);
  REQUIRE(loaded.cloud->size() == 3);
  CHECK(loaded.cloud->at(1).x == 45.0f);
  CHECK(loaded.cloud->at(1).z == 0.06f);
  CHECK(std::isnan(loaded.cloud->at(2).x));
  CHECK_FALSE(loaded.cloud->is_dense);
  CHECK(loaded.cavity == std::vector<int>{-1, 3, 12});
  CHECK(std::isnan(loaded.cloud->at(0).normal_x));
  CHECK(int(loaded.cloud->at(0).r) == 255);
}

TEST_CASE("PLY faces before and after the vertices are skipped", "[ply_reader]")
{
  const std::string faces = "element face 2\nproperty list uchar int vertex_indices\nproperty uchar flags\n";
  const std::string vertices = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  Bytes face_data;
  face_data.put(std::uint8_t(3)).put(0).put(1).put(2).put(std::uint8_t(1));
  face_data.put(std::uint8_t(4)).put(0).put(1).put(2).put(0).put(std::uint8_t(5));
  Bytes vertex_data;
  for (int i = 0; i < 9; ++i)
    vertex_data.put(float(i) + 0.25f);
  const std::string ascii_faces = "3 0 1 2 1\n4 0 1 2 0 5\n";
  const std::string ascii_vertices = "0.25 1.25 2.25\n3.25 4.25 5.25\n6.25 7.25 8.25\n";
  TempDir dir;
  writeBytes(dir.file("fb.ply"),
             plyHeader("binary_little_endian", faces + vertices) + face_data.str() + vertex_data.str());
  writeBytes(dir.file("fa.ply"),
             plyHeader("binary_little_endian", vertices + faces) + vertex_data.str() + face_data.str());
  writeBytes(dir.file("afb.ply"), plyHeader("ascii", faces + vertices) + ascii_faces + ascii_vertices);
  writeBytes(dir.file("afa.ply"), plyHeader("ascii", vertices + faces) + ascii_vertices + ascii_faces);
  // After the vertices, even a face element that is cut short does not matter.
  writeBytes(dir.file("fa_cut.ply"),
             plyHeader("binary_little_endian", vertices + faces) + vertex_data.str() + face_data.str().substr(0, 5));
  for (const char* name : {"fb.ply", "fa.ply", "afb.ply", "afa.ply", "fa_cut.ply"}) {
    INFO(name);
    const crass::LoadedCloud loaded = crass::loadPly(dir.file(name));
    REQUIRE(loaded.cloud->size() == 3);
    for (int i = 0; i < 3; ++i) {
      CHECK(loaded.cloud->at(i).x == float(3 * i) + 0.25f);
      CHECK(loaded.cloud->at(i).y == float(3 * i + 1) + 0.25f);
      CHECK(loaded.cloud->at(i).z == float(3 * i + 2) + 0.25f);
    }
  }
}

TEST_CASE("PLY tristrips, range_grid and other elements around the vertices", "[ply_reader]")
{
  // A strip element with int counts before the vertices, a range_grid after.
  const std::string elements = "element tristrips 1\nproperty list int int vertex_indices\n"
                               "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                               "property float nx\nproperty float ny\nproperty float nz\n"
                               "element range_grid 4\nproperty list uchar int vertex_indices\n";
  Bytes body;
  body.put(std::int32_t(5)).put(0).put(1).put(-1).put(1).put(0);
  for (float v : {1.f, 2.f, 3.f, 0.f, 0.f, 1.f, 4.f, 5.f, 6.f, 1.f, 0.f, 0.f})
    body.put(v);
  body.put(std::uint8_t(1)).put(0).put(std::uint8_t(0)).put(std::uint8_t(0)).put(std::uint8_t(1)).put(1);
  TempDir dir;
  writeBytes(dir.file("strips.ply"), plyHeader("binary_little_endian", elements) + body.str());
  const crass::LoadedCloud loaded = crass::loadPly(dir.file("strips.ply"));
  REQUIRE(loaded.cloud->size() == 2);
  CHECK(loaded.has_normals);
  CHECK(loaded.cloud->at(1).x == 4.0f);
  CHECK(loaded.cloud->at(1).normal_x == 1.0f);
}

TEST_CASE("PLY elements without properties take no data, whatever their count", "[ply_reader]")
{
  const std::string elements = "element nothing 1000000000000\n"
                               "element vertex 1\nproperty float x\nproperty float y\n"
                               "property float z\n";
  Bytes body;
  body.put(1.0f).put(2.0f).put(3.0f);
  TempDir dir;
  writeBytes(dir.file("b.ply"), plyHeader("binary_little_endian", elements) + body.str());
  writeBytes(dir.file("a.ply"), plyHeader("ascii", elements) + "1 2 3\n");
  for (const char* name : {"b.ply", "a.ply"}) {
    INFO(name);
    const crass::LoadedCloud loaded = crass::loadPly(dir.file(name));
    REQUIRE(loaded.cloud->size() == 1);
    CHECK(loaded.cloud->at(0).z == 3.0f);
  }
}

TEST_CASE("PLY vertex element with a list property in the middle", "[ply_reader]")
{
  const std::string elements = "element vertex 2\nproperty float x\nproperty list ushort short tags\n"
                               "property float y\nproperty float z\nproperty int cavity\n";
  Bytes body;
  body.put(1.0f).put(std::uint16_t(2)).put(std::int16_t(5)).put(std::int16_t(6)).put(2.0f).put(3.0f).put(4);
  body.put(5.0f).put(std::uint16_t(0)).put(6.0f).put(7.0f).put(-8);
  TempDir dir;
  writeBytes(dir.file("list.ply"), plyHeader("binary_little_endian", elements) + body.str());
  const crass::LoadedCloud loaded = crass::loadPly(dir.file("list.ply"));
  REQUIRE(loaded.cloud->size() == 2);
  CHECK(loaded.cloud->at(0).z == 3.0f);
  CHECK(loaded.cloud->at(1).x == 5.0f);
  CHECK(loaded.cloud->at(1).z == 7.0f);
  CHECK(loaded.cavity == std::vector<int>{4, -8});
}

TEST_CASE("PLY normal_x spellings, partial normals and partial colour", "[ply_reader]")
{
  TempDir dir;
  writeBytes(dir.file("n.ply"), plyHeader("ascii", "element vertex 1\nproperty float x\nproperty float y\n"
                                                   "property float z\nproperty float normal_x\n"
                                                   "property float normal_y\nproperty float normal_z\n"
                                                   "property uchar r\nproperty uchar g\nproperty uchar b\n"
                                                   "property uchar alpha\n") +
                                    "1 2 3 0 0 1 10 20 30 40\n");
  crass::LoadedCloud loaded = crass::loadPly(dir.file("n.ply"));
  CHECK(loaded.has_normals);
  CHECK(loaded.has_colour);
  CHECK(loaded.cloud->at(0).normal_z == 1.0f);
  CHECK(int(loaded.cloud->at(0).g) == 20);
  CHECK(int(loaded.cloud->at(0).a) == 40);

  writeBytes(dir.file("p.ply"), plyHeader("ascii", "element vertex 1\nproperty float x\nproperty float y\n"
                                                   "property float z\nproperty float nx\nproperty uchar red\n") +
                                    "1 2 3 0.5 7\n");
  loaded = crass::loadPly(dir.file("p.ply"));
  CHECK_FALSE(loaded.has_normals);
  CHECK_FALSE(loaded.has_colour);
  CHECK(std::isnan(loaded.cloud->at(0).normal_x));
  CHECK(int(loaded.cloud->at(0).r) == 255);
}

TEST_CASE("PLY with no vertices is an empty cloud", "[ply_reader]")
{
  TempDir dir;
  writeBytes(dir.file("z.ply"),
             plyHeader("binary_little_endian", "element vertex 0\nproperty float x\nproperty float y\n"
                                               "property float z\nelement face 0\n"
                                               "property list uchar int vertex_indices\n"));
  const crass::LoadedCloud loaded = crass::loadPly(dir.file("z.ply"));
  REQUIRE(loaded.cloud);
  CHECK(loaded.cloud->empty());
}

TEST_CASE("bad PLY files raise one-line IoErrors naming the file", "[ply_reader]")
{
  TempDir dir;
  const std::string xyz = "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n";
  Bytes six;
  for (int i = 0; i < 6; ++i)
    six.put(float(i));
  const auto error = [&](const std::string& name, const std::string& bytes) {
    writeBytes(dir.file(name), bytes);
    const std::string message = ioErrorOf([&] { crass::loadPly(dir.file(name)); });
    CHECK_THAT(message, Catch::Contains(name));
    return message;
  };

  CHECK_THAT(error("empty.ply", ""), Catch::Contains("empty file"));
  CHECK_THAT(error("magic.ply", "plyx\nformat ascii 1.0\n"), Catch::Contains("not a PLY file"));
  CHECK_THAT(error("noend.ply", "ply\nformat ascii 1.0\n" + xyz), Catch::Contains("end_header"));
  CHECK_THAT(error("noformat.ply", "ply\n" + xyz + "end_header\n"), Catch::Contains("format"));
  CHECK_THAT(error("encoding.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n"),
             Catch::Contains("line 2") && Catch::Contains("binary_middle_endian"));
  CHECK_THAT(error("type.ply", plyHeader("ascii", "element vertex 1\nproperty flaot x\n")),
             Catch::Contains("line 6") && Catch::Contains("flaot"));
  CHECK_THAT(error("keyword.ply", plyHeader("ascii", "elemnt vertex 1\n")), Catch::Contains("elemnt"));
  CHECK_THAT(error("count.ply", plyHeader("ascii", "element vertex -3\n")), Catch::Contains("count"));
  CHECK_THAT(error("orphan.ply", plyHeader("ascii", "property float x\n")), Catch::Contains("before any element"));
  CHECK_THAT(error("novertex.ply", plyHeader("ascii", "element face 0\nproperty list uchar int v\n")),
             Catch::Contains("no vertex element"));
  CHECK_THAT(error("noz.ply",
                   plyHeader("binary_little_endian", "element vertex 1\nproperty float x\nproperty float y\n") +
                       six.str()),
             Catch::Contains("'z'"));
  CHECK_THAT(error("listx.ply", plyHeader("ascii", "element vertex 1\nproperty list uchar float x\n"
                                                   "property float y\nproperty float z\n") +
                                    "1 1 2 3\n"),
             Catch::Contains("list"));
  CHECK_THAT(error("floatcount.ply", plyHeader("ascii", "element face 1\nproperty list float int v\n")),
             Catch::Contains("count type"));

  // Binary data shorter than the header says.
  CHECK_THAT(error("trunc.ply", plyHeader("binary_little_endian", xyz) + six.str().substr(0, 20)),
             Catch::Contains("truncated"));
  CHECK_THAT(error("lying.ply", plyHeader("binary_little_endian", "element vertex 1000000000000\nproperty float x\n"
                                                                  "property float y\nproperty float z\n") +
                                    six.str()),
             Catch::Contains("truncated"));
  Bytes face;
  face.put(std::uint8_t(200)).put(1).put(2);
  CHECK_THAT(error("truncface.ply",
                   plyHeader("binary_little_endian", "element face 1\nproperty list uchar int v\n" + xyz) + face.str()),
             Catch::Contains("truncated") && Catch::Contains("face 0"));
  Bytes negative;
  negative.put(std::int32_t(-5));
  CHECK_THAT(error("negative.ply",
                   plyHeader("binary_little_endian", "element face 1\nproperty list int int v\n" + xyz) +
                       negative.str()),
             Catch::Contains("negative list length"));
  CHECK_THAT(error("hugelist.ply",
                   plyHeader("binary_little_endian", "element face 1\nproperty list uint int v\n" + xyz) +
                       Bytes().put(std::uint32_t(0xFFFFFFFFu)).str()),
             Catch::Contains("truncated"));

  // Ascii: the line of the fault is named.
  const std::string ascii = plyHeader("ascii", xyz); // 9 header lines
  CHECK_THAT(error("short.ply", ascii + "1 2 3\n"), Catch::Contains("end of file") && Catch::Contains("vertex 1"));
  CHECK_THAT(error("few.ply", ascii + "1 2 3\n4 5\n"), Catch::Contains("line 11") && Catch::Contains("fewer"));
  CHECK_THAT(error("many.ply", ascii + "1 2 3 4\n4 5 6\n"), Catch::Contains("line 10") && Catch::Contains("more"));
  CHECK_THAT(error("word.ply", ascii + "1 2 3\n4 five 6\n"), Catch::Contains("line 11") && Catch::Contains("five"));
  CHECK_THAT(error("extra.ply", ascii + "1 2 3\n4 5 6\n7 8 9\n"),
             Catch::Contains("line 12") && Catch::Contains("after the last element"));
  CHECK_THAT(error("badcavity.ply", plyHeader("ascii", "element vertex 1\nproperty float x\nproperty float y\n"
                                                       "property float z\nproperty float cavity\n") +
                                        "1 2 3 0.5\n"),
             Catch::Contains("cavity"));
  CHECK_THAT(error("badlist.ply", plyHeader("ascii", "element vertex 1\nproperty float x\nproperty float y\n"
                                                     "property float z\nproperty list uchar int l\n") +
                                      "1 2 3 4 1 2\n"),
             Catch::Contains("shorter"));
  CHECK_THAT(error("facesshort.ply",
                   plyHeader("ascii", "element face 3\nproperty list uchar int v\n" + xyz) + "3 0 1 2\n"),
             Catch::Contains("end of file") && Catch::Contains("face 1"));
  Bytes big_cavity;
  big_cavity.put(1.0f).put(2.0f).put(3.0f).put(std::uint32_t(3000000000u));
  CHECK_THAT(error("bigcavity.ply",
                   plyHeader("binary_little_endian", "element vertex 1\nproperty float x\nproperty float y\n"
                                                     "property float z\nproperty uint cavity\n") +
                       big_cavity.str()),
             Catch::Contains("vertex 0") && Catch::Contains("cavity"));
}

TEST_CASE("PLY reader never crashes on any truncation of a valid file", "[ply_reader]")
{
  const Cloud cloud = makeCloud(40);
  const std::vector<int> labels = makeLabels(cloud.size());
  TempDir dir;
  for (bool binary : {true, false}) {
    crass::SaveOptions options;
    options.colour = true;
    options.cavity = &labels;
    options.binary = binary;
    crass::saveCloud(dir.file("whole.ply"), cloud, options);
    const std::string bytes = readBytes(dir.file("whole.ply"));
    std::size_t failures = 0;
    for (std::size_t cut = 0; cut < bytes.size(); cut += 7) {
      writeBytes(dir.file("cut.ply"), bytes.substr(0, cut));
      try {
        crass::loadPly(dir.file("cut.ply"));
      }
      catch (const crass::IoError&) {
        ++failures;
      }
    }
    // Ascii cut inside the last number still parses; every other cut must fail.
    CHECK(failures + 2 >= (bytes.size() + 6) / 7);
  }
}
