// The crass-view binary: bad input gives one line naming the file and a non-zero exit
// (no display needed, the inputs are checked first); a screenshot run (needs one).

#include "../support/run_command.h"
#include "viewer_fixture.h"

#include <crass/viewer/viewer_scene.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>

namespace {

using Result = crass::test::CommandResult;

Result
crassView(const std::string& args)
{
  return crass::test::runCommand("'" CRASS_VIEW_BINARY "' " + args);
}

std::string
quote(const std::string& path)
{
  return "'" + path + "'";
}

/// The last line of the output (the error), without notes before it.
std::string
lastLine(const std::string& output)
{
  std::string text = output;
  while (!text.empty() && text.back() == '\n')
    text.pop_back();
  const std::size_t nl = text.rfind('\n');
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

} // namespace

TEST_CASE("crass-view: usage errors exit 2, --help exits 0", "[crass_view]")
{
  const Result help = crassView("--help");
  CHECK(help.status == 0);
  CHECK(help.output.find("--screenshot OUT.png") != std::string::npos);
  CHECK(crassView("").status == 2);
  CHECK(crassView("a.ply --layer nope").status == 2);
  const Result both = crassView("a.ply --maps m.ply --config c.yaml");
  CHECK(both.status == 2);
  CHECK(both.output.find("crass-view: ") == 0);
}

TEST_CASE("crass-view: bad input is one line naming the file, exit 1, never a crash", "[crass_view]")
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  crass::test::TempDir dir;
  const auto refused = [&](const std::string& args, const std::string& file, int status = 1) {
    const Result r = crassView(args + " --screenshot " + quote(dir.file("never.png")));
    INFO(args << "\n" << r.output);
    CHECK(r.status == status);
    const std::string line = lastLine(r.output);
    CHECK(line.find("crass-view: ") == 0);
    CHECK(line.find(file) != std::string::npos);
    CHECK(!std::filesystem::exists(dir.file("never.png")));
  };
  const std::string maps = " --maps " + quote(demo.maps) + " --report " + quote(demo.report);

  refused(quote(dir.file("missing.ply")) + maps, dir.file("missing.ply"));
  refused(quote(dir.file("missing.ply")), dir.file("missing.ply")); // pipeline mode
  refused(quote(demo.scan) + " --maps " + quote(dir.file("missing_maps.ply")), dir.file("missing_maps.ply"));

  // Maps whose point count does not match the cloud.
  const crass::LoadedCloud scan = crass::loadCloud(demo.scan);
  pcl::PointCloud<pcl::PointXYZRGBNormal> half(*scan.cloud);
  half.resize(half.size() / 2);
  crass::saveCloud(dir.file("half.ply"), half);
  refused(quote(dir.file("half.ply")) + maps, demo.maps);

  // A cloud without normals, with maps that have none either.
  std::ofstream(dir.file("three.xyz")) << "0 0 0\n1 0 0\n0 1 0\n";
  std::ofstream(dir.file("three_maps.ply"))
      << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
         "y\nproperty float z\n"
         "property float alpha_max\nproperty float centroid_offset\nproperty uchar "
         "boundary\nproperty int cavity\n"
         "end_header\n0 0 0 1 0 0 -1\n1 0 0 1 0 0 -1\n0 1 0 1 0 0 -1\n";
  refused(quote(dir.file("three.xyz")) + " --maps " + quote(dir.file("three_maps.ply")), dir.file("three.xyz"));

  // Not a maps file, not a report, a filled cloud without labels, a bad config.
  refused(quote(demo.scan) + " --maps " + quote(demo.scan), demo.scan);
  refused(quote(demo.scan) + " --maps " + quote(demo.maps) + " --report " + quote(demo.scan), demo.scan);
  refused(quote(demo.scan) + maps + " --filled " + quote(demo.scan), demo.scan);
  std::ofstream(dir.file("bad.yaml")) << "pipeline:\n  - stage: fill\n    degree: 9\n";
  refused(quote(demo.scan) + " --config " + quote(dir.file("bad.yaml")), dir.file("bad.yaml"), 2);
  refused(quote(demo.scan) + " --set fill.nokey=1", "nokey", 2);
  refused(quote(demo.scan) + maps + " --camera cavity:999", "cavity 999", 2);
}

TEST_CASE("crass-view --screenshot writes the PNG and exits", "[display][screenshot]")
{
  std::string why;
  if (!crass::displayAvailable(&why)) {
    WARN("screenshot run skipped: " << why);
    return;
  }
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  crass::test::TempDir dir;
  const std::string out = dir.file("view.png");
  const Result r = crassView(quote(demo.scan) + " --maps " + quote(demo.maps) + " --report " + quote(demo.report) +
                             " --filled " + quote(demo.filled) + " --truth " + quote(demo.truth) + " --screenshot " +
                             quote(out) + " --size 400x300 --camera cavity:0 --layer cloud patches truth cavities");
  INFO(r.output);
  REQUIRE(r.status == 0);
  vtkNew<vtkPNGReader> reader;
  REQUIRE(reader->CanReadFile(out.c_str()));
  reader->SetFileName(out.c_str());
  reader->Update();
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  CHECK(dims[0] == 400);
  CHECK(dims[1] == 300);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    files += entry.is_regular_file();
  CHECK(files == 1); // no temporary file left

  // The robust test's maps, every label mode, from below.
  for (const char* layer : {"strength", "circle", "spacing"}) {
    const Result m = crassView(quote(demo.scan) + " --maps " + quote(crass::test::demoRobustMaps().path) +
                               " --report " + quote(demo.report) + " --screenshot " + quote(out) +
                               " --size 200x150 --camera bottom --labels all --layer cavities skipped " + layer);
    INFO(m.output);
    CHECK(m.status == 0);
    CHECK(m.output.find(std::string("layers ") + layer + ",cavities,skipped") != std::string::npos);
  }
  CHECK(crassView(quote(demo.scan) + " --maps " + quote(demo.maps) + " --screenshot " + quote(out) + " --labels some")
            .status == 2);

  // The pipeline mode, every camera preset.
  for (const char* camera : {"front", "back", "left", "right", "top", "bottom"}) {
    const Result p = crassView(quote(demo.scan) + " --screenshot " + quote(out) + " --size 200x150 --camera " + camera +
                               " --threads 1");
    INFO(p.output);
    CHECK(p.status == 0);
  }
}
