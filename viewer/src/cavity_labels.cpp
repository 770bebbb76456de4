#include <crass/viewer/cavity_labels.h>

#include <algorithm>
#include <cstdio>

namespace crass {

bool
isLabelled(const ViewerCavity& c, bool has_status, LabelMode mode, const std::vector<int>& selected)
{
  switch (mode) {
  case LabelMode::All: return true;
  case LabelMode::None: return false;
  case LabelMode::Filled: break;
  }
  return !has_status || c.filled() || std::find(selected.begin(), selected.end(), c.report.id) != selected.end();
}

std::vector<int>
labelledCavities(const ViewerData& data, LabelMode mode, const std::vector<int>& selected)
{
  std::vector<int> ids;
  for (const ViewerCavity& c : data.cavities)
    if (isLabelled(c, data.has_status, mode, selected))
      ids.push_back(c.report.id);
  return ids;
}

std::string
cavityStatusText(const ViewerCavity& c, bool has_status)
{
  std::string out;
  if (has_status) {
    out = toString(c.report.status);
    if (c.report.status == CavityStatus::Skipped && !c.report.detail.empty())
      out += ": " + c.report.detail;
  }
  if (!c.kind.empty())
    out += (out.empty() ? "" : ", ") + c.kind;
  return out;
}

std::string
cavityLabel(const ViewerCavity& c, bool has_status)
{
  std::string out = std::to_string(c.report.id);
  if (has_status && !c.filled())
    out += " " + cavityStatusText(c, has_status);
  else if (!c.kind.empty() && c.kind != "hole")
    out += " " + c.kind;
  return out;
}

std::string
describeCavity(const ViewerCavity& c, const ViewerData& data)
{
  std::string out = "cavity " + std::to_string(c.report.id);
  const std::string status = cavityStatusText(c, data.has_status);
  if (!status.empty())
    out += ": " + status;
  const std::size_t points = c.points.empty() ? c.report.boundary_points : c.points.size();
  out += ", " + std::to_string(points) + " boundary points";
  const double diameter = c.report.diameter > 0.0 ? c.report.diameter : 2.0 * c.radius;
  char buffer[96];
  if (data.amd > 0.0)
    std::snprintf(buffer, sizeof buffer, ", diameter %.4g (%.1f amd)", diameter, diameter / data.amd);
  else
    std::snprintf(buffer, sizeof buffer, ", diameter %.4g", diameter);
  out += buffer;
  if (data.has_status && c.filled())
    out += ", " + std::to_string(c.report.points_added) + " points added";
  return out;
}

} // namespace crass
