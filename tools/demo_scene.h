#pragma once

// The generated scene shared by crass-demo and crass-bench: a sphere sampled at unit
// spacing, or the synthetic body, with disc cavities cut out of it (no downloads, the
// same scene for a seed). Cavity radii are in multiples of the sampling spacing.

#include <crass/assess/artificial_cavities.h>

#include <cstdint>
#include <string>

namespace crass::tools {

struct SceneOptions {
  /// "sphere" (Fibonacci lattice at unit spacing) or "body" (the synthetic torso in
  /// millimetres, crass::makeBody).
  std::string shape = "sphere";
  std::size_t points = 200000;
  std::size_t cavities = 12;
  double min_radius = 3.0; // in sampling spacings (= AMD)
  double max_radius = 30.0;
  std::uint64_t seed = 1;
};

struct Scene {
  double radius = 0.0;              // of the sphere (0 for the body)
  double spacing = 1.0;             // sampling spacing the radii are given in
  std::vector<DiscCavity> cavities; // as cut
  pcl::PointCloud<pcl::PointNormal>::Ptr cut;
  pcl::PointCloud<pcl::PointNormal> removed;
};

Scene
makeScene(const SceneOptions& options);

} // namespace crass::tools
