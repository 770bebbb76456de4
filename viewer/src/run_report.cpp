#include <crass/viewer/run_report.h>

#include <crass/io/atomic_file.h>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <limits>

namespace crass {

std::optional<CavityStatus>
cavityStatusFromString(const std::string& name)
{
  for (CavityStatus s : kCavityStatuses)
    if (name == toString(s))
      return s;
  return std::nullopt;
}

namespace {

/// The node's value as a number; `fallback` for a missing or null (NaN in JSON) node.
double
number(const YAML::Node& node, double fallback = 0.0)
{
  if (!node || node.IsNull() || !node.IsScalar())
    return fallback;
  return node.as<double>();
}

std::string
text(const YAML::Node& node)
{
  return node && node.IsScalar() ? node.as<std::string>() : std::string();
}

} // namespace

RunReport
loadRunReport(const std::string& path)
{
  if (!std::ifstream(path))
    throw IoError(path, "cannot open the report");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e) {
    throw IoError(path, "not a JSON report: line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap() || !root["cavities"] || !root["cavities"].IsSequence())
    throw IoError(path, "not a crass run report (no \"cavities\" list)");

  RunReport report;
  try {
    report.input = text(root["input"]["path"]);
    report.cloud = text(root["output"]["cloud"]);
    report.maps = text(root["output"]["maps"]);
    report.amd = number(root["amd"]["value"]);
    if (const YAML::Node parameters = root["parameters"]; parameters && parameters.IsMap())
      for (const auto& entry : parameters) {
        const YAML::Node stage = entry.second;
        if (!stage.IsMap() || text(stage["stage"]) != "boundary_selection")
          continue;
        if (stage["wedge_angle_threshold"])
          report.wedge_angle_threshold = number(stage["wedge_angle_threshold"]);
        if (stage["distance_threshold"])
          report.distance_threshold = number(stage["distance_threshold"]);
        break; // the first one, as `--set boundary_selection.key=...` does
      }
    for (const YAML::Node& row : root["cavities"]) {
      ReportedCavity c;
      c.id = row["id"].as<int>();
      c.kind = text(row["kind"]);
      const std::string status = text(row["status"]);
      if (const auto s = cavityStatusFromString(status))
        c.status = *s;
      else {
        c.status = CavityStatus::Skipped;
        c.detail = "status '" + status + "'";
      }
      if (row["detail"])
        c.detail += (c.detail.empty() ? "" : ": ") + text(row["detail"]);
      c.boundary_points = static_cast<std::size_t>(number(row["boundary_points"]));
      c.closed = row["closed"] && row["closed"].as<bool>();
      c.diameter = number(row["diameter"]);
      if (const YAML::Node centroid = row["centroid"]; centroid && centroid.IsSequence() && centroid.size() == 3)
        for (int k = 0; k < 3; ++k)
          c.centroid(k) = number(centroid[k], std::numeric_limits<double>::quiet_NaN());
      if (const YAML::Node degree = row["degree"]; degree && degree.IsSequence() && degree.size() == 2) {
        c.degree_u = degree[0].as<int>();
        c.degree_v = degree[1].as<int>();
      }
      c.rms_residual_amd = number(row["rms_residual_amd"]);
      c.points_added = static_cast<std::size_t>(number(row["points_added"]));
      report.cavities.push_back(c);
    }
  }
  catch (const YAML::Exception& e) {
    throw IoError(path, "unexpected value in the report (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  return report;
}

} // namespace crass
