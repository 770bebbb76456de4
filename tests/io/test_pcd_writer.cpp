#include "fixtures.h"

#include <crass/io/pcd_reader.h>
#include <crass/io/pcd_writer.h>

using namespace test_io;

TEST_CASE("savePcd writes a PCL-compatible header", "[pcd_writer]")
{
  const Cloud cloud = makeCloud(5);
  const std::vector<int> labels = makeLabels(cloud.size());
  TempDir dir;
  crass::SaveOptions options;
  options.colour = true;
  options.cavity = &labels;
  crass::savePcd(dir.file("b.pcd"), cloud, options);
  const std::string bytes = readBytes(dir.file("b.pcd"));
  CHECK_THAT(bytes, Catch::Contains("\nVERSION 0.7\nFIELDS x y z normal_x normal_y normal_z rgb cavity\n"
                                    "SIZE 4 4 4 4 4 4 4 4\nTYPE F F F F F F U I\nCOUNT 1 1 1 1 1 1 1 1\n"
                                    "WIDTH 5\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 5\nDATA binary\n"));
  CHECK(bytes.size() == bytes.find("DATA binary\n") + 12 + 32 * cloud.size());

  options.normals = false;
  options.colour = false;
  options.cavity = nullptr;
  options.binary = false;
  crass::savePcd(dir.file("a.pcd"), cloud, options);
  const std::string text = readBytes(dir.file("a.pcd"));
  CHECK_THAT(text, Catch::Contains("\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"));
  CHECK_THAT(text, Catch::Contains("\nDATA ascii\n"));
  const crass::LoadedCloud loaded = crass::loadPcd(dir.file("a.pcd"));
  CHECK(loaded.format == "pcd ascii");
  checkSameCloud(cloud, *loaded.cloud, false, false);
}

TEST_CASE("savePcd keeps the packed colour word and alpha", "[pcd_writer]")
{
  Cloud cloud = makeCloud(4);
  cloud[1].a = 7;
  TempDir dir;
  for (bool binary : {true, false}) {
    crass::SaveOptions options;
    options.colour = true;
    options.binary = binary;
    crass::savePcd(dir.file("c.pcd"), cloud, options);
    const crass::LoadedCloud loaded = crass::loadPcd(dir.file("c.pcd"));
    checkSameCloud(cloud, *loaded.cloud, true, true);
    // `rgb` carries no alpha on reading (PCL fills it with 255 or garbage alike).
    CHECK(int(loaded.cloud->at(1).a) == 255);
  }
}

TEST_CASE("savePcd writes an unorganised cloud whose width does not match as one row", "[pcd_writer]")
{
  Cloud cloud = makeCloud(6);
  cloud.width = 4; // inconsistent on purpose
  cloud.height = 2;
  TempDir dir;
  crass::savePcd(dir.file("u.pcd"), cloud);
  const crass::LoadedCloud loaded = crass::loadPcd(dir.file("u.pcd"));
  CHECK(loaded.cloud->width == 6);
  CHECK(loaded.cloud->height == 1);
}
