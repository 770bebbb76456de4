#include <crass/viewer/layers.h>

namespace crass {

const std::array<LayerInfo, kLayerCount>&
layerTable()
{
  static const std::array<LayerInfo, kLayerCount> table{{
      {Layer::Cloud, "cloud", 'n', "cloud shaded by its normals"},
      {Layer::Alpha, "alpha", 'a', "wedge angle alpha_max (black-red-white)"},
      {Layer::Offset, "offset", 'o', "centroid offset |p - a| (black-red-white)"},
      {Layer::Circle, "circle", 'i', "empty-circle radius in local spacings (black-red-white)"},
      {Layer::Spacing, "spacing", 'd', "local spacing h (black-red-white)"},
      {Layer::Strength, "strength", 'g', "boundary strength: none / weak / strong"},
      {Layer::Boundary, "boundary", 'b', "boundary points"},
      {Layer::Cavities, "cavities", 'c', "cavity loops and ids"},
      {Layer::Skipped, "skipped", 's', "skipped cavities (grey) and reasons"},
      {Layer::Patches, "patches", 'p', "patch points"},
      {Layer::Truth, "truth", 't', "cut-away truth"},
      {Layer::Help, "help", 'h', "key help and status line"},
  }};
  return table;
}

const LayerInfo&
layerInfo(Layer layer)
{
  return layerTable()[static_cast<std::size_t>(layer)];
}

std::optional<Layer>
layerFromName(const std::string& name)
{
  for (const LayerInfo& info : layerTable())
    if (name == info.name)
      return info.layer;
  if (name == "wedge" || name == "alpha_max")
    return Layer::Alpha;
  if (name == "centroid_offset")
    return Layer::Offset;
  if (name == "empty_circle")
    return Layer::Circle;
  if (name == "local_spacing")
    return Layer::Spacing;
  if (name == "loops")
    return Layer::Cavities;
  if (name == "patch")
    return Layer::Patches;
  return std::nullopt;
}

std::optional<Layer>
layerFromKey(char key)
{
  for (const LayerInfo& info : layerTable())
    if (key == info.key)
      return info.layer;
  return std::nullopt;
}

bool
isColouringLayer(Layer layer)
{
  switch (layer) {
  case Layer::Cloud:
  case Layer::Alpha:
  case Layer::Offset:
  case Layer::Circle:
  case Layer::Spacing:
  case Layer::Strength: return true;
  default: return false;
  }
}

void
LayerSet::set(Layer layer, bool visible)
{
  if (visible && isColouringLayer(layer))
    for (const LayerInfo& other : layerTable())
      if (isColouringLayer(other.layer))
        visible_[static_cast<std::size_t>(other.layer)] = false;
  visible_[static_cast<std::size_t>(layer)] = visible;
}

std::string
LayerSet::describe() const
{
  std::string out;
  for (const LayerInfo& info : layerTable())
    if (has(info.layer))
      out += (out.empty() ? "" : ",") + std::string(info.name);
  return out;
}

std::optional<LabelMode>
labelModeFromName(const std::string& name)
{
  for (LabelMode mode : {LabelMode::Filled, LabelMode::All, LabelMode::None})
    if (name == toString(mode))
      return mode;
  return std::nullopt;
}

const char*
toString(LabelMode mode)
{
  switch (mode) {
  case LabelMode::Filled: return "filled";
  case LabelMode::All: return "all";
  case LabelMode::None: return "none";
  }
  return "filled";
}

LabelMode
nextLabelMode(LabelMode mode)
{
  switch (mode) {
  case LabelMode::Filled: return LabelMode::All;
  case LabelMode::All: return LabelMode::None;
  case LabelMode::None: return LabelMode::Filled;
  }
  return LabelMode::Filled;
}

std::string
helpText(const LayerSet& visible, LabelMode labels)
{
  std::string out = "crass-view\n";
  for (const LayerInfo& info : layerTable()) {
    out += visible.has(info.layer) ? "[x] " : "[ ] ";
    out += info.key;
    out += std::string("  ") + info.doc + "\n";
  }
  out += std::string("l  labels: ") + toString(labels) +
         " (cycles filled+selected / all / none)\n"
         "v  next view (front right back left top bottom)\n"
         "[ and ]  previous / next cavity    r  reset view\n"
         "+ -  point size\n"
         "shift+click  pick a point    q  quit";
  return out;
}

} // namespace crass
