#pragma once

namespace crass {

/// A length that is either a multiple of the cloud's average minimum distance (AMD)
/// or an absolute value in cloud units.
///
/// Every length parameter of crass is a `Length`, so one configuration works for scans
/// in millimetres and in metres. A filter resolves it against the AMD of its input:
/// \code
/// crass::Length r = crass::Length::amd(1.5);
/// double radius = r.resolve(cloud_amd);   // 1.5 * AMD in cloud units
/// \endcode
struct Length {
  enum class Unit { Amd, Cloud };

  double value = 0.0;
  Unit unit = Unit::Amd;

  static constexpr Length
  amd(double multiple)
  {
    return {multiple, Unit::Amd};
  }

  static constexpr Length
  cloud(double absolute)
  {
    return {absolute, Unit::Cloud};
  }

  /// The length in cloud units for a cloud whose AMD is `amd`.
  constexpr double
  resolve(double amd) const
  {
    return unit == Unit::Amd ? value * amd : value;
  }

  constexpr bool
  isAmd() const
  {
    return unit == Unit::Amd;
  }
};

} // namespace crass
