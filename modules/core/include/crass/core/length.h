#pragma once

#include <optional>
#include <string>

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

/// Splits a written quantity into its finite number and the unit after it, written with
/// or without a space ("1.5 amd", "1.5amd", "90 deg", "2": unit empty). False when the
/// text does not start with a finite number or more than one word follows it.
bool
splitQuantity(const std::string& text, double& number, std::string& unit);

/// The length of `number` in `unit`: "" is cloud units, "amd" or "AMD" a multiple of
/// the AMD; nullopt for any other unit.
std::optional<Length>
lengthFromUnit(double number, const std::string& unit);

/// A written length, the one syntax of config files and command-line options:
/// "1.5 amd", "1.5amd", "1.5 AMD" (AMD multiples) or "1.5" (cloud units); nullopt for
/// anything else. The sign is not checked.
std::optional<Length>
parseLength(const std::string& text);

} // namespace crass
