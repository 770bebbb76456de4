#include "fixtures.h"

#include <crass/io/xyz_io.h>

using namespace test_io;

TEST_CASE("XYZ with 3, 6 and 7 columns, blanks or commas, comments", "[xyz_io]")
{
  TempDir dir;
  writeBytes(dir.file("3.xyz"), "# header\n\n1 2 3\n  4\t5 6  # trailing comment\r\n7,8,9\n");
  crass::LoadedCloud loaded = crass::loadXyz(dir.file("3.xyz"));
  CHECK(loaded.format == "xyz 3 columns");
  CHECK_FALSE(loaded.has_normals);
  CHECK_FALSE(loaded.has_colour);
  REQUIRE(loaded.cloud->size() == 3);
  CHECK(loaded.cloud->at(2).z == 9.0f);
  CHECK(std::isnan(loaded.cloud->at(0).normal_x));

  writeBytes(dir.file("6.txt"), "1, 2, 3, 0, 0, 1\n4 5 6 1 0 0\n");
  loaded = crass::loadXyz(dir.file("6.txt"));
  CHECK(loaded.format == "xyz 6 columns");
  CHECK(loaded.has_normals);
  CHECK(loaded.cloud->at(0).normal_z == 1.0f);
  CHECK(loaded.cloud->at(1).normal_x == 1.0f);
  CHECK(loaded.cavity.empty());

  writeBytes(dir.file("7.pts"), "1 2 3 0 0 1 -1\n4 5 6 1 0 0 12\n7 8 9 0 1 0 3.0\n");
  loaded = crass::loadXyz(dir.file("7.pts"));
  CHECK(loaded.format == "xyz 7 columns");
  CHECK(loaded.cavity == std::vector<int>{-1, 12, 3});

  writeBytes(dir.file("comments.xyz"), "# nothing but a comment\n\n");
  loaded = crass::loadXyz(dir.file("comments.xyz"));
  REQUIRE(loaded.cloud);
  CHECK(loaded.cloud->empty());
}

TEST_CASE("saveXyz columns follow the options", "[xyz_io]")
{
  const Cloud cloud = makeCloud(8);
  const std::vector<int> labels = makeLabels(cloud.size());
  TempDir dir;
  crass::SaveOptions options;
  options.normals = false;
  crass::saveXyz(dir.file("3.xyz"), cloud, options);
  CHECK(crass::loadXyz(dir.file("3.xyz")).format == "xyz 3 columns");
  options.cavity = &labels; // seven columns: the normals come too
  crass::saveXyz(dir.file("7.xyz"), cloud, options);
  const crass::LoadedCloud loaded = crass::loadXyz(dir.file("7.xyz"));
  CHECK(loaded.format == "xyz 7 columns");
  CHECK(loaded.cavity == labels);
  checkSameCloud(cloud, *loaded.cloud, true, false);
}

TEST_CASE("bad XYZ lines raise IoErrors naming the file and the line", "[xyz_io]")
{
  TempDir dir;
  const auto error = [&](const std::string& name, const std::string& bytes) {
    writeBytes(dir.file(name), bytes);
    const std::string message = ioErrorOf([&] { crass::loadXyz(dir.file(name)); });
    CHECK_THAT(message, Catch::Contains(name));
    return message;
  };
  CHECK_THAT(error("empty.xyz", ""), Catch::Contains("empty file"));
  CHECK_THAT(error("four.xyz", "# c\n1 2 3 4\n"), Catch::Contains("line 2") && Catch::Contains("4 columns"));
  CHECK_THAT(error("mixed.xyz", "1 2 3\n4 5 6\n\n7 8 9 0 0 1\n"),
             Catch::Contains("line 4") && Catch::Contains("6 columns") && Catch::Contains("line 1"));
  CHECK_THAT(error("word.xyz", "1 2 3\n4 5 six\n"), Catch::Contains("line 2") && Catch::Contains("six"));
  CHECK_THAT(error("label.xyz", "1 2 3 0 0 1 0.5\n"), Catch::Contains("line 1") && Catch::Contains("cavity"));
  CHECK_THAT(error("many.xyz", "1 2 3 4 5 6 7 8 9 10 11\n"), Catch::Contains("11 columns"));
  CHECK_THAT(error("binary.xyz", std::string("1 2 3\n\0", 7)), Catch::Contains("binary"));
}

TEST_CASE("XYZ with decimal commas is refused naming the line; comma-separated columns are fine", "[xyz_io]")
{
  TempDir dir;
  writeBytes(dir.file("comma.xyz"), "1 2 3\n0,5 0,25 0,5\n");
  const std::string message = ioErrorOf([&] { crass::loadXyz(dir.file("comma.xyz")); });
  CHECK_THAT(message, Catch::Contains("comma.xyz") && Catch::Contains("line 2") && Catch::Contains("decimal comma"));
  writeBytes(dir.file("one.xyz"), "1,5 2 3\n");
  CHECK_THAT(ioErrorOf([&] { crass::loadXyz(dir.file("one.xyz")); }), Catch::Contains("line 1"));
  // Commas as the separator, with or without blanks after them, stay accepted.
  writeBytes(dir.file("csv.xyz"), "1,2,3\n1.5, 2.5, 3.5\n4 ,5 ,6\n");
  CHECK(crass::loadXyz(dir.file("csv.xyz")).cloud->size() == 3);
}
