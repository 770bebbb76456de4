#include <crass/viewer/colour_map.h>

#include <algorithm>
#include <cmath>

namespace crass {

namespace {

std::uint8_t
channel(double value)
{
  return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(value, 0.0, 1.0)));
}

double
linear(std::uint8_t c)
{
  const double v = c / 255.0;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

} // namespace

Rgb
blackRedWhite(double t)
{
  if (std::isnan(t))
    t = 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double red = 2.0 * t;         // 0 -> 1 over the first half
  const double white = 2.0 * t - 1.0; // 0 -> 1 over the second half
  return {channel(red), channel(white), channel(white)};
}

double
lightness(const Rgb& colour)
{
  const int hi = std::max({colour.r, colour.g, colour.b});
  const int lo = std::min({colour.r, colour.g, colour.b});
  return (hi + lo) / (2.0 * 255.0);
}

double
luminance(const Rgb& colour)
{
  return 0.2126 * linear(colour.r) + 0.7152 * linear(colour.g) + 0.0722 * linear(colour.b);
}

} // namespace crass
