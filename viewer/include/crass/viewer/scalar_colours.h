#pragma once

#include <crass/viewer/colour_map.h>

#include <vector>

namespace crass {

/// The colour of a NaN value (a map entry that was not computed, e.g. alpha_max of a
/// point that failed the distance test): mid grey {128, 128, 128}. It is not on the
/// black-red-white map (every map colour has g = b = 0 or r = 255).
inline constexpr Rgb kNanColour{128, 128, 128};

/// The value range a scalar map is drawn over: `min` maps to black, `max` to white.
struct ScalarRange {
  double min = 0.0;
  double max = 1.0;

  /// Both ends finite and min <= max.
  bool
  valid() const;
};

/// The smallest and largest finite value of `values` (the paper's Fig. 46 scales from
/// minimum to maximum). When no value is finite the range is {NaN, NaN} (not valid).
ScalarRange
finiteRange(const std::vector<float>& values);

/// Where `value` lies on the map: (value - min) / (max - min), clamped to [0, 1], so
/// values outside the range take the colour of the nearer end. NaN for a NaN value or
/// an invalid range. A degenerate range (min == max) gives 0 below it, 1 above it and
/// 0.5 on it.
double
normaliseScalar(double value, const ScalarRange& range);

/// The colour of `value`: blackRedWhite(normaliseScalar(value, range)), or
/// kNanColour for NaN (and for any value when the range is not valid).
Rgb
scalarColour(double value, const ScalarRange& range);

/// scalarColour of every entry, in order.
///
/// \code
/// const auto& alpha = select.getWedgeAngles(); // radians, NaN: not computed
/// const crass::ScalarRange range = crass::finiteRange(alpha);
/// std::vector<crass::Rgb> colours = crass::scalarColours(alpha, range);
/// \endcode
std::vector<Rgb>
scalarColours(const std::vector<float>& values, const ScalarRange& range);

} // namespace crass
