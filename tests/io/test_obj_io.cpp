#include "fixtures.h"

#include <crass/io/obj_io.h>

using namespace test_io;

TEST_CASE("OBJ normals from v//vn faces", "[obj_io]")
{
  const std::string text = "# a triangle and a lone vertex\nmtllib x.mtl\no thing\n"
                           "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\n"
                           "vn 0 0 1\nvn 0 0 -1\n"
                           "g group\ns off\nusemtl m\n"
                           "f 1//1 2//1 3//2\n"
                           "f 3//1 2//2 1//2\n"; // later normals do not replace the first
  TempDir dir;
  writeBytes(dir.file("f.obj"), text);
  const crass::LoadedCloud loaded = crass::loadObj(dir.file("f.obj"));
  CHECK(loaded.format == "obj");
  CHECK(loaded.has_normals);
  CHECK_FALSE(loaded.has_colour);
  CHECK(loaded.cavity.empty());
  REQUIRE(loaded.cloud->size() == 4);
  CHECK(loaded.cloud->at(0).normal_z == 1.0f);
  CHECK(loaded.cloud->at(1).normal_z == 1.0f);
  CHECK(loaded.cloud->at(2).normal_z == -1.0f);
  CHECK(std::isnan(loaded.cloud->at(3).normal_x)); // in no face
  CHECK(loaded.cloud->at(3).y == 5.0f);
}

TEST_CASE("OBJ normals from v/vt/vn faces with negative indices win over index pairing", "[obj_io]")
{
  // As many vn as v, but the faces pair them the other way round (like SMPL-X).
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                           "vt 0 0\nvt 1 0\nvt 0 1\n"
                           "vn 1 0 0\nvn 0 1 0\nvn 0 0 1\n"
                           "f -3/1/-1 -2/2/-2 -1/3/-3\n";
  TempDir dir;
  writeBytes(dir.file("t.obj"), text);
  const crass::LoadedCloud loaded = crass::loadObj(dir.file("t.obj"));
  CHECK(loaded.has_normals);
  CHECK(loaded.cloud->at(0).normal_z == 1.0f);
  CHECK(loaded.cloud->at(1).normal_y == 1.0f);
  CHECK(loaded.cloud->at(2).normal_x == 1.0f);
}

TEST_CASE("OBJ vn paired by index when no face names a normal", "[obj_io]")
{
  TempDir dir;
  writeBytes(dir.file("i.obj"), "v 1 2 3\nvn 0 1 0\nv 4 5 6\nvn 1 0 0\nf 1 2 2\nf 1/1 2/2 1/1\n");
  crass::LoadedCloud loaded = crass::loadObj(dir.file("i.obj"));
  CHECK(loaded.has_normals);
  CHECK(loaded.cloud->at(0).normal_y == 1.0f);
  CHECK(loaded.cloud->at(1).normal_x == 1.0f);

  // A different count and no face normals: no normals at all.
  writeBytes(dir.file("none.obj"), "v 1 2 3\nv 4 5 6\nvn 0 1 0\n");
  loaded = crass::loadObj(dir.file("none.obj"));
  CHECK_FALSE(loaded.has_normals);
  CHECK(std::isnan(loaded.cloud->at(0).normal_x));
}

TEST_CASE("OBJ vertex colours and w", "[obj_io]")
{
  TempDir dir;
  writeBytes(dir.file("c.obj"), "v 1 2 3 1 0.5 0\nv 4 5 6 0 0 1\n");
  crass::LoadedCloud loaded = crass::loadObj(dir.file("c.obj"));
  CHECK(loaded.has_colour);
  CHECK((int(loaded.cloud->at(0).r) == 255 && int(loaded.cloud->at(0).g) == 128 && int(loaded.cloud->at(0).b) == 0));
  CHECK(int(loaded.cloud->at(1).b) == 255);

  writeBytes(dir.file("w.obj"), "v 1 2 3 1.0\nv 4 5 6 1 0.5 0\n");
  loaded = crass::loadObj(dir.file("w.obj"));
  CHECK_FALSE(loaded.has_colour); // only some vertices have one
  CHECK(int(loaded.cloud->at(1).g) == 255);
  CHECK(loaded.cloud->at(0).z == 3.0f);
}

TEST_CASE("saveObj writes v and vn lines and notes the labels it cannot store", "[obj_io]")
{
  const Cloud cloud = makeCloud(10);
  const std::vector<int> labels = makeLabels(cloud.size());
  TempDir dir;
  crass::SaveOptions options;
  options.cavity = &labels;
  crass::saveObj(dir.file("s.obj"), cloud, options);
  const std::string text = readBytes(dir.file("s.obj"));
  CHECK_THAT(text, Catch::Contains("# crass cavity labels not stored in OBJ\n"));
  CHECK_THAT(text, !Catch::Contains("\nf "));
  const crass::LoadedCloud loaded = crass::loadObj(dir.file("s.obj"));
  CHECK(loaded.has_normals);
  CHECK(loaded.cavity.empty());
  checkSameCloud(cloud, *loaded.cloud, true, false);

  crass::saveObj(dir.file("plain.obj"), cloud);
  CHECK_THAT(readBytes(dir.file("plain.obj")), !Catch::Contains("cavity"));
}

TEST_CASE("bad OBJ files raise IoErrors naming the file and the line", "[obj_io]")
{
  TempDir dir;
  const auto error = [&](const std::string& name, const std::string& bytes) {
    writeBytes(dir.file(name), bytes);
    const std::string message = ioErrorOf([&] { crass::loadObj(dir.file(name)); });
    CHECK_THAT(message, Catch::Contains(name));
    return message;
  };
  CHECK_THAT(error("empty.obj", ""), Catch::Contains("empty file"));
  CHECK_THAT(error("binary.obj", std::string("v 1 2 3\n\0\x01", 10)), Catch::Contains("binary"));
  CHECK_THAT(error("short.obj", "v 1 2 3\nv 1 2\n"), Catch::Contains("line 2"));
  CHECK_THAT(error("five.obj", "# c\nv 1 2 3 4 5\n"), Catch::Contains("line 2") && Catch::Contains("5 values"));
  CHECK_THAT(error("eight.obj", "v 1 2 3 4 5 6 7 8\n"), Catch::Contains("line 1"));
  CHECK_THAT(error("word.obj", "v 1 2 3\n\nv 1 two 3\n"), Catch::Contains("line 3") && Catch::Contains("two"));
  CHECK_THAT(error("vn.obj", "v 1 2 3\nvn 0 1\n"), Catch::Contains("line 2") && Catch::Contains("vn"));
  CHECK_THAT(error("face.obj", "v 1 2 3\nvn 0 0 1\nf 1//1 x//1 1//1\n"), Catch::Contains("line 3"));
  CHECK_THAT(error("zero.obj", "v 1 2 3\nvn 0 0 1\nf 0//1 1//1 1//1\n"), Catch::Contains("line 3"));
  CHECK_THAT(error("range.obj", "v 1 2 3\nvn 0 0 1\nf 1//1 9//1 1//1\n"),
             Catch::Contains("line 3") && Catch::Contains("vertex 9"));
  CHECK_THAT(error("nrange.obj", "v 1 2 3\nvn 0 0 1\nf 1//1 1//4 1//1\n"),
             Catch::Contains("line 3") && Catch::Contains("normal 4"));
  CHECK_THAT(error("negative.obj", "v 1 2 3\nvn 0 0 1\nf -2//1 1//1 1//1\n"), Catch::Contains("line 3"));
}
