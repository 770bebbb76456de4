#include <crass/viewer/camera.h>

#include <cmath>
#include <stdexcept>

namespace crass {

CameraChoice
parseCamera(const std::string& text)
{
  static const std::pair<const char*, CameraPreset> names[] = {
      {"front", CameraPreset::Front}, {"back", CameraPreset::Back}, {"left", CameraPreset::Left},
      {"right", CameraPreset::Right}, {"top", CameraPreset::Top},   {"bottom", CameraPreset::Bottom}};
  for (const auto& [name, preset] : names)
    if (text == name)
      return {preset, -1};
  const std::string prefix = "cavity:";
  if (text.compare(0, prefix.size(), prefix) == 0) {
    const std::string id = text.substr(prefix.size());
    std::size_t used = 0;
    long value = -1;
    try {
      value = std::stol(id, &used);
    }
    catch (const std::exception&) {
      used = 0;
    }
    if (!id.empty() && used == id.size() && value >= 0 && value <= 1000000000)
      return {CameraPreset::Cavity, static_cast<int>(value)};
  }
  throw std::invalid_argument("bad camera '" + text + "': expected front, back, left, right, top, bottom or cavity:ID");
}

const char*
toString(CameraPreset preset)
{
  switch (preset) {
  case CameraPreset::Front: return "front";
  case CameraPreset::Back: return "back";
  case CameraPreset::Left: return "left";
  case CameraPreset::Right: return "right";
  case CameraPreset::Top: return "top";
  case CameraPreset::Bottom: return "bottom";
  case CameraPreset::Cavity: return "cavity";
  }
  return "front";
}

namespace {

double
distanceFor(double radius, double view_angle_deg)
{
  const double half = 0.5 * view_angle_deg * EIGEN_PI / 180.0;
  return radius / std::sin(half);
}

} // namespace

CameraPose
presetPose(CameraPreset preset, const Eigen::AlignedBox3d& bounds, int up_axis, double view_angle_deg)
{
  const Eigen::Vector3d up = Eigen::Vector3d::Unit(up_axis);
  const Eigen::Vector3d front = Eigen::Vector3d::Unit((up_axis + 1) % 3);
  const Eigen::Vector3d right = up.cross(front);
  const Eigen::Vector3d centre = bounds.isEmpty() ? Eigen::Vector3d(Eigen::Vector3d::Zero())
                                                  : Eigen::Vector3d(bounds.center());
  double radius = bounds.isEmpty() ? 1.0 : 0.5 * bounds.diagonal().norm();
  if (!(radius > 0.0))
    radius = 1.0;
  const double distance = 1.05 * distanceFor(radius, view_angle_deg);

  Eigen::Vector3d side = front, view_up = up;
  switch (preset) {
  case CameraPreset::Back: side = -front; break;
  case CameraPreset::Right: side = right; break;
  case CameraPreset::Left: side = -right; break;
  case CameraPreset::Top:
    side = up;
    view_up = -front;
    break;
  case CameraPreset::Bottom:
    side = -up;
    view_up = front;
    break;
  default: break;
  }
  CameraPose pose;
  pose.focal_point = centre;
  pose.position = centre + distance * side;
  pose.view_up = view_up;
  return pose;
}

CameraPose
cavityPose(
    const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double radius, int up_axis, double view_angle_deg)
{
  Eigen::Vector3d n = Eigen::Vector3d::Unit((up_axis + 1) % 3);
  if (normal.allFinite() && normal.norm() > 1e-12)
    n = normal.normalized();
  if (!(radius > 0.0) || !std::isfinite(radius))
    radius = 1.0;
  // The cavity's diameter is 40 % of the image height: the half height is 2.5 radii.
  const double half = 0.5 * view_angle_deg * EIGEN_PI / 180.0;
  const double distance = 2.5 * radius / std::tan(half);
  Eigen::Vector3d up = Eigen::Vector3d::Unit(up_axis);
  for (int k = 0; k < 3 && std::abs(up.dot(n)) > 0.95; ++k)
    up = Eigen::Vector3d::Unit((up_axis + 1 + k) % 3);
  up = (up - up.dot(n) * n).normalized();
  CameraPose pose;
  pose.focal_point = centre;
  pose.position = centre + distance * n;
  pose.view_up = up;
  return pose;
}

} // namespace crass
