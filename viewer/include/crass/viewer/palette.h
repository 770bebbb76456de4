#pragma once

#include <crass/viewer/colour_map.h>

#include <cstdint>

namespace crass {

/// The colour of the loop of cavity `id` (ids are 0, 1, 2, ... as extracted).
///
/// Hues step by the golden ratio, so consecutive ids are far apart on the colour
/// wheel, and skip the reds (hue within 36 degrees of red), so a loop stands out on the
/// black-red-white wedge-angle map; saturation (five levels, 0.55-1) and value (three,
/// 0.7-1) cycle so that ids whose hues come close still differ: ids 0-4999 get 5000
/// distinct colours. Every colour is saturated (never grey: grey is for skipped
/// cavities). Negative ids give `kSkippedColour`.
Rgb
cavityColour(int id);

/// The colour of a cavity that was not filled (its reason is in its label): light grey.
inline constexpr Rgb kSkippedColour{200, 200, 200};

/// The boundary strength of the robust boundary test, as the maps file stores it
/// (`uchar strength`).
enum class BoundaryStrength : std::uint8_t {
  None = 0,   ///< not a boundary point
  Weak = 1,   ///< a weak candidate, kept by hysteresis next to strong ones
  Strong = 2, ///< a strong boundary point
};

/// The categorical colours of the strength layer: none dark grey (the surface recedes),
/// weak amber, strong magenta-red (a red the cavity palette leaves out). They differ
/// from each other in hue and in luminance, and from kNanColour and the background.
inline constexpr Rgb kStrengthNoneColour{45, 45, 52};
inline constexpr Rgb kStrengthWeakColour{255, 190, 30};
inline constexpr Rgb kStrengthStrongColour{235, 20, 90};

/// The colour of a strength value (0, 1, 2); kNanColour's grey {128, 128, 128} for
/// any other value (a newer crass, or a damaged file).
Rgb
strengthColour(std::uint8_t strength);

/// "none", "weak" or "strong"; nullptr for any other value.
const char*
strengthName(std::uint8_t strength);

} // namespace crass
