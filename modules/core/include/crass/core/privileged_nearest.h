#pragma once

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

} // namespace crass
