#pragma once

// A generated demo scan (a sphere at unit spacing with disc cavities) and the files
// `crass fill` writes for it (filled cloud, report, maps), made once per test run in
// a temporary directory.

#include "../support/temp_dir.h"

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/synthetic.h>
#include <crass/io/cloud_io.h>
#include <crass/pipeline/runner.h>

#include <pcl/common/io.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace crass::test {

struct DemoFiles {
  std::filesystem::path dir;
  std::string scan, filled, report, maps, truth;
  std::size_t points = 0;
  std::size_t cavities_cut = 0;
};


/// The demo scan and what `crass fill --set outputs.maps=...` (the library's runScan,
/// with the whole alpha_max map) writes for it.
inline const DemoFiles&
demoFiles()
{
  static TempDir dir;
  static const DemoFiles files = [] {
    DemoFiles f;
    f.dir = dir.path();
    const std::size_t n = 30000;
    const auto sphere = makeSphere(n, sphereRadiusForSpacing(n, 1.0));
    const auto discs = randomDiscCavities(sphere, 3, 5.0, 8.0, 14.0, 7);
    const CutResult cut = cutCavities(sphere, discs);
    f.points = cut.kept.size();
    f.cavities_cut = discs.size();
    pcl::PointCloud<pcl::PointXYZRGBNormal> scan, truth;
    pcl::copyPointCloud(cut.kept, scan);
    pcl::copyPointCloud(cut.removed, truth);
    f.scan = dir.file("demo_scan.ply");
    f.truth = dir.file("demo_truth.ply");
    saveCloud(f.scan, scan);
    saveCloud(f.truth, truth);

    PipelineConfig config = parseConfig(defaultConfigText(), "built-in default",
                                        {"boundary_selection.all_wedge_angles=true"});
    config.outputs.cloud = dir.file("{stem}_filled.ply");
    config.outputs.report = dir.file("{stem}_report.json");
    config.outputs.maps = dir.file("{stem}_maps.ply");
    RunOptions options;
    options.threads = 1;
    const ScanSummary s = runScan(config, f.scan, options);
    if (!s.ok)
      throw std::runtime_error("demo run failed: " + s.error);
    f.filled = s.cloud_path;
    f.report = s.report_path;
    f.maps = s.maps_path;
    return f;
  }();
  return files;
}

} // namespace crass::test
