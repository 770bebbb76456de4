#include <crass/viewer/viewer_options.h>

#include <cmath>
#include <cstdlib>

namespace crass {

namespace {

double
parseNumber(const std::string& text, const std::string& option, bool allow_pi)
{
  std::string body = text;
  double scale = 1.0;
  if (allow_pi && body.size() > 2 && body.compare(body.size() - 2, 2, "pi") == 0) {
    body = body.substr(0, body.size() - 2);
    while (!body.empty() && body.back() == ' ')
      body.pop_back();
    scale = EIGEN_PI;
  }
  char* end = nullptr;
  const double value = std::strtod(body.c_str(), &end);
  if (body.empty() || end == body.c_str() || *end != '\0' || !std::isfinite(value))
    throw UsageError(option + ": '" + text + "' is not a number");
  return value * scale;
}

ScalarRange
parseRange(const std::string& text, const std::string& option, bool allow_pi)
{
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos)
    throw UsageError(option + ": expected MIN:MAX, got '" + text + "'");
  ScalarRange r{parseNumber(text.substr(0, colon), option, allow_pi),
                parseNumber(text.substr(colon + 1), option, allow_pi)};
  if (!(r.min < r.max))
    throw UsageError(option + ": MIN must be below MAX in '" + text + "'");
  return r;
}

void
addLayers(const std::string& list, std::vector<Layer>& layers)
{
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    const auto layer = layerFromName(name);
    if (!layer) {
      std::string names;
      for (const LayerInfo& info : layerTable())
        names += std::string(names.empty() ? "" : ", ") + info.name;
      throw UsageError("--layer: unknown layer '" + name + "' (layers: " + names + ")");
    }
    layers.push_back(*layer);
    start = comma + 1;
  }
}

bool
isLayerList(const std::string& text)
{
  if (text.empty() || text[0] == '-')
    return false;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    if (!layerFromName(text.substr(start, comma - start)))
      return false;
    start = comma + 1;
  }
  return true;
}

} // namespace

ViewerOptions
parseViewerOptions(const std::vector<std::string>& args)
{
  ViewerOptions o;
  std::vector<std::string> positional;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    if (arg == "-h" || arg == "--help") {
      o.help = true;
      return o;
    }
    if (arg.size() < 2 || arg[0] != '-') {
      positional.push_back(arg);
      continue;
    }
    if (k + 1 >= args.size())
      throw UsageError("missing value after " + arg);
    const std::string& value = args[++k];
    if (arg == "--maps")
      o.maps = value;
    else if (arg == "--report")
      o.report = value;
    else if (arg == "--filled")
      o.filled = value;
    else if (arg == "--truth")
      o.truth = value;
    else if (arg == "--config" || arg == "-c")
      o.config = value;
    else if (arg == "--set")
      o.sets.push_back(value);
    else if (arg == "--threads") {
      const double t = parseNumber(value, arg, false);
      if (t < 0 || t != std::floor(t) || t > 4096)
        throw UsageError("--threads: expected a whole number >= 0, got '" + value + "'");
      o.threads = static_cast<unsigned>(t);
    }
    else if (arg == "--screenshot")
      o.screenshot = value;
    else if (arg == "--size") {
      const std::size_t x = value.find('x');
      char* end = nullptr;
      const long w = x == std::string::npos ? 0 : std::strtol(value.substr(0, x).c_str(), &end, 10);
      const bool w_ok = x != std::string::npos && end && *end == '\0' && x > 0;
      const long h = w_ok ? std::strtol(value.substr(x + 1).c_str(), &end, 10) : 0;
      if (!w_ok || !end || *end != '\0' || x + 1 >= value.size() || w < 16 || h < 16 || w > 16384 || h > 16384)
        throw UsageError("--size: expected WxH with 16 <= W, H <= 16384, got '" + value + "'");
      o.width = static_cast<int>(w);
      o.height = static_cast<int>(h);
    }
    else if (arg == "--camera") {
      try {
        o.camera = parseCamera(value);
      }
      catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--camera: ") + e.what());
      }
    }
    else if (arg == "--layer") {
      addLayers(value, o.layers);
      while (k + 1 < args.size() && isLayerList(args[k + 1]))
        addLayers(args[++k], o.layers);
    }
    else if (arg == "--up") {
      if (value != "x" && value != "y" && value != "z")
        throw UsageError("--up: expected x, y or z, got '" + value + "'");
      o.up_axis = value[0] - 'x';
    }
    else if (arg == "--point-size") {
      o.point_size = parseNumber(value, arg, false);
      if (!(o.point_size >= 1.0 && o.point_size <= 64.0))
        throw UsageError("--point-size: expected 1-64 pixels, got '" + value + "'");
    }
    else if (arg == "--alpha-range")
      o.alpha_range = parseRange(value, arg, true);
    else if (arg == "--offset-range")
      o.offset_range = parseRange(value, arg, false);
    else if (arg == "--circle-range")
      o.circle_range = parseRange(value, arg, false);
    else if (arg == "--spacing-range")
      o.spacing_range = parseRange(value, arg, false);
    else if (arg == "--labels") {
      const auto mode = labelModeFromName(value);
      if (!mode)
        throw UsageError("--labels: expected filled, all or none, got '" + value + "'");
      o.labels = *mode;
    }
    else
      throw UsageError("unknown option " + arg + " (crass-view --help lists them)");
  }
  if (positional.empty())
    throw UsageError("no CLOUD given");
  if (positional.size() > 1)
    throw UsageError("one CLOUD only, got '" + positional[0] + "' and '" + positional[1] + "'");
  o.cloud = positional[0];
  if (!o.maps.empty() && !o.config.empty())
    throw UsageError("--config runs the pipeline and --maps reads what crass fill "
                     "wrote: give one of them");
  if (!o.report.empty() && o.maps.empty())
    throw UsageError("--report needs --maps (without --maps the viewer runs the pipeline itself)");
  if (!o.sets.empty() && !o.maps.empty())
    throw UsageError("--set changes the configuration of the pipeline mode; it does "
                     "not go with --maps");
  return o;
}

std::string
viewerUsage()
{
  std::string layers;
  for (const LayerInfo& info : layerTable())
    layers += std::string("  ") + info.key + "  " + info.name + std::string(10 - std::string(info.name).size(), ' ') +
              info.doc + "\n";
  return R"(usage: crass-view CLOUD [--maps MAPS.ply [--report REPORT.json]]
         [--filled FILLED.ply] [--truth TRUTH.ply]
         [--config CONFIG.yaml] [--set stage.key=value ...] [--threads N]
         [--screenshot OUT.png] [--size WxH] [--layer NAME ...]
         [--camera front|back|left|right|top|bottom|cavity:ID] [--up x|y|z]
         [--point-size PX] [--alpha-range MIN:MAX] [--offset-range MIN:MAX]
         [--circle-range MIN:MAX] [--spacing-range MIN:MAX] [--labels filled|all|none]
Shows where crass finds boundaries and why: the wedge-angle map alpha_max, the
centroid offset, the empty-circle radius, the local spacing and the boundary
strength (maps that have them), boundary points, cavities with their gate status
and kind, patch points. Labels go on the filled cavities and the selected one
(framed or picked) unless --labels says otherwise.
With --maps it reads the maps (and report) that
`crass fill --set outputs.maps=FILE` wrote; otherwise it runs the pipeline of
--config (default: the built-in one) on CLOUD, writing nothing, with the whole
alpha_max map. --screenshot renders offscreen, writes the PNG and exits (an X
display is still needed: without one, run under `xvfb-run -a`).
Layers (--layer NAME, or the key in the window):
)" + layers +
         R"(Keys: l labels (filled / all / none), v next view, [ ] previous / next
cavity, r reset the view, + - point size, shift+click prints the point under the
cursor (index, position, the maps, cavity), q quits.
Exit status: 0 ok, 1 bad input or no display, 2 usage or configuration error.
)";
}

} // namespace crass
