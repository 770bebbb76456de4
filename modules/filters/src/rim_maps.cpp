#include <crass/filters/rim_maps.h>

#include <limits>

namespace crass {

void
RimMaps::reset(std::size_t n)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  gap_angle.assign(n, nan);
  empty_circle.assign(n, nan);
  local_spacing.assign(n, nan);
  strength.assign(n, static_cast<std::uint8_t>(RimStrength::None));
  void_direction.assign(n, Eigen::Vector3f::Zero());
  surface_normal.assign(n, Eigen::Vector3f::Zero());
}

} // namespace crass
