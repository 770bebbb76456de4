#include "fixtures.h"

#include <crass/io/cloud_io.h>
#include <crass/io/pcd_writer.h>

using namespace test_io;

TEST_CASE("formatFromPath reads the extension in any case", "[cloud_io]")
{
  CHECK(crass::formatFromPath("a.ply") == crass::CloudFormat::Ply);
  CHECK(crass::formatFromPath("dir.pcd/scan.PLY") == crass::CloudFormat::Ply);
  CHECK(crass::formatFromPath("/x/y.Pcd") == crass::CloudFormat::Pcd);
  CHECK(crass::formatFromPath("m.OBJ") == crass::CloudFormat::Obj);
  CHECK(crass::formatFromPath("p.xyz") == crass::CloudFormat::Xyz);
  CHECK(crass::formatFromPath("p.txt") == crass::CloudFormat::Xyz);
  CHECK(crass::formatFromPath("p.PTS") == crass::CloudFormat::Xyz);

  const std::string unknown = ioErrorOf([] { crass::formatFromPath("scan.stl"); });
  CHECK_THAT(unknown, Catch::Contains("scan.stl") && Catch::Contains(".stl"));
  CHECK_THAT(ioErrorOf([] { crass::formatFromPath("scan"); }), Catch::Contains("scan"));
  CHECK_THAT(ioErrorOf([] { crass::formatFromPath("archive.ply.gz"); }), Catch::Contains(".gz"));
}

namespace {

struct Case {
  const char* name;
  bool binary;
  bool colour_stored; // the format keeps colour
  bool cavity_stored; // the format keeps cavity labels
  const char* format;
};

} // namespace

TEST_CASE("every format round-trips normals, colour and cavity labels exactly", "[cloud_io]")
{
  const Case cases[] = {
      {"c.ply", true, true, true, "ply binary_little_endian"},
      {"c.ply", false, true, true, "ply ascii"},
      {"c.pcd", true, true, true, "pcd binary"},
      {"c.pcd", false, true, true, "pcd ascii"},
      {"c.obj", false, true, false, "obj"},
      {"c.xyz", false, false, true, "xyz 7 columns"},
      {"c.txt", false, false, true, "xyz 7 columns"},
  };
  const Cloud cloud = makeCloud(1000);
  const std::vector<int> labels = makeLabels(cloud.size());
  for (const Case& c : cases) {
    INFO(c.format);
    TempDir dir;
    crass::SaveOptions options;
    options.colour = true;
    options.cavity = &labels;
    options.binary = c.binary;
    crass::saveCloud(dir.file(c.name), cloud, options);
    const crass::LoadedCloud loaded = crass::loadCloud(dir.file(c.name));
    REQUIRE(loaded.cloud);
    CHECK(loaded.format == c.format);
    CHECK(loaded.has_normals);
    CHECK(loaded.has_colour == c.colour_stored);
    checkSameCloud(cloud, *loaded.cloud, true, c.colour_stored);
    if (c.cavity_stored)
      CHECK(loaded.cavity == labels);
    else
      CHECK(loaded.cavity.empty());
    CHECK(loaded.cloud->width == cloud.size());
    CHECK(loaded.cloud->height == 1);
    CHECK(loaded.cloud->is_dense);
    CHECK(dir.entries().size() == 1); // no temporary file left
  }
}

TEST_CASE("save options leave fields out", "[cloud_io]")
{
  const Cloud cloud = makeCloud(50);
  for (const char* name : {"p.ply", "p.pcd", "p.obj", "p.xyz"})
    for (bool binary : {true, false}) {
      INFO(name << (binary ? " binary" : " ascii"));
      TempDir dir;
      crass::SaveOptions options;
      options.normals = false;
      options.binary = binary;
      crass::saveCloud(dir.file(name), cloud, options);
      const crass::LoadedCloud loaded = crass::loadCloud(dir.file(name));
      CHECK_FALSE(loaded.has_normals);
      CHECK_FALSE(loaded.has_colour);
      CHECK(loaded.cavity.empty());
      checkSameCloud(cloud, *loaded.cloud, false, false);
    }
}

TEST_CASE("NaN and infinite points survive a round trip in every format", "[cloud_io]")
{
  Cloud cloud = makeCloud(20);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  cloud[3].x = cloud[3].y = cloud[3].z = nan;
  cloud[4].normal_x = cloud[4].normal_y = cloud[4].normal_z = nan;
  cloud[5].x = inf;
  cloud[6].z = -inf;
  cloud[7].y = -0.0f;
  cloud[8].x = std::numeric_limits<float>::denorm_min();
  cloud[9].y = std::numeric_limits<float>::max();
  for (const char* name : {"n.ply", "n.pcd", "n.obj", "n.xyz"})
    for (bool binary : {true, false}) {
      INFO(name << (binary ? " binary" : " ascii"));
      TempDir dir;
      crass::SaveOptions options;
      options.binary = binary;
      crass::saveCloud(dir.file(name), cloud, options);
      const crass::LoadedCloud loaded = crass::loadCloud(dir.file(name));
      checkSameCloud(cloud, *loaded.cloud, true, false);
      CHECK(std::signbit(loaded.cloud->at(7).y));
      CHECK_FALSE(loaded.cloud->is_dense);
    }
}

TEST_CASE("an empty cloud round-trips in every format", "[cloud_io]")
{
  const Cloud empty;
  for (const char* name : {"e.ply", "e.pcd", "e.obj", "e.xyz"})
    for (bool binary : {true, false}) {
      INFO(name << (binary ? " binary" : " ascii"));
      TempDir dir;
      crass::SaveOptions options;
      options.binary = binary;
      crass::saveCloud(dir.file(name), empty, options);
      const crass::LoadedCloud loaded = crass::loadCloud(dir.file(name));
      REQUIRE(loaded.cloud);
      CHECK(loaded.cloud->empty());
    }
}

TEST_CASE("loadCloud and saveCloud fail with one-line IoErrors naming the file", "[cloud_io]")
{
  TempDir dir;
  const Cloud cloud = makeCloud(10);

  SECTION("missing file")
  {
    for (const char* name : {"none.ply", "none.pcd", "none.obj", "none.xyz"})
      CHECK_THAT(ioErrorOf([&] { crass::loadCloud(dir.file(name)); }),
                 Catch::Contains(name) && Catch::Contains("cannot open"));
  }
  SECTION("a directory")
  {
    std::filesystem::create_directory(dir.file("folder.ply"));
    CHECK_THAT(ioErrorOf([&] { crass::loadCloud(dir.file("folder.ply")); }), Catch::Contains("directory"));
  }
  SECTION("unknown extension")
  {
    CHECK_THAT(ioErrorOf([&] { crass::loadCloud(dir.file("a.las")); }), Catch::Contains("a.las"));
    CHECK_THAT(ioErrorOf([&] { crass::saveCloud(dir.file("a.las"), cloud); }), Catch::Contains("a.las"));
    CHECK(dir.entries().empty());
  }
  SECTION("empty files")
  {
    for (const char* name : {"empty.ply", "empty.pcd", "empty.obj", "empty.xyz"}) {
      writeBytes(dir.file(name), "");
      CHECK_THAT(ioErrorOf([&] { crass::loadCloud(dir.file(name)); }),
                 Catch::Contains(name) && Catch::Contains("empty file"));
    }
  }
  SECTION("wrong number of cavity labels")
  {
    const std::vector<int> labels(cloud.size() - 1, 0);
    crass::SaveOptions options;
    options.cavity = &labels;
    for (const char* name : {"l.ply", "l.pcd", "l.obj", "l.xyz"})
      CHECK_THAT(ioErrorOf([&] { crass::saveCloud(dir.file(name), cloud, options); }),
                 Catch::Contains(name) && Catch::Contains("cavity labels"));
    CHECK(dir.entries().empty());
  }
  SECTION("a file of the wrong format")
  {
    crass::saveCloud(dir.file("real.ply"), cloud);
    std::filesystem::copy_file(dir.file("real.ply"), dir.file("fake.pcd"));
    std::filesystem::copy_file(dir.file("real.ply"), dir.file("fake.xyz"));
    std::filesystem::copy_file(dir.file("real.ply"), dir.file("fake.obj"));
    crass::saveCloud(dir.file("real.pcd"), cloud);
    std::filesystem::copy_file(dir.file("real.pcd"), dir.file("fake.ply"));
    for (const char* name : {"fake.pcd", "fake.xyz", "fake.obj", "fake.ply"})
      CHECK_THAT(ioErrorOf([&] { crass::loadCloud(dir.file(name)); }), Catch::Contains(name));
  }
}

TEST_CASE("organised PCD clouds keep their width and height", "[cloud_io]")
{
  Cloud cloud = makeCloud(12);
  cloud.width = 4;
  cloud.height = 3;
  cloud[5].x = cloud[5].y = cloud[5].z = std::numeric_limits<float>::quiet_NaN();
  TempDir dir;
  for (bool binary : {true, false}) {
    crass::SaveOptions options;
    options.binary = binary;
    crass::saveCloud(dir.file("o.pcd"), cloud, options);
    const crass::LoadedCloud loaded = crass::loadCloud(dir.file("o.pcd"));
    CHECK(loaded.cloud->width == 4);
    CHECK(loaded.cloud->height == 3);
    CHECK(loaded.cloud->isOrganized());
    checkSameCloud(cloud, *loaded.cloud, true, false);
  }
}

TEST_CASE("saveCloud checks the cavity labels once for every format", "[cloud_io]")
{
  TempDir dir;
  const Cloud cloud = makeCloud(5);
  const std::vector<int> short_labels(3, 0);
  crass::SaveOptions options;
  options.cavity = &short_labels;
  for (const char* name : {"a.ply", "a.pcd", "a.obj", "a.xyz"}) {
    INFO(name);
    const std::string path = dir.file(name);
    const std::string message = ioErrorOf([&] { crass::saveCloud(path, cloud, options); });
    CHECK(message == path + ": 3 cavity labels for 5 points");
    CHECK_FALSE(std::filesystem::exists(path));
  }
  // The per-format writers go through saveCloud.
  const std::string path = dir.file("b.pcd");
  CHECK(ioErrorOf([&] { crass::savePcd(path, cloud, options); }) == path + ": 3 cavity labels for 5 points");
}

TEST_CASE("an IoError carries the file it names, apart from its message", "[cloud_io]")
{
  const std::string missing = "/nonexistent-crass-test/no such: file.ply"; // ": " in the name itself
  try {
    crass::loadCloud(missing);
    FAIL("a missing file loaded");
  }
  catch (const crass::IoError& e) {
    CHECK(e.file() == missing);
    CHECK(std::string(e.what()).rfind(missing + ": ", 0) == 0);
  }
  try {
    crass::formatFromName("stl");
    FAIL("an unknown format name was taken");
  }
  catch (const crass::IoError& e) {
    CHECK(e.file().empty()); // no file: the name of a format
    CHECK_THAT(e.what(), Catch::Contains("'stl'"));
  }
  // Copies keep the file.
  const crass::IoError original("a.ply", "bad header");
  const crass::IoError copy = original;
  CHECK(copy.file() == "a.ply");
  CHECK(std::string(copy.what()) == "a.ply: bad header");
}
