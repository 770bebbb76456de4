#pragma once

#include <crass/viewer/colour_map.h>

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

} // namespace crass
