#pragma once

// crass-quality: which of the seeded cavities are cut, of those a scan could show.

#include <crass/assess/artificial_cavities.h>

#include <Eigen/Core>

#include <vector>

namespace crass::quality {

/// Drops the cavities that reach within 4 AMD of a point of `rim` (an open rim of the
/// scan: such rims are not surrounded by the scan) and numbers the others 0, 1, ...
void
keepAwayFrom(const std::vector<Eigen::Vector3d>& rim, double amd, std::vector<ArtificialCavity>& cavities);

/// The ids of the cut cavities that lie on a part thinner than 2 AMD: more than a
/// quarter of their removed points have a kept point within 2 AMD whose normal faces
/// away from theirs and that lies more than 0.5 AMD behind them along their normal
/// (one side of a hand of the 10,000-point SMPL-X body; not the other face of a sharp
/// ridge beside them). At the
/// scan's spacing no hole shows there: its far side stands where a fill would go.
/// Removed points without a normal are not counted.
std::vector<int>
thinPartCavities(const ArtificialCut& cut, double amd);

} // namespace crass::quality
