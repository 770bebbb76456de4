#include "fixtures.h"

#include <crass/io/atomic_file.h>
#include <crass/io/ply_writer.h>

#include <algorithm>

using namespace test_io;

TEST_CASE("a successful atomic write leaves only the target", "[atomic_file]")
{
  TempDir dir;
  crass::writeFileAtomically(dir.file("t.txt"),
                             [](std::ostream& out) { out << "hello"; });
  CHECK(readBytes(dir.file("t.txt")) == "hello");
  crass::saveCloud(dir.file("c.ply"), makeCloud(10));
  crass::saveCloud(dir.file("c.pcd"), makeCloud(10));
  auto entries = dir.entries();
  std::sort(entries.begin(), entries.end());
  CHECK(entries == std::vector<std::string>{"c.pcd", "c.ply", "t.txt"});
}

TEST_CASE("a failed atomic write leaves the target as it was and no temporary file",
          "[atomic_file]")
{
  TempDir dir;
  writeBytes(dir.file("keep.ply"), "old content");

  SECTION("the writer throws")
  {
    CHECK_THROWS_AS(crass::writeFileAtomically(dir.file("keep.ply"),
                                               [](std::ostream& out) {
                                                 out << "partial";
                                                 throw crass::IoError("stop");
                                               }),
                    crass::IoError);
  }
  SECTION("the cloud cannot be written")
  {
    const std::vector<int> wrong(1, 0);
    crass::SaveOptions options;
    options.cavity = &wrong;
    CHECK_THROWS_AS(crass::saveCloud(dir.file("keep.ply"), makeCloud(5), options),
                    crass::IoError);
  }
  SECTION("the target is a directory")
  {
    std::filesystem::create_directory(dir.file("sub.ply"));
    CHECK_THAT(ioErrorOf([&] { crass::saveCloud(dir.file("sub.ply"), makeCloud(5)); }),
               Catch::Contains("sub.ply"));
    CHECK(std::filesystem::is_directory(dir.file("sub.ply")));
    CHECK(std::filesystem::is_empty(dir.file("sub.ply")));
  }
  CHECK(readBytes(dir.file("keep.ply")) == "old content");
  for (const std::string& name : dir.entries())
    CHECK(name.find(".tmp") == std::string::npos);
}

TEST_CASE("writing into a directory that does not exist fails cleanly", "[atomic_file]")
{
  TempDir dir;
  const std::string target = dir.file("missing/dir/out.ply");
  for (const char* name : {"out.ply", "out.pcd", "out.obj", "out.xyz"}) {
    const std::string path = dir.file(std::string("missing/") + name);
    CHECK_THAT(ioErrorOf([&] { crass::saveCloud(path, makeCloud(5)); }),
               Catch::Contains(path) && Catch::Contains("temporary file"));
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("missing")));
  CHECK(dir.entries().empty());
  CHECK_THROWS_AS(crass::writePly(target, makeCloud(5)), crass::IoError);
}
