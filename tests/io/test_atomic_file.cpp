#include "fixtures.h"

#include <crass/io/atomic_file.h>
#include <crass/io/ply_writer.h>

#include <algorithm>
#include <csignal>
#include <functional>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>

using namespace test_io;

TEST_CASE("a successful atomic write leaves only the target", "[atomic_file]")
{
  TempDir dir;
  crass::writeFileAtomically(dir.file("t.txt"), [](std::ostream& out) { out << "hello"; });
  CHECK(readBytes(dir.file("t.txt")) == "hello");
  crass::saveCloud(dir.file("c.ply"), makeCloud(10));
  crass::saveCloud(dir.file("c.pcd"), makeCloud(10));
  auto entries = dir.entries();
  std::sort(entries.begin(), entries.end());
  CHECK(entries == std::vector<std::string>{"c.pcd", "c.ply", "t.txt"});
}

TEST_CASE("a failed atomic write leaves the target as it was and no temporary file", "[atomic_file]")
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
    CHECK_THROWS_AS(crass::saveCloud(dir.file("keep.ply"), makeCloud(5), options), crass::IoError);
  }
  SECTION("the target is a directory")
  {
    std::filesystem::create_directory(dir.file("sub.ply"));
    CHECK_THAT(ioErrorOf([&] { crass::saveCloud(dir.file("sub.ply"), makeCloud(5)); }), Catch::Contains("sub.ply"));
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
               Catch::Contains(path) && Catch::Contains("output directory") && Catch::Contains("does not exist"));
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("missing")));
  CHECK(dir.entries().empty());
  CHECK_THROWS_AS(crass::writePly(target, makeCloud(5)), crass::IoError);
}

namespace {

/// Runs `write` into `path` in a forked child and returns its wait status.
int
writeInChild(const std::string& path, const std::function<void(std::ostream&)>& write)
{
  const pid_t child = ::fork();
  if (child == 0) {
    // Catch2 handles these signals itself; a crass program leaves them at default.
    for (const int signal_number : {SIGINT, SIGTERM, SIGHUP})
      ::signal(signal_number, SIG_DFL);
    try {
      crass::writeFileAtomically(path, write);
    }
    catch (...) {
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

std::size_t
temporaries(const TempDir& dir)
{
  std::size_t n = 0;
  for (const std::string& name : dir.entries())
    n += crass::isTemporaryName(name);
  return n;
}

} // namespace

TEST_CASE("SIGINT and SIGTERM during a save remove the temporary file and still end the process",
          "[atomic_file][signals]")
{
  TempDir dir;
  writeBytes(dir.file("keep.ply"), "old content");
  for (const int signal_number : {SIGTERM, SIGINT}) {
    const int status = writeInChild(dir.file("keep.ply"), [&](std::ostream& out) {
      out << std::string(1 << 20, 'x');
      out.flush();
      ::kill(::getpid(), signal_number);
      out << "never";
    });
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == signal_number);
    CHECK(temporaries(dir) == 0);
    CHECK(readBytes(dir.file("keep.ply")) == "old content");
  }
}

TEST_CASE("a temporary file left by SIGKILL is removed by the next write there", "[atomic_file][signals]")
{
  TempDir dir;
  const int status = writeInChild(dir.file("a.ply"), [](std::ostream& out) {
    out << std::string(1 << 16, 'x');
    out.flush();
    ::kill(::getpid(), SIGKILL);
  });
  CHECK(WIFSIGNALED(status));
  REQUIRE(temporaries(dir) == 1); // SIGKILL cannot be handled
  crass::writeFileAtomically(dir.file("b.txt"), [](std::ostream& out) { out << "b"; });
  CHECK(temporaries(dir) == 0);
  CHECK(!std::filesystem::exists(dir.file("a.ply")));
}

TEST_CASE("temporary names are short, so names of 255 bytes can be written", "[atomic_file]")
{
  TempDir dir;
  for (const std::size_t length : {240, 250, 255}) {
    const std::string name = std::string(length - 4, 'n') + ".ply";
    crass::saveCloud(dir.file(name), makeCloud(5));
    CHECK(crass::loadCloud(dir.file(name)).cloud->size() == 5);
  }
  CHECK(crass::isTemporaryName(".crass-123-abc123.tmp"));
  CHECK(!crass::isTemporaryName(".crass-x-abc123.tmp"));
  CHECK(!crass::isTemporaryName("scan.ply"));
}

TEST_CASE("an existing output keeps its mode; a new one gets the umask's", "[atomic_file]")
{
  TempDir dir;
  writeBytes(dir.file("private.ply"), "old");
  ::chmod(dir.file("private.ply").c_str(), 0600);
  crass::saveCloud(dir.file("private.ply"), makeCloud(5));
  struct stat info {};
  REQUIRE(::stat(dir.file("private.ply").c_str(), &info) == 0);
  CHECK((info.st_mode & 07777) == 0600);

  const mode_t old_mask = ::umask(022);
  crass::saveCloud(dir.file("new.ply"), makeCloud(5));
  ::umask(old_mask);
  REQUIRE(::stat(dir.file("new.ply").c_str(), &info) == 0);
  CHECK((info.st_mode & 07777) == 0644);
}

TEST_CASE("a cloud goes to standard output and comes back from standard input", "[atomic_file][cloud_io]")
{
  TempDir dir;
  const Cloud cloud = makeCloud(20);
  // Standard output redirected to a file for the duration.
  const int saved = ::dup(STDOUT_FILENO);
  const int file = ::open(dir.file("stdout.pcd").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  REQUIRE(file >= 0);
  ::dup2(file, STDOUT_FILENO);
  crass::saveCloud("-", cloud, {}, crass::CloudFormat::Pcd);
  ::dup2(saved, STDOUT_FILENO);
  ::close(file);
  ::close(saved);
  CHECK(temporaries(dir) == 0);
  CHECK(crass::loadCloud(dir.file("stdout.pcd")).cloud->size() == 20);

  const int saved_in = ::dup(STDIN_FILENO);
  const int in = ::open(dir.file("stdout.pcd").c_str(), O_RDONLY);
  REQUIRE(in >= 0);
  ::dup2(in, STDIN_FILENO);
  const crass::LoadedCloud back = crass::loadCloud("-", crass::CloudFormat::Pcd);
  ::dup2(saved_in, STDIN_FILENO);
  ::close(in);
  ::close(saved_in);
  REQUIRE(back.cloud->size() == 20);
  CHECK(back.cloud->at(7).x == cloud[7].x);
  CHECK_THROWS_AS(crass::formatFromName("ply2"), crass::IoError);
  CHECK(crass::formatFromName("XYZ") == crass::CloudFormat::Xyz);
  CHECK(crass::formatFromName("pcd") == crass::CloudFormat::Pcd);
}
