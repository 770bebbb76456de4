#include <crass/assess/assessment.h>

#include <cstdio>

namespace crass {

std::string
formatAssessmentTable(const Assessment& a)
{
  std::string out;
  char line[400];
  std::snprintf(line, sizeof line, "%-8s %-7s %8s %8s %7s %7s %6s %6s %6s %6s |%7s %7s %7s %7s |%7s %7s %7s %7s\n",
                "cavity", "shape", "removed", "new", "cover%", "density", "spill", "off%", "rim", "moved", "min", "max",
                "mean", "median", "min", "max", "mean", "median");
  std::string header = line;
  std::snprintf(line, sizeof line, "%-78s | %-30s | %s\n", "", "relative error, paper Sec. 4.1 (AMD)",
                "shape error (AMD)");
  out += line;
  out += header;
  const auto row = [&](const CavityAssessment& c, const std::string& name) {
    std::snprintf(line, sizeof line,
                  "%-8s %-7s %8zu %8zu %7.1f %7.3f %6zu %6.1f %6zu %6zu |%7.3f %7.3f %7.3f %7.3f |%7.3f %7.3f "
                  "%7.3f %7.3f\n",
                  name.c_str(), c.shape.c_str(), c.removed, c.new_points, 100.0 * c.coverage, c.density_ratio, c.spill,
                  100.0 * c.off_surface_share, c.past_rim, c.originals_changed, c.paper_error.min, c.paper_error.max,
                  c.paper_error.mean, c.paper_error.median, c.shape_error.min, c.shape_error.max, c.shape_error.mean,
                  c.shape_error.median);
    out += line;
  };
  for (const CavityAssessment& c : a.cavities)
    row(c, std::to_string(c.id));
  row(a.overall, "all");
  return out;
}

} // namespace crass
