#pragma once

// The generated scene shared by crass-demo and crass-bench: a sphere sampled at unit
// spacing with disc cavities cut out of it (no downloads, same scene for a seed).

#include <crass/assess/artificial_cavities.h>

#include <cstdint>

namespace crass::tools {

struct SceneOptions {
  std::size_t points = 200000;
  std::size_t cavities = 12;
  double min_radius = 3.0; // in sampling spacings (= AMD)
  double max_radius = 30.0;
  std::uint64_t seed = 1;
};

struct Scene {
  double radius = 0.0;                    // of the sphere
  std::vector<DiscCavity> cavities;       // as cut
  pcl::PointCloud<pcl::PointNormal>::Ptr cut;
  pcl::PointCloud<pcl::PointNormal> removed;
};

Scene
makeScene(const SceneOptions& options);

} // namespace crass::tools
