#pragma once

#include <cstdint>

namespace crass {

/// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  friend bool
  operator==(const Rgb& a, const Rgb& b)
  {
    return a.r == b.r && a.g == b.g && a.b == b.b;
  }

  friend bool
  operator!=(const Rgb& a, const Rgb& b)
  {
    return !(a == b);
  }
};

/// The paper's black-red-white colour map (Fig. 46: "black corresponds to minimum
/// value, white to maximal one. Values are scaled from minimum to maximum value into
/// lightness channel") at `t` in [0, 1]: black (0) -> red (0.5) -> white (1).
///
/// The first half raises red alone (r = 2t), the second half raises green and blue
/// together (g = b = 2t - 1), so the HSL lightness (max + min) / 2 equals t exactly and
/// rises monotonically. `t` outside [0, 1] is clamped; NaN gives black (callers show
/// NaN with `kNanColour` instead, see scalar_colours.h). Channels are rounded to the
/// nearest 8-bit value.
///
/// \code
/// crass::Rgb c = crass::blackRedWhite(0.75);   // {255, 128, 128}: light red
/// \endcode
Rgb
blackRedWhite(double t);

/// HSL lightness of a colour, (max + min) / 2 of its channels, in [0, 1].
double
lightness(const Rgb& colour);

/// Relative luminance (Rec. 709 weights on the sRGB-decoded channels), in [0, 1]: the
/// perceived brightness, which the colour map also raises monotonically.
double
luminance(const Rgb& colour);

} // namespace crass
