#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace crass {

/// Strength of a point in the robust boundary test (`RobustBoundarySelection`).
enum class RimStrength : std::uint8_t {
  None = 0,   ///< not a boundary point
  Weak = 1,   ///< passes the weak test and is linked to a strong point (hysteresis)
  Strong = 2, ///< passes the strong test on its own
};

/// The per-point maps of `RobustBoundarySelection`, indexed like the input cloud.
/// Values are NaN (directions zero, strength None) for points that were not queried
/// or are not finite. `LoopExtraction` reads the directions and the spacing; the
/// maps file and the viewer show the rest.
struct RimMaps {
  /// Largest angular gap between the k nearest neighbours in the tangent plane,
  /// radians (alpha_max of the robust test).
  std::vector<float> gap_angle;
  /// Radius of the largest empty circle through the point, centred on the gap's
  /// bisector in the tangent plane, in units of `local_spacing`.
  std::vector<float> empty_circle;
  /// Local spacing h: mean nearest-neighbour distance of the point and its nearest
  /// neighbours, cloud units.
  std::vector<float> local_spacing;
  /// None / weak / strong, as `RimStrength`.
  std::vector<std::uint8_t> strength;
  /// Unit direction into the void (the gap's bisector, in the tangent plane), world
  /// coordinates.
  std::vector<Eigen::Vector3f> void_direction;
  /// Unit normal of the tangent plane used (the point's normal when it has one, else
  /// the PCA normal of its neighbours).
  std::vector<Eigen::Vector3f> surface_normal;

  std::size_t
  size() const
  {
    return local_spacing.size();
  }

  /// Sizes every map for `n` points, all "not computed".
  void
  reset(std::size_t n);
};

} // namespace crass
