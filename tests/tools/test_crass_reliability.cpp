// Issue 11: nothing lost, nothing aborts. Outputs that collide, outputs that are
// inputs, existing outputs, standard input and output, hostile coordinates, and what
// a signal leaves behind, through the crass binary.

#include "cli_fixture.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using crass::test::Sandbox;

namespace {

std::size_t
temporariesIn(const std::string& dir)
{
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    n += crass::isTemporaryName(entry.path().filename().string());
  return n;
}

void
farPointsScan(const Sandbox& box, const std::string& name)
{
  std::string text;
  for (int i = 0; i < 20; ++i)
    text += std::to_string(i % 5) + " " + std::to_string(i / 5) + " 0\n";
  for (int i = 0; i < 3; ++i)
    text += std::to_string(i) + " -3e38 0\n";
  box.write(name, text);
}

} // namespace

TEST_CASE("coordinates whose squared distances overflow float are refused, not aborted on", "[cli][reliability]")
{
  Sandbox box;
  farPointsScan(box, "far.xyz");
  const auto amd = box.crass("amd far.xyz");
  INFO(amd.output);
  CHECK(amd.status == 1);
  CHECK_THAT(amd.output, Catch::Contains("far.xyz") && Catch::Contains("overflow"));
  const auto fill = box.crass("fill far.xyz -o out.ply -q");
  INFO(fill.output);
  CHECK(fill.status == 1);
  CHECK_THAT(fill.output, Catch::Contains("overflow"));
  CHECK(!box.exists("out.ply"));
}

TEST_CASE("outputs that name the same file are refused before any work", "[cli][reliability]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(8000, 1, 5));
  const auto refused = [&](const std::string& args, const std::string& because) {
    const auto r = box.crass(args);
    INFO(args << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains(because));
  };
  refused("fill scan.ply -o out.ply --report ./out.ply -q", "same file");
  CHECK(!box.exists("out.ply"));
  refused("fill scan.ply -o out.ply --set outputs.maps=out.ply -q", "same file");
  refused("fill scan.ply -o '' -q", "empty");
  refused("fill scan.ply -o nothere/out.ply -q", "output directory nothere does not exist");
  refused("fill scan.ply -o - -q", "--format");
  refused("fill scan.ply -o - --format ply2 -q", "unknown point cloud format");
  CHECK(!box.exists("out.ply"));
}

TEST_CASE("crass run keeps two inputs of the same name apart and never overwrites an input", "[cli][reliability]")
{
  Sandbox box;
  std::filesystem::create_directories(box.path("a"));
  std::filesystem::create_directories(box.path("b"));
  crass::test::writeScan(box.path("a/x.ply"), *crass::test::scanWithHoles(8000, 1, 6));
  crass::test::writeScan(box.path("b/x.ply"), *crass::test::scanWithHoles(8000, 1, 7));
  box.write("batch.yaml", "pipeline:\n  - stage: fill\n");
  auto r = box.crass("run batch.yaml a/x.ply b/x.ply -q");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(box.exists("a/x_filled.ply"));
  CHECK(box.exists("b/x_filled.ply"));
  CHECK(box.exists("b/x_report.json"));

  r = box.crass("run batch.yaml a/x.ply b/x.ply --output-dir out -q");
  CHECK(r.status == 0);
  CHECK(box.exists("out/a/x_filled.ply"));
  CHECK(box.exists("out/b/x_filled.ply"));

  // Existing outputs are kept, unless --overwrite; --skip-existing resumes.
  r = box.crass("run batch.yaml a/x.ply b/x.ply -q");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("exists"));
  std::filesystem::remove(box.path("b/x_report.json")); // b did not finish
  r = box.crass("run batch.yaml a/x.ply b/x.ply --skip-existing");
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("skipped") && Catch::Contains("1 skipped"));
  CHECK(box.exists("b/x_report.json"));
  CHECK(box.crass("run batch.yaml a/x.ply b/x.ply --overwrite -q").status == 0);

  // An input that is another input's output.
  crass::test::writeScan(box.path("c.ply"), *crass::test::scanWithHoles(8000, 1, 8));
  crass::test::writeScan(box.path("c_filled.ply"), *crass::test::scanWithHoles(8000, 1, 9));
  const std::string before = std::to_string(std::filesystem::file_size(box.path("c_filled.ply")));
  r = box.crass("run batch.yaml c.ply c_filled.ply --overwrite -q");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("is the input"));
  CHECK(std::to_string(std::filesystem::file_size(box.path("c_filled.ply"))) == before);
  CHECK(!box.exists("c_filled_filled.ply"));
}

TEST_CASE("a dash reads standard input and writes standard output with --format", "[cli][reliability]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(8000, 1, 10));
  auto r = box.crass("fill - -o out.pcd --format ply -q < scan.ply");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(box.exists("out.pcd"));
  // runCommand adds 2>&1 after the command: the braces keep stderr out of the cloud.
  r = crass::test::runCommand("cd '" + box.path("") +
                              "' && { '" CRASS_BINARY
                              "' fill scan.ply -o - --format xyz > stdout.xyz 2> stderr.txt; }");
  CHECK(r.status == 0);
  const crass::LoadedCloud back = crass::loadCloud(box.path("stdout.xyz"));
  CHECK(back.cloud->size() > 8000);
  std::ifstream summary(box.path("stderr.txt"));
  const std::string line((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  CHECK_THAT(line, Catch::Contains("scan.ply -> -"));
  CHECK(!box.exists("-"));
  CHECK(!box.exists("-_report.json"));
  CHECK(temporariesIn(box.path("")) == 0);
}

TEST_CASE("an existing output keeps its mode, and XYZ decimal commas are refused", "[cli][reliability]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(8000, 1, 11));
  box.write("out.ply", "old");
  ::chmod(box.path("out.ply").c_str(), 0600);
  REQUIRE(box.crass("fill scan.ply -o out.ply -q").status == 0);
  struct stat info {};
  REQUIRE(::stat(box.path("out.ply").c_str(), &info) == 0);
  CHECK((info.st_mode & 07777) == 0600);

  box.write("comma.xyz", "0 0 0\n0,5 0,25 0,5\n");
  const auto r = box.crass("fill comma.xyz -o c.ply -q");
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("comma.xyz: line 2") && Catch::Contains("decimal comma"));
}

TEST_CASE("SIGTERM or SIGINT while crass runs leaves no temporary file", "[cli][reliability][signals]")
{
  Sandbox box;
  crass::test::writeScan(box.path("scan.ply"), *crass::test::scanWithHoles(60000, 3, 12));
  for (const int signal_number : {SIGTERM, SIGINT}) {
    for (const int delay_ms : {150, 400, 800}) {
      const pid_t child = ::fork();
      if (child == 0) {
        ::chdir(box.path("").c_str());
        ::execl(CRASS_BINARY, CRASS_BINARY, "fill", "scan.ply", "-o", "out.ply", "-q", "--threads", "1",
                static_cast<char*>(nullptr));
        ::_exit(127);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      ::kill(child, signal_number);
      int status = 0;
      ::waitpid(child, &status, 0);
      CHECK((WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 0)));
      CHECK(temporariesIn(box.path("")) == 0);
    }
  }
}
