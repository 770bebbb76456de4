#include "report.h"

#include <crass/filters/cavity.h>

#include <cmath>

namespace crass::detail {

Json
buildReport(const ReportInput& in)
{
  const RunState& state = *in.state;
  const ScanSummary& s = *in.summary;
  Json report = Json::object();
  report.set("crass_version", Json::string(CRASS_VERSION_STRING));
  report.set("config", Json::string(in.config->file));

  Json input = Json::object();
  input.set("path", Json::string(s.input));
  input.set("format", Json::string(in.format));
  input.set("points", Json::number(double(s.input_points)));
  input.set("non_finite_dropped", Json::number(double(s.non_finite)));
  input.set("normals", Json::string(in.normals_source));
  report.set("input", input);

  Json amd = Json::object();
  amd.set("value", Json::number(s.amd));
  amd.set("source", Json::string(in.config->amd.value ? "config" : "estimated"));
  amd.set("sample_size", Json::number(double(in.config->amd.sample_size)));
  amd.set("seed", Json::number(double(in.config->amd.seed)));
  report.set("amd", amd);

  report.set("parameters", resolvedParameters(*in.config, s.amd));
  Json overrides = Json::array();
  for (const CavityOverride& o : in.config->cavities)
    overrides.push(Json::string(o.where));
  report.set("cavity_overrides", overrides);

  Json timings = Json::object();
  double total = 0.0;
  for (const auto& [stage, seconds] : state.timings) {
    timings.set(stage, Json::number(seconds));
    total += seconds;
  }
  timings.set("total", Json::number(total));
  report.set("timings_s", timings);

  Json output = Json::object();
  output.set("cloud", Json::string(s.cloud_path));
  output.set("points", Json::number(double(s.output_points)));
  output.set("points_added", Json::number(double(s.added)));
  if (!s.maps_path.empty())
    output.set("maps", Json::string(s.maps_path));
  report.set("output", output);

  Json summary = Json::object();
  summary.set("cavities", Json::number(double(s.cavities)));
  summary.set("filled", Json::number(double(s.filled)));
  Json skipped = Json::object();
  for (const auto& [reason, count] : s.skipped)
    skipped.set(reason, Json::number(double(count)));
  summary.set("skipped", skipped);
  report.set("summary", summary);

  Json cavities = Json::array();
  for (const CavityReport& c : state.cavity_reports) {
    Json row = Json::object();
    row.set("id", Json::number(c.id));
    row.set("status", Json::string(toString(c.status)));
    if (!c.detail.empty())
      row.set("detail", Json::string(c.detail));
    row.set("kind", Json::string(toString(c.kind)));
    if (!c.kind_reason.empty())
      row.set("kind_reason", Json::string(c.kind_reason));
    row.set("boundary_points", Json::number(double(c.boundary_points)));
    row.set("closed", Json::boolean(c.closed));
    row.set("diameter", Json::number(c.diameter));
    row.set("diameter_amd", Json::number(s.amd > 0 ? c.diameter / s.amd : 0.0));
    row.set("centroid", Json::numbers(c.centroid));
    Json degree = Json::array();
    degree.push(Json::number(c.degree_u));
    degree.push(Json::number(c.degree_v));
    row.set("degree", degree);
    row.set("rms_residual_amd", Json::number(c.rms_residual_amd));
    if (c.degree_chosen && std::isfinite(c.held_out_residual_amd))
      row.set("held_out_residual_amd", Json::number(c.held_out_residual_amd));
    if (c.fit_points > 0) {
      row.set("smoothing", Json::number(c.smoothing));
      row.set("fit_points", Json::number(double(c.fit_points)));
      row.set("downweighted_points", Json::number(double(c.downweighted_points)));
    }
    if (std::isfinite(c.rim_normal_jump_deg))
      row.set("rim_normal_jump_deg", Json::number(c.rim_normal_jump_deg));
    row.set("points_added", Json::number(double(c.points_added)));
    cavities.push(row);
  }
  report.set("cavities", cavities);

  Json notes = Json::array();
  for (const std::string& n : state.notes)
    notes.push(Json::string(n));
  report.set("notes", notes);
  return report;
}

} // namespace crass::detail
