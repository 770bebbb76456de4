#pragma once

#include <array>
#include <optional>
#include <string>

namespace crass {

/// What `crass-view` can show. The colouring layers (Cloud, Alpha, Offset, Circle,
/// Spacing, Strength) colour the same points, so at most one of them is visible at a
/// time (showing one hides the others); the rest are overlays drawn over them.
enum class Layer {
  Cloud,    ///< the cloud, lit by its normals
  Alpha,    ///< the wedge-angle map alpha_max, black-red-white, with a scalar bar
  Offset,   ///< the centroid-offset map |p - a|, black-red-white, with a scalar bar
  Circle,   ///< the empty-circle radius in local spacings, black-red-white, scalar bar
  Spacing,  ///< the local spacing h (cloud units), black-red-white, scalar bar
  Strength, ///< the boundary strength: none / weak / strong, with a legend
  Boundary, ///< the boundary points of the selection
  Cavities, ///< each cavity's boundary points in its own colour, its id at its centroid
  Skipped,  ///< cavities that were not filled, in grey, with id and reason
  Patches,  ///< patch points (filled cloud's `cavity` >= 0) in their cavity's colour
  Truth,    ///< the cut-away ground truth (--truth)
  Help,     ///< the on-screen help and the status line
};

inline constexpr std::size_t kLayerCount = 12;

/// A layer's name (for --layer), its key in the interactive viewer and a one-line doc.
struct LayerInfo {
  Layer layer;
  const char* name;
  char key;
  const char* doc;
};

/// Every layer, in the order of the Layer enum.
const std::array<LayerInfo, kLayerCount>&
layerTable();

const LayerInfo&
layerInfo(Layer layer);

/// The layer called `name` (also accepted: "wedge", "alpha_max", "centroid_offset",
/// "empty_circle", "local_spacing", "loops", "patch"), or nothing.
std::optional<Layer>
layerFromName(const std::string& name);

/// The layer toggled by `key`, or nothing.
std::optional<Layer>
layerFromKey(char key);

/// True for the layers that colour the cloud itself (Cloud, Alpha, Offset, Circle,
/// Spacing, Strength).
bool
isColouringLayer(Layer layer);

/// Which layers are visible.
class LayerSet {
public:
  bool
  has(Layer layer) const
  {
    return visible_[static_cast<std::size_t>(layer)];
  }

  /// Shows or hides `layer`; showing a colouring layer hides the other ones.
  void
  set(Layer layer, bool visible);

  void
  toggle(Layer layer)
  {
    set(layer, !has(layer));
  }

  /// The comma-separated names of the visible layers.
  std::string
  describe() const;

private:
  std::array<bool, kLayerCount> visible_{};
};

/// Which cavities get their id label (`--labels`, key `l`). With hundreds of loops on a
/// real scan labels on all of them hide the surface, so by default only the filled
/// cavities (all of them when the statuses are unknown) and the selected ones (the
/// cavity the camera frames, the cavity of the picked point) are labelled; the
/// skipped cavities are still drawn.
enum class LabelMode {
  Filled, ///< filled and selected cavities (the default)
  All,    ///< every cavity whose layer (cavities, skipped) is shown
  None,   ///< no labels
};

/// "filled", "all", "none" and back; nothing for another name.
std::optional<LabelMode>
labelModeFromName(const std::string& name);

const char*
toString(LabelMode mode);

/// The mode after `mode` for the key: filled -> all -> none -> filled.
LabelMode
nextLabelMode(LabelMode mode);

/// The text of the on-screen help: one line per layer with its key, "[x]" when it is
/// visible, then the other keys (labels with the current mode, camera, point size,
/// picking, quit).
std::string
helpText(const LayerSet& visible, LabelMode labels = LabelMode::Filled);

} // namespace crass
