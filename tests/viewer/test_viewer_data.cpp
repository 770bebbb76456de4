#include "viewer_fixture.h"

#include <crass/pipeline/maps_file.h>
#include <crass/viewer/viewer_data.h>

#include <crass/pipeline/errors.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>

namespace {

crass::ViewerInputs
demoInputs()
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  crass::ViewerInputs in;
  in.cloud = demo.scan;
  in.maps = demo.maps;
  in.report = demo.report;
  in.filled = demo.filled;
  in.truth = demo.truth;
  return in;
}

/// Runs `load` and checks that it throws an IoError whose one-line message starts
/// with `file` and contains `why`.
template <typename F>
void
checkRefused(F load, const std::string& file, const std::string& why)
{
  try {
    load();
    FAIL("no error; expected one naming " << file);
  }
  catch (const crass::IoError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.find(file) == 0);
    CHECK(message.find(why) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
}

} // namespace

TEST_CASE("the maps mode gathers cloud, maps, report, patches and truth", "[viewer_data]")
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  const crass::ViewerData data = crass::loadViewerData(demoInputs());
  REQUIRE(data.cloud->size() == demo.points);
  CHECK(data.hasMaps());
  CHECK(data.has_status);
  CHECK(data.amd == Approx(0.95).epsilon(0.1));
  CHECK(data.wedge_angle_threshold == Approx(0.48 * EIGEN_PI));
  REQUIRE(data.cavities.size() >= demo.cavities_cut);
  std::set<int> ids;
  std::size_t filled = 0;
  for (const crass::ViewerCavity& c : data.cavities) {
    CHECK(ids.insert(c.report.id).second);
    CHECK(!c.points.empty());
    CHECK(c.points.size() == c.report.boundary_points);
    CHECK(c.radius > 0.0);
    // On the sphere the outward normal of a rim points away from the centre.
    CHECK(c.normal.dot(c.centre.normalized()) > 0.9);
    filled += c.filled();
  }
  CHECK(filled == demo.cavities_cut);
  REQUIRE(!data.patches->empty());
  REQUIRE(data.patch_cavity.size() == data.patches->size());
  for (int id : data.patch_cavity) {
    REQUIRE(data.findCavity(id));
    CHECK(data.findCavity(id)->filled());
  }
  CHECK(data.truth->size() > 0);
  CHECK(data.findCavity(12345) == nullptr);
}

TEST_CASE("the pipeline mode computes what crass fill wrote", "[viewer_data]")
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  const crass::ViewerData files = crass::loadViewerData(demoInputs());
  std::vector<std::string> stages;
  const crass::ViewerData run = crass::runViewerPipeline(
      demo.scan, crass::parseConfig(crass::defaultConfigText(), "built-in default"), 1,
      [&](const std::string& stage, double) { stages.push_back(stage); });
  CHECK(stages.front() == "load");
  REQUIRE(run.cloud->size() == files.cloud->size());
  CHECK(run.amd == Approx(files.amd));
  // The whole map, though the default configuration does not ask for it.
  for (std::size_t i = 0; i < run.alpha_max.size(); ++i) {
    REQUIRE(std::isfinite(run.alpha_max[i]));
    REQUIRE(run.alpha_max[i] == files.alpha_max[i]);
  }
  CHECK(run.boundary == files.boundary);
  CHECK(run.cavity == files.cavity);
  REQUIRE(run.cavities.size() == files.cavities.size());
  for (std::size_t k = 0; k < run.cavities.size(); ++k)
    CHECK(run.cavities[k].report.status == files.cavities[k].report.status);
  CHECK(run.patches->size() == files.patches->size());

  // A configuration without a boundary_selection stage still gives the whole map.
  const crass::PipelineConfig fill_only = crass::parseConfig("pipeline:\n  - stage: fill\n", "fill.yaml");
  const crass::ViewerData fill = crass::runViewerPipeline(demo.scan, fill_only, 1);
  CHECK(fill.alpha_max == run.alpha_max);
  CHECK(fill.cavities.size() == run.cavities.size());
  CHECK(fill.source == "pipeline fill.yaml");
}

TEST_CASE("clouds without normals: from the maps, estimated by the pipeline, or refused", "[viewer_data]")
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  crass::test::TempDir dir;
  const crass::LoadedCloud scan = crass::loadCloud(demo.scan);
  crass::SaveOptions plain;
  plain.normals = false;
  crass::saveCloud(dir.file("plain.ply"), *scan.cloud, plain);

  crass::ViewerInputs in = demoInputs();
  in.cloud = dir.file("plain.ply");
  const crass::ViewerData data = crass::loadViewerData(in);
  REQUIRE(data.cloud->size() == scan.cloud->size());
  CHECK(data.cloud->at(0).getNormalVector3fMap() == scan.cloud->at(0).getNormalVector3fMap());
  CHECK(!data.notes.empty());

  const crass::ViewerData estimated = crass::runViewerPipeline(
      dir.file("plain.ply"), crass::parseConfig(crass::defaultConfigText(), "built-in default"), 1);
  CHECK(estimated.cloud->size() == scan.cloud->size());
  CHECK(std::isfinite(estimated.cloud->at(0).normal_x));

  // Neither the cloud nor the maps have normals.
  std::ofstream(dir.file("three.xyz")) << "0 0 0\n1 0 0\n0 1 0\n";
  std::ofstream(dir.file("three_maps.ply"))
      << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
         "y\nproperty float z\n"
         "property float alpha_max\nproperty float centroid_offset\nproperty uchar "
         "boundary\nproperty int cavity\n"
         "end_header\n0 0 0 1 0 0 -1\n1 0 0 1 0 0 -1\n0 1 0 1 0 0 -1\n";
  in = crass::ViewerInputs();
  in.cloud = dir.file("three.xyz");
  in.maps = dir.file("three_maps.ply");
  checkRefused([&] { crass::loadViewerData(in); }, in.cloud, "no normals");
}

TEST_CASE("mismatched or unreadable inputs are refused naming the file", "[viewer_data]")
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  crass::test::TempDir dir;
  const crass::LoadedCloud scan = crass::loadCloud(demo.scan);

  // Maps of another cloud.
  pcl::PointCloud<pcl::PointXYZRGBNormal> fewer(*scan.cloud);
  fewer.resize(fewer.size() - 5);
  crass::saveCloud(dir.file("fewer.ply"), fewer);
  crass::ViewerInputs in = demoInputs();
  in.cloud = dir.file("fewer.ply");
  checkRefused([&] { crass::loadViewerData(in); }, demo.maps, "not its maps");

  // NaN points: crass dropped them before the selection, so the maps still fit.
  pcl::PointCloud<pcl::PointXYZRGBNormal> holes(*scan.cloud);
  pcl::PointXYZRGBNormal nan_point = holes[0];
  nan_point.x = nan_point.y = nan_point.z = std::numeric_limits<float>::quiet_NaN();
  holes.insert(holes.begin() + 10, nan_point);
  holes.push_back(nan_point);
  crass::saveCloud(dir.file("holes.ply"), holes);
  in.cloud = dir.file("holes.ply");
  CHECK(crass::loadViewerData(in).cloud->size() == scan.cloud->size());

  in = demoInputs();
  in.cloud = dir.file("nothere.ply");
  checkRefused([&] { crass::loadViewerData(in); }, in.cloud, "");
  in = demoInputs();
  in.maps = dir.file("nothere_maps.ply");
  checkRefused([&] { crass::loadViewerData(in); }, in.maps, "cannot open");
  in = demoInputs();
  in.filled = demo.scan; // no cavity field
  checkRefused([&] { crass::loadViewerData(in); }, demo.scan, "cavity");
  in = demoInputs();
  in.report = dir.file("empty_report.json");
  std::ofstream(in.report) << "{\"cavities\": []}\n";
  checkRefused([&] { crass::loadViewerData(in); }, in.report, "not the report");

  CHECK_THROWS_AS(crass::runViewerPipeline(dir.file("nothere.ply"),
                                           crass::parseConfig(crass::defaultConfigText(), "default")),
                  crass::IoError);
  std::ofstream(dir.file("tiny.xyz")) << "0 0 0\n1 0 0\n";
  CHECK_THROWS_AS(crass::runViewerPipeline(dir.file("tiny.xyz"),
                                           crass::parseConfig(crass::defaultConfigText(), "default")),
                  crass::RunError);
}

namespace {

/// The demo report with `"kind": KIND` next to every cavity's status, as the report
/// of the robust test will have it.
std::string
reportWithKinds(const crass::test::TempDir& dir, const std::string& kind)
{
  std::ifstream in(crass::test::demoFiles().report);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string status = "\"status\":";
  for (std::size_t at = text.find(status); at != std::string::npos;
       at = text.find(status, at + status.size() + kind.size() + 12))
    text.insert(at, "\"kind\": \"" + kind + "\", ");
  const std::string path = dir.file("report_with_kinds.json");
  std::ofstream(path) << text;
  return path;
}

} // namespace

TEST_CASE("the maps mode carries the robust test's maps and the cavities' kinds", "[viewer_data]")
{
  const crass::test::RobustMaps& robust = crass::test::demoRobustMaps();
  crass::test::TempDir dir;
  crass::ViewerInputs in = demoInputs();
  in.maps = robust.path;
  in.report = reportWithKinds(dir, "hole");
  const crass::ViewerData data = crass::loadViewerData(in);
  REQUIRE(data.empty_circle.size() == data.cloud->size());
  REQUIRE(data.local_spacing.size() == data.cloud->size());
  REQUIRE(data.strength.size() == data.cloud->size());
  CHECK(data.empty_circle == robust.maps.empty_circle);
  CHECK(data.local_spacing == robust.maps.local_spacing);
  CHECK(data.strength == robust.maps.strength);
  CHECK(data.alpha_max == robust.maps.alpha_max);
  REQUIRE(!data.cavities.empty());
  for (const crass::ViewerCavity& c : data.cavities)
    CHECK(c.kind == "hole");

  // The maps and the report crass writes itself: kinds always, the new maps when the
  // robust test ran.
  const crass::ViewerData old = crass::loadViewerData(demoInputs());
  CHECK(old.hasMaps());
  if (crass::loadMaps(demoInputs().maps).strength.empty()) {
    CHECK(old.empty_circle.empty());
    CHECK(old.local_spacing.empty());
    CHECK(old.strength.empty());
  }
  for (const crass::ViewerCavity& c : old.cavities)
    CHECK(!c.kind.empty());

  // Values that were not computed are counted in a note, as for alpha_max.
  crass::PointMaps partial = robust.maps;
  for (std::size_t i = 0; i < partial.size(); i += 10)
    partial.local_spacing[i] = std::numeric_limits<float>::quiet_NaN();
  in.maps = dir.file("partial_maps.ply");
  crass::saveMaps(in.maps, partial.points, partial);
  const crass::ViewerData some = crass::loadViewerData(in);
  CHECK(std::isnan(some.local_spacing[0]));
  CHECK(some.local_spacing[1] == robust.maps.local_spacing[1]);
  const std::size_t computed = partial.size() - (partial.size() + 9) / 10;
  const std::string expected = "local_spacing computed for " + std::to_string(computed) + " of " +
                               std::to_string(partial.size());
  bool noted = false;
  for (const std::string& note : some.notes)
    noted = noted || note.find(expected) == 0;
  CHECK(noted);
}

TEST_CASE("loadMaps reads the maps PLY that crass writes", "[maps_file]")
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  const crass::PointMaps maps = crass::loadMaps(demo.maps);
  REQUIRE(maps.size() == demo.points);
  CHECK(maps.has_normals);
  REQUIRE(maps.alpha_max.size() == maps.size());
  REQUIRE(maps.cavity.size() == maps.size());

  const crass::LoadedCloud scan = crass::loadCloud(demo.scan);
  std::size_t boundary = 0, in_cavity = 0, finite_alpha = 0;
  for (std::size_t i = 0; i < maps.size(); ++i) {
    // Same points, in the same order, as the scan the selection ran on.
    REQUIRE(maps.points[i].getVector3fMap() == scan.cloud->at(i).getVector3fMap());
    boundary += maps.boundary[i];
    finite_alpha += std::isfinite(maps.alpha_max[i]);
    if (maps.cavity[i] >= 0) {
      ++in_cavity;
      CHECK(maps.boundary[i] == 1); // only boundary points belong to cavities
    }
    CHECK(std::abs(maps.points[i].getNormalVector3fMap().norm() - 1.0f) < 1e-4f);
  }
  CHECK(finite_alpha == maps.size()); // all_wedge_angles was set
  // The robust test's maps: absent, or one entry per point once crass writes them.
  for (std::size_t size : {maps.empty_circle.size(), maps.local_spacing.size(), maps.strength.size()})
    CHECK((size == 0 || size == maps.size()));
  CHECK(boundary > 0);
  CHECK(in_cavity > 0);
  CHECK(in_cavity <= boundary);
}
