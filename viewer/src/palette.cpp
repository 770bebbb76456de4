#include <crass/viewer/palette.h>

#include <crass/viewer/scalar_colours.h>

#include <cmath>

namespace crass {

namespace {

/// HSV (all in [0, 1]) to 8-bit RGB.
Rgb
fromHsv(double h, double s, double v)
{
  const double h6 = 6.0 * (h - std::floor(h));
  const int sector = static_cast<int>(h6) % 6;
  const double f = h6 - std::floor(h6);
  const double p = v * (1.0 - s), q = v * (1.0 - s * f), t = v * (1.0 - s * (1.0 - f));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  const double r = rgb[sector][0], g = rgb[sector][1], b = rgb[sector][2];
  const auto c = [](double x) { return static_cast<std::uint8_t>(std::lround(255.0 * x)); };
  return {c(r), c(g), c(b)};
}

} // namespace

Rgb
cavityColour(int id)
{
  if (id < 0)
    return kSkippedColour;
  constexpr double golden = 0.6180339887498949;
  const double step = std::fmod(id * golden, 1.0);
  // Hues 0.1 .. 0.9 of the wheel: red (hue 0) and its neighbours are left out.
  const double hue = 0.1 + 0.8 * step;
  // Five saturations and three values: co-prime periods, 15 combinations, so two
  // ids whose hues nearly coincide almost never share both (ids 0-4999 all differ).
  static constexpr double saturation[5] = {0.9, 0.6, 0.75, 1.0, 0.55};
  static constexpr double value[3] = {1.0, 0.85, 0.7};
  return fromHsv(hue, saturation[id % 5], value[id % 3]);
}

Rgb
strengthColour(std::uint8_t strength)
{
  switch (static_cast<BoundaryStrength>(strength)) {
  case BoundaryStrength::None: return kStrengthNoneColour;
  case BoundaryStrength::Weak: return kStrengthWeakColour;
  case BoundaryStrength::Strong: return kStrengthStrongColour;
  }
  return kNanColour;
}

const char*
strengthName(std::uint8_t strength)
{
  switch (static_cast<BoundaryStrength>(strength)) {
  case BoundaryStrength::None: return "none";
  case BoundaryStrength::Weak: return "weak";
  case BoundaryStrength::Strong: return "strong";
  }
  return nullptr;
}

} // namespace crass
