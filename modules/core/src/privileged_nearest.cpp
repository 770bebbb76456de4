#include <crass/core/privileged_nearest.h>

#include <cmath>

namespace crass {

bool
privilegedCloser(const LocalOffset& a, const LocalOffset& b, double ratio)
{
  const double dz = std::abs(a.z) - std::abs(b.z);
  const double dxy = a.xy - b.xy;
  if (std::abs(dz) > ratio * std::abs(dxy))
    return std::abs(a.z) < std::abs(b.z);
  return a.xy < b.xy;
}

} // namespace crass
