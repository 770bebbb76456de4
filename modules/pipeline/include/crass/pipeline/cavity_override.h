#pragma once

#include <crass/filters/cavity.h>
#include <crass/filters/cavity_filling.h>
#include <crass/pipeline/value.h>

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crass {

/// One entry of the config's `cavities:` list: which cavities it selects (by id from
/// an earlier report, or by the boundary centroid lying in a sphere or a box) and the
/// patch parameters it overrides (paper: "parameters adjusted to the characteristics
/// of the individual cavity").
struct CavityOverride {
  enum class Selector { Id, Sphere, Box };
  Selector selector = Selector::Id;
  int id = -1;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Length radius;
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();
  /// The overridden keys of PatchParameters (degree, boundary_weight, ...).
  std::map<std::string, Value> values;
  /// "FILE:LINE" of the entry, for the report.
  std::string where;

  bool
  selects(const Cavity& cavity, const Eigen::Vector3d& centroid, double amd) const;

  /// Applies `values` to `patch`.
  void
  apply(PatchParameters& patch, double amd) const;
};

/// The keys a `cavities:` entry may override (the fill stage's patch keys and `skip`).
const std::vector<KeySpec>&
cavityOverrideKeys();

/// The keys that select cavities: `id`, and those of `sphere` and `box`.
const std::vector<KeySpec>&
cavitySelectorKeys();

/// Parses the `cavities:` list (`node` may be null). Throws ConfigError naming the
/// file, line and key (also for a key given twice in an entry).
std::vector<CavityOverride>
parseCavityOverrides(const YAML::Node& node, const std::string& file);

} // namespace crass
