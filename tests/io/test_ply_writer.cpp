#include "fixtures.h"

#include <crass/io/ply_reader.h>
#include <crass/io/ply_writer.h>

using namespace test_io;

TEST_CASE("writePly keeps the fields of each point type", "[ply_writer]")
{
  const Cloud full = makeCloud(300);
  const std::vector<int> labels = makeLabels(full.size());
  TempDir dir;

  SECTION("pcl::PointXYZ")
  {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    for (const auto& p : full)
      cloud.push_back(pcl::PointXYZ(p.x, p.y, p.z));
    crass::writePly(dir.file("xyz.ply"), cloud);
    const crass::LoadedCloud loaded = crass::loadPly(dir.file("xyz.ply"));
    CHECK_FALSE(loaded.has_normals);
    CHECK_FALSE(loaded.has_colour);
    CHECK(loaded.cavity.empty());
    checkSameCloud(full, *loaded.cloud, false, false);
    CHECK(readBytes(dir.file("xyz.ply")).size() ==
          readBytes(dir.file("xyz.ply")).find("end_header\n") + 11 + 12 * cloud.size());
  }
  SECTION("pcl::PointNormal with labels")
  {
    pcl::PointCloud<pcl::PointNormal> cloud;
    for (const auto& p : full) {
      pcl::PointNormal q;
      q.x = p.x, q.y = p.y, q.z = p.z;
      q.normal_x = p.normal_x, q.normal_y = p.normal_y, q.normal_z = p.normal_z;
      cloud.push_back(q);
    }
    crass::writePly(dir.file("n.ply"), cloud, &labels);
    const crass::LoadedCloud loaded = crass::loadPly(dir.file("n.ply"));
    CHECK(loaded.format == "ply binary_little_endian");
    CHECK(loaded.has_normals);
    CHECK_FALSE(loaded.has_colour);
    CHECK(loaded.cavity == labels);
    checkSameCloud(full, *loaded.cloud, true, false);
  }
  SECTION("pcl::PointXYZRGBNormal")
  {
    crass::writePly(dir.file("c.ply"), full, &labels);
    const crass::LoadedCloud loaded = crass::loadPly(dir.file("c.ply"));
    CHECK(loaded.has_normals);
    CHECK(loaded.has_colour);
    CHECK(loaded.cavity == labels);
    checkSameCloud(full, *loaded.cloud, true, true);
  }
  SECTION("wrong label count")
  {
    const std::vector<int> short_labels(3, 0);
    CHECK_THAT(ioErrorOf([&] { crass::writePly(dir.file("bad.ply"), full, &short_labels); }),
               Catch::Contains("bad.ply") && Catch::Contains("3 cavity labels"));
    CHECK(dir.entries().empty());
  }
}

TEST_CASE("savePly writes the header that the options ask for", "[ply_writer]")
{
  const Cloud cloud = makeCloud(3);
  const std::vector<int> labels{-1, 4, 7};
  TempDir dir;
  crass::SaveOptions options;
  options.colour = true;
  options.cavity = &labels;
  options.binary = false;
  crass::savePly(dir.file("a.ply"), cloud, options);
  const std::string text = readBytes(dir.file("a.ply"));
  CHECK_THAT(text, Catch::StartsWith("ply\nformat ascii 1.0\n"));
  CHECK_THAT(text, Catch::Contains("element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                   "property float nx\nproperty float ny\nproperty float nz\n"
                                   "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                                   "property int cavity\nend_header\n"));
  // One line per point, ending in its label.
  const std::string body = text.substr(text.find("end_header\n") + 11);
  CHECK(std::count(body.begin(), body.end(), '\n') == 3);
  CHECK_THAT(body, Catch::EndsWith(" 7\n"));

  options.normals = false;
  options.binary = true;
  crass::savePly(dir.file("b.ply"), cloud, options);
  const std::string binary = readBytes(dir.file("b.ply"));
  CHECK_THAT(binary, Catch::StartsWith("ply\nformat binary_little_endian 1.0\n"));
  CHECK_THAT(binary, !Catch::Contains("property float nx"));
  CHECK(binary.size() == binary.find("end_header\n") + 11 + (12 + 3 + 4) * cloud.size());
}
