#pragma once

#include <crass/assess/x_display.h> // displayAvailable
#include <crass/viewer/camera.h>
#include <crass/viewer/layers.h>
#include <crass/viewer/point_picking.h>
#include <crass/viewer/scalar_colours.h>
#include <crass/viewer/viewer_data.h>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace crass {

/// How a ViewerScene renders.
struct SceneOptions {
  /// Image / window size in pixels.
  int width = 800;
  int height = 600;
  /// The scene's up axis (0 x, 1 y, 2 z) for the camera presets.
  int up_axis = 1;
  /// Base point size in pixels; 0 sizes the points from the AMD and the zoom so the
  /// surface looks closed.
  double point_size = 0.0;
  /// Fixed ranges of the scalar maps alpha_max, centroid offset, empty circle and
  /// local spacing (default: their finite minimum and maximum).
  std::optional<ScalarRange> alpha_range, offset_range, circle_range, spacing_range;
  /// Which cavities are labelled at start (key `l` cycles).
  LabelMode labels = LabelMode::Filled;
  /// Render into an offscreen buffer (screenshots, tests); else `interact` opens a
  /// window.
  bool offscreen = true;
};

/// The VTK scene of crass-view: one actor per layer, the scalar bars and the strength
/// legend, the cavity labels (only those of LabelMode), the help and status texts,
/// the camera presets, picking and screenshots.
/// `data` must outlive the scene; data whose maps or cavities do not fit its cloud
/// throw std::invalid_argument. Call `displayAvailable` before making one.
///
/// \code
/// crass::ViewerScene scene(data, options);            // offscreen by default
/// scene.setLayers(crass::ViewerScene::defaultLayers(data, false));
/// scene.setCamera(crass::parseCamera("cavity:3"));
/// scene.writeScreenshot("cavity3.png");
/// \endcode
class ViewerScene {
public:
  ViewerScene(const ViewerData& data, const SceneOptions& options);
  ~ViewerScene();
  ViewerScene(const ViewerScene&) = delete;
  ViewerScene&
  operator=(const ViewerScene&) = delete;

  /// The layers shown when none are asked for: the wedge-angle map (the cloud when
  /// there are no finite alpha_max values), cavities, skipped cavities, patches and
  /// truth when there are any, and the help in a window.
  static LayerSet
  defaultLayers(const ViewerData& data, bool interactive);

  const LayerSet&
  layers() const;

  void
  setLayers(const LayerSet& layers);

  /// Acts on a key of the window (VTK key symbol, e.g. "a", "bracketright", "plus"):
  /// toggles a layer, cycles the label mode, changes the view or the point size.
  /// False for other keys.
  bool
  handleKey(const std::string& key_sym);

  /// Sets a preset view, or frames a cavity. Throws std::invalid_argument naming the
  /// known ids when there is no such cavity.
  void
  setCamera(const CameraChoice& choice);

  /// The current camera.
  CameraPose
  camera() const;

  /// The ranges the maps are drawn over.
  const ScalarRange&
  alphaRange() const;
  const ScalarRange&
  offsetRange() const;
  /// The range of a scalar map layer (Alpha, Offset, Circle, Spacing); not valid for
  /// the other layers.
  const ScalarRange&
  mapRange(Layer layer) const;

  LabelMode
  labelMode() const;
  void
  setLabelMode(LabelMode mode);

  /// The ids of the cavities whose labels are shown now (their layer is visible and
  /// the label mode picks them), by increasing id.
  std::vector<int>
  labelledCavities() const;

  /// Renders once (offscreen scenes: into their buffer).
  void
  render();

  /// Renders and writes a PNG of the window atomically (a temporary file renamed
  /// onto `path`). Throws IoError naming the file.
  void
  writeScreenshot(const std::string& path);

  /// The point under display pixel (x, y) (origin bottom left) of the last render: the
  /// depth buffer gives the surface location, the nearest cloud point (or patch point,
  /// when patches are shown) is the pick. Not found over the background.
  PickResult
  pick(int x, int y);

  /// Display coordinates (pixels from the bottom left) and depth (0-1) of a world point
  /// for the current camera.
  Eigen::Vector3d
  worldToDisplay(const Eigen::Vector3d& world) const;

  /// Opens the window and runs the interaction until the user quits (not for
  /// offscreen scenes).
  void
  interact();

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

} // namespace crass
