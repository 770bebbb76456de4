#include "crass_quality_pictures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace crass::quality {

std::string
shellQuote(const std::string& s)
{
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

Picture
drawHardest(const std::string& name,
            const std::string& cut_path,
            const std::string& truth_path,
            const std::string& work,
            const Assessment& a,
            const std::vector<int>& ids,
            const MatchResult& match,
            const std::vector<Cavity>& loops,
            const PictureTools& tools,
            bool draw)
{
  Picture picture;
  const CavityAssessment* worst = nullptr;
  int loop_id = -1;
  for (const CavityAssessment& c : a.cavities) {
    const auto at = std::find(ids.begin(), ids.end(), c.id);
    if (c.new_points == 0 || !std::isfinite(c.shape_error.mean) || at == ids.end())
      continue;
    const std::vector<int>& on = match.loops_of[static_cast<std::size_t>(at - ids.begin())];
    if (on.empty() || (worst && !(c.shape_error.mean > worst->shape_error.mean)))
      continue;
    worst = &c;
    loop_id = loops[static_cast<std::size_t>(on.front())].id;
  }
  if (!worst) {
    picture.caption = "no filled cut cavity to draw";
    return picture;
  }
  char caption[256];
  std::snprintf(caption, sizeof caption,
                "cut cavity %d (%s, %zu points removed), filled as loop %d: coverage %.1f %%, shape error mean %.3f "
                "AMD (p95 %.3f), %.1f %% of its %zu new points more than 1 AMD off the surface",
                worst->id, worst->shape.c_str(), worst->removed, loop_id, 100.0 * worst->coverage,
                worst->shape_error.mean, worst->shape_error.p95, 100.0 * worst->off_surface_share, worst->new_points);
  picture.caption = caption;
  if (!draw) {
    picture.caption += " (a third-party scan: not drawn here, `--pictures` draws generated scans only)";
    return picture;
  }
  const std::string stem = work + "/" + name;
  const std::string fill = shellQuote(tools.crass) + " fill " + shellQuote(cut_path) + " -o " +
                           shellQuote(stem + "_filled.ply") + " --report " + shellQuote(stem + "_report.json") +
                           " --set " + shellQuote("outputs.maps=" + stem + "_maps.ply") + " --threads " +
                           std::to_string(tools.threads) + " --quiet >/dev/null 2>&1";
  const std::string png = name + "_hardest.png";
  const std::string view = std::string(std::getenv("DISPLAY") ? "" : "xvfb-run -a ") + shellQuote(tools.viewer) + " " +
                           shellQuote(cut_path) + " --maps " + shellQuote(stem + "_maps.ply") + " --report " +
                           shellQuote(stem + "_report.json") + " --filled " + shellQuote(stem + "_filled.ply") +
                           " --truth " + shellQuote(truth_path) + " --camera cavity:" + std::to_string(loop_id) +
                           " --screenshot " + shellQuote((std::filesystem::path(tools.directory) / png).string()) +
                           " --size 640x480 --layer cloud --layer truth --layer patches --labels none >/dev/null 2>&1";
  if (std::system(fill.c_str()) != 0 || std::system(view.c_str()) != 0) {
    picture.caption += " (not drawn: `crass fill` or `" + tools.viewer + "` failed)";
    return picture;
  }
  picture.file = png;
  return picture;
}

} // namespace crass::quality
