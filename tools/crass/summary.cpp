#include "summary.h"

#include <cstdio>

namespace crass::cli {

std::string
describeScan(const ScanSummary& s)
{
  char buffer[256];
  std::string text;
  std::snprintf(buffer, sizeof buffer, "cavities %zu, filled %zu", s.cavities, s.filled);
  text = buffer;
  if (!s.skipped.empty()) {
    text += ", skipped:";
    bool first = true;
    for (const auto& [reason, count] : s.skipped) {
      text += (first ? " " : ", ") + reason + " " + std::to_string(count);
      first = false;
    }
  }
  std::snprintf(buffer, sizeof buffer, "; points added %zu; %.2f s", s.added, s.seconds);
  text += buffer;
  if (s.normals_estimated)
    text += "; normals estimated";
  return text;
}

PipelineConfig
chooseConfig(const std::string& path, const std::vector<std::string>& sets)
{
  if (path.empty())
    return parseConfig(defaultConfigText(), "built-in default", sets);
  return loadConfig(path, sets);
}

} // namespace crass::cli
