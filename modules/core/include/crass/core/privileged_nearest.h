#pragma once

#include <cstddef>

namespace crass {

/// Offset of a candidate point from a reference position, split in a local frame into
/// the distance in the xy plane and the absolute distance along z.
struct LocalOffset {
  double xy = 0.0;
  double z = 0.0;
};

/// The paper's comparison with privilege (Sec. 3.7 for surrounding points, Sec. 4.1 for
/// the assessment): when two candidates' z distances differ by more than `ratio`
/// (sqrt 5) times their xy distances differ, the one nearer in z wins; otherwise the
/// one nearer in xy wins. This keeps points of the far side of a body out.
/// Returns true when `a` is preferred to `b`.
bool
privilegedCloser(const LocalOffset& a, const LocalOffset& b, double ratio);

/// sqrt(5), the paper's ratio.
constexpr double kPrivilegeRatio = 2.2360679774997896964;

/// The radius of the candidates of a privileged search: the distance to the plain
/// nearest point plus 2 AMD (a nearer point in the frame lies no farther than that).
constexpr double
privilegedSearchRadius(double nearest_distance, double amd)
{
  return nearest_distance + 2.0 * amd;
}

/// The privileged nearest of `count` candidates: the one `privilegedCloser` keeps when
/// scanning them in order (the first of equals), `offset_of(i)` giving candidate i's
/// LocalOffset from the reference in its frame. Returns `count` when there are none.
/// The fill's surrounding points (Sec. 3.7) and the assessment's paper error
/// (Sec. 4.1) both choose with it, so the metric cannot drift from the method.
template <typename OffsetOf>
std::size_t
privilegedNearest(std::size_t count, const OffsetOf& offset_of, double ratio = kPrivilegeRatio)
{
  std::size_t best = count;
  LocalOffset best_offset;
  for (std::size_t i = 0; i < count; ++i) {
    const LocalOffset offset = offset_of(i);
    if (best == count || privilegedCloser(offset, best_offset, ratio)) {
      best_offset = offset;
      best = i;
    }
  }
  return best;
}

} // namespace crass
