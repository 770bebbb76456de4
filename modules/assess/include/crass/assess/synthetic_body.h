#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace crass {

/// A closed, torso-like surface in millimetres, a stand-in for the paper's body scans
/// (Sec. 4.5): hips, waist and chest of elliptic section, shoulders rounding into a
/// neck, a navel-like dent (9 mm deep), low-amplitude muscle-like bumps (abdominal
/// muscles, pectorals, shoulder blades, buttocks, a spine groove, a 0.6 mm ripple),
/// closed by domes at the bottom and on top of the neck. z is up, +y is the front.
///
/// The surface is parametric: t in [0, 1] runs along a meridian from the bottom pole
/// (t = 0) to the top of the neck (t = 1), v in [0, 2 pi) around it (v = pi/2 faces
/// front). It is C1 everywhere, so its normal is continuous; normals are computed from
/// the exact partial derivatives (central differences at 1e-6 in parameter space, far
/// below float precision).
///
/// \code
/// crass::BodySurface body;
/// Eigen::Vector3d navel = body.pointAt(crass::BodySurface::kNavelHeight, 0.5 * EIGEN_PI);
/// \endcode
class BodySurface {
public:
  /// Height of the navel's centre (mm); it lies at v = pi/2.
  static constexpr double kNavelHeight = 300.0;
  /// Heights spanned: bottom pole at 0, top of the neck at 750.
  static constexpr double kHeight = 750.0;

  /// The surface point at (t, v).
  Eigen::Vector3d
  point(double t, double v) const;

  /// Partial derivatives with respect to t and v (columns 0 and 1).
  Eigen::Matrix<double, 3, 2>
  jacobian(double t, double v) const;

  /// The outward unit normal at (t, v).
  Eigen::Vector3d
  normal(double t, double v) const;

  /// The point of the torso wall (between the bottom dome and the shoulders, heights
  /// 70-560 mm) at height `z` and angle `v`, dent and bumps included.
  Eigen::Vector3d
  pointAt(double z, double v) const;

  /// Named places for placing cavities: navel, abdomen, chest, back, side, hip, neck
  /// (name, point) in that order.
  std::vector<std::pair<std::string, Eigen::Vector3d>>
  landmarks() const;
};

/// How `makeBody` samples the surface.
struct BodyParameters {
  /// Points wanted; the result has this many unless dart throwing runs out of room.
  /// 1M points give an AMD of about 0.74 mm (the surface is about 0.5 m^2).
  std::size_t points = 1000000;
  /// Seed of the dart throwing; the same seed gives the same cloud.
  std::uint64_t seed = 1;
  /// Repulsion steps after the dart throwing, which turn the blue-noise sample into a
  /// locally near-hexagonal one like a structured-light scan (0 leaves it as thrown).
  int relaxation_iterations = 16;
  /// Threads for the relaxation (0: every core); the output does not depend on it.
  unsigned threads = 0;
};

/// Near-uniform points on `BodySurface` with exact outward normals: area-weighted dart
/// throwing (no two points closer than 0.7 x the target spacing) followed by tangential
/// repulsion (a soft kernel over 2.5 spacings), each point staying exactly on the
/// surface (it moves in (t, v)). Nearest-neighbour distances then vary by about 4 %
/// (std / mean), and `crass fill` finds no closed cavity in the complete body.
/// Deterministic for a seed.
pcl::PointCloud<pcl::PointNormal>
makeBody(const BodyParameters& parameters = BodyParameters());

} // namespace crass
