#include <crass/viewer/scalar_colours.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crass {

bool
ScalarRange::valid() const
{
  return std::isfinite(min) && std::isfinite(max) && min <= max;
}

ScalarRange
finiteRange(const std::vector<float>& values)
{
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (float v : values)
    if (std::isfinite(v)) {
      lo = std::min(lo, double(v));
      hi = std::max(hi, double(v));
    }
  if (lo > hi) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  return {lo, hi};
}

double
normaliseScalar(double value, const ScalarRange& range)
{
  if (std::isnan(value) || !range.valid())
    return std::numeric_limits<double>::quiet_NaN();
  if (range.max == range.min)
    return value < range.min ? 0.0 : value > range.max ? 1.0 : 0.5;
  return std::clamp((value - range.min) / (range.max - range.min), 0.0, 1.0);
}

Rgb
scalarColour(double value, const ScalarRange& range)
{
  const double t = normaliseScalar(value, range);
  return std::isnan(t) ? kNanColour : blackRedWhite(t);
}

std::vector<Rgb>
scalarColours(const std::vector<float>& values, const ScalarRange& range)
{
  std::vector<Rgb> out;
  out.reserve(values.size());
  for (float v : values)
    out.push_back(scalarColour(v, range));
  return out;
}

} // namespace crass
