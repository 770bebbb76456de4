#pragma once

#include <array>
#include <optional>
#include <string>

namespace crass {

/// What `crass-view` can show. Cloud, Alpha and Offset colour the same points, so at
/// most one of them is visible at a time (showing one hides the other two); the rest
/// are overlays drawn over them.
enum class Layer {
  Cloud,    ///< the cloud, lit by its normals
  Alpha,    ///< the wedge-angle map alpha_max, black-red-white, with a scalar bar
  Offset,   ///< the centroid-offset map |p - a|, black-red-white, with a scalar bar
  Boundary, ///< the boundary points of the selection
  Cavities, ///< each cavity's boundary points in its own colour, its id at its centroid
  Skipped,  ///< cavities that were not filled, in grey, with id and reason
  Patches, ///< patch points (filled cloud's `cavity` >= 0) in their cavity's colour
  Truth,   ///< the cut-away ground truth (--truth)
  Help,    ///< the on-screen help and the status line
};

inline constexpr std::size_t kLayerCount = 9;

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
/// "loops", "patch"), or nothing.
std::optional<Layer>
layerFromName(const std::string& name);

/// The layer toggled by `key`, or nothing.
std::optional<Layer>
layerFromKey(char key);

/// True for Cloud, Alpha and Offset (the three that colour the cloud itself).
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

  /// Shows or hides `layer`; showing a colouring layer hides the other two.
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

/// The text of the on-screen help: one line per layer with its key, "[x]" when it is
/// visible, then the other keys (camera, point size, picking, quit).
std::string
helpText(const LayerSet& visible);

} // namespace crass
