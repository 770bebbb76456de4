#pragma once

#include <crass/viewer/camera.h>
#include <crass/viewer/layers.h>
#include <crass/viewer/scalar_colours.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace crass {

/// A command-line mistake of crass-view (exit status 2); the message is one line.
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// The command line of crass-view.
struct ViewerOptions {
  std::string cloud;
  /// Maps mode: the files `crass fill` wrote.
  std::string maps, report, filled, truth;
  /// Pipeline mode (no --maps): the configuration (empty: the built-in default) and
  /// its --set overrides.
  std::string config;
  std::vector<std::string> sets;
  unsigned threads = 0;
  /// --screenshot OUT.png: render offscreen, write OUT.png, exit.
  std::string screenshot;
  /// --size WxH; 0 when not given (800x600 screenshots, 1024x768 windows).
  int width = 0, height = 0;
  std::optional<CameraChoice> camera;
  /// --layer: the layers shown at start (empty: the default set).
  std::vector<Layer> layers;
  /// --up x|y|z: 0, 1 (default) or 2.
  int up_axis = 1;
  /// --point-size: base point size in pixels (0: from the AMD and the zoom).
  double point_size = 0.0;
  /// --alpha-range MIN:MAX (radians, or "<x>pi"), --offset-range MIN:MAX (cloud
  /// units), --circle-range MIN:MAX (local spacings), --spacing-range MIN:MAX (cloud
  /// units): fixed map ranges instead of the finite minimum and maximum.
  std::optional<ScalarRange> alpha_range, offset_range, circle_range, spacing_range;
  /// --labels filled|all|none: which cavities are labelled at start.
  LabelMode labels = LabelMode::Filled;
  bool help = false;

  bool
  pipelineMode() const
  {
    return maps.empty();
  }
};

/// Parses the arguments after the program name. Throws UsageError for an unknown
/// option, a missing or bad value, no CLOUD or more than one, or options that do not
/// go together (--config with --maps, --report without --maps, --set with --maps).
/// `--layer` takes one name, a comma-separated list, or several names in a row.
ViewerOptions
parseViewerOptions(const std::vector<std::string>& args);

/// The --help text.
std::string
viewerUsage();

} // namespace crass
