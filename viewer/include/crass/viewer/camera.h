#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace crass {

/// The standard views of `--camera`. With up axis U (default y; `--up`) the front axis
/// F is the axis after U (y -> +z, z -> +x, x -> +y) and R = U x F is the screen's
/// right in the front view (+x for the default): `front` looks from +F, `back` from
/// -F, `right` from +R, `left` from -R, all with U up; `top` looks down from +U with
/// the front at the bottom of the image; `bottom` looks up from -U (along +U) with the
/// front at the top of the image, so +R stays on the right as in the front view (the
/// image is the top view turned upside down and mirrored). `cavity` frames one cavity
/// from outside, along the mean normal of its boundary points.
enum class CameraPreset { Front, Back, Left, Right, Top, Bottom, Cavity };

/// A parsed `--camera` value.
struct CameraChoice {
  CameraPreset preset = CameraPreset::Front;
  /// The cavity id of `cavity:ID`.
  int cavity = -1;
};

/// Parses "front", "back", "left", "right", "top", "bottom" or "cavity:ID" (ID >= 0).
/// Throws std::invalid_argument with a one-line message otherwise.
CameraChoice
parseCamera(const std::string& text);

/// The name of a preset ("front", ..., "cavity").
const char*
toString(CameraPreset preset);

/// Where the camera is and where it looks.
struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d focal_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d view_up = Eigen::Vector3d::UnitY();
};

/// The pose of a standard view (not Cavity) of a scene with these bounds: looking at
/// the box centre from the preset's side, far enough that the box's bounding sphere
/// fits the vertical view angle (degrees) with a 5 % margin. `up_axis` is 0, 1 or 2.
CameraPose
presetPose(CameraPreset preset, const Eigen::AlignedBox3d& bounds, int up_axis, double view_angle_deg);

/// The pose that frames a cavity of this centre, outward normal and radius (half its
/// diameter): on the normal's side, the cavity spanning about 40 % of the image height
/// so its surroundings show; the up direction is the scene's up axis projected onto the
/// view plane (another axis when the normal is along it).
CameraPose
cavityPose(
    const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double radius, int up_axis, double view_angle_deg);

} // namespace crass
