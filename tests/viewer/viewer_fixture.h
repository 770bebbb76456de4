#pragma once

// A generated demo scan (a sphere at unit spacing with disc cavities) and the files
// `crass fill` writes for it (filled cloud, report, maps), made once per test run in
// a temporary directory.

#include "../support/temp_dir.h"

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/synthetic.h>
#include <crass/io/cloud_io.h>
#include <crass/pipeline/maps_file.h>
#include <crass/pipeline/runner.h>

#include <pcl/common/io.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <type_traits>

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

/// The demo's maps with made-up values for the robust test's maps, whose answer the
/// tests know: empty_circle = 2 alpha_max / pi local spacings (large on the rims, NaN
/// where alpha_max is), local_spacing rising linearly with x from 0.5 to 1.5 (cloud
/// units), strength 2 on the cavities' boundary points, 1 on the other boundary points
/// and where alpha_max exceeds 0.8 pi, else 0. Written once next to the demo files.
struct RobustMaps {
  std::string path;
  PointMaps maps;
};

inline const RobustMaps&
demoRobustMaps()
{
  static const RobustMaps robust = [] {
    const DemoFiles& demo = demoFiles();
    RobustMaps r;
    r.maps = loadMaps(demo.maps);
    const std::size_t n = r.maps.size();
    float lo = INFINITY, hi = -INFINITY;
    for (const pcl::PointNormal& p : r.maps.points) {
      lo = std::min(lo, p.x);
      hi = std::max(hi, p.x);
    }
    r.maps.empty_circle.resize(n);
    r.maps.local_spacing.resize(n);
    r.maps.strength.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const float alpha = r.maps.alpha_max[i];
      r.maps.empty_circle[i] = float(2.0 * alpha / EIGEN_PI);
      r.maps.local_spacing[i] = float(0.5 + (r.maps.points[i].x - lo) / (hi - lo));
      r.maps.strength[i] = r.maps.cavity[i] >= 0 ? 2 : r.maps.boundary[i] || alpha > 0.8 * EIGEN_PI ? 1 : 0;
    }
    r.path = (demo.dir / "demo_maps_robust.ply").string();
    saveMaps(r.path, r.maps.points, r.maps);
    return r;
  }();
  return robust;
}

} // namespace crass::test
