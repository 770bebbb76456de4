#pragma once

#include <crass/filters/cavity.h>

#include <optional>
#include <string>
#include <vector>

namespace crass {

/// One row of the report's cavity table: what the library reports per cavity, and
/// what newer reports add.
struct ReportedCavity : CavityReport {
  /// What the loop is (`kind`, next to `status`): "hole", "outer_rim", "opening",
  /// "sampling_gap" or "open_fragment", kept as written so that a newer kind shows
  /// too; empty in reports written before crass classified its loops.
  std::string kind;
};

/// What the viewer takes from a run report (the JSON `crass fill` / `crass run` write,
/// see modules/pipeline/src/report.cpp).
struct RunReport {
  /// input.path, output.cloud, output.maps (empty when absent).
  std::string input;
  std::string cloud;
  std::string maps;
  /// amd.value, cloud units (0 when absent).
  double amd = 0.0;
  /// The resolved eps_bangle (radians) and eps_dist (cloud units) of the report's
  /// boundary_selection stage; unset when the configuration had none (the fill stage
  /// then ran the selection at its defaults, 0.48 pi and 0.3 AMD).
  std::optional<double> wedge_angle_threshold;
  std::optional<double> distance_threshold;
  /// The per-cavity table, in report order.
  std::vector<ReportedCavity> cavities;
};

/// Parses the status names of toString(CavityStatus) ("filled", "open", ...).
std::optional<CavityStatus>
cavityStatusFromString(const std::string& name);

/// Reads a run report (parsed with yaml-cpp, which reads JSON). Throws IoError, one
/// line naming the file, when it cannot be read or parsed or is not a crass report
/// (no `cavities` list). Unknown cavity statuses (a newer crass) read as
/// CavityStatus::Skipped with the name in `detail`.
RunReport
loadRunReport(const std::string& path);

} // namespace crass
