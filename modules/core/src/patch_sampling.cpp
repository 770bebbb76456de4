#include <crass/core/patch_sampling.h>
#include <crass/core/point_in_polygon.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace crass {

PatchSamples
samplePatchInPolygon(const BezierPatch& patch,
                     const UvDomain& domain,
                     const Eigen::Ref<const Eigen::Matrix2Xd>& polygon,
                     double step,
                     double border_tolerance)
{
  PatchSamples out;
  const Eigen::Vector2d size = domain.max - domain.min;
  if (!(step > 0.0) || !(size.minCoeff() > 0.0) || polygon.cols() < 3) {
    out.positions.resize(3, 0);
    out.normals.resize(3, 0);
    return out;
  }
  const int nx = std::max(1, static_cast<int>(std::ceil(size.x() / step)));
  const int ny = std::max(1, static_cast<int>(std::ceil(size.y() / step)));
  std::vector<PatchPoint> kept;
  kept.reserve(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) / 2);
  const auto keep = [&](const PatchPoint& p) {
    if (pointInPolygon(polygon, p.position.head<2>(), std::max(border_tolerance, 1e-12)))
      kept.push_back(p);
  };
  // Where the patch is steep a grid cell covers more surface than step x step: it gets
  // more samples, as many along x and y as the surface is longer than the cell there
  // (sqrt(1 + z_x^2), sqrt(1 + z_y^2), at most 4), the fractions carried on to the next
  // cell along x and along y so that the counts add up to the lengths.
  constexpr double kFlat = 1.02; // surface per cell area below which one sample does
  std::vector<double> carry_x(static_cast<std::size_t>(ny), 0.0);
  for (int ix = 0; ix < nx; ++ix) {
    const double u = (ix + 0.5) / nx;
    double carry_y = 0.0;
    for (int iy = 0; iy < ny; ++iy) {
      const double v = (iy + 0.5) / ny;
      const PatchPoint p = patch.evaluateLocal(u, v);
      const Eigen::Vector3d& n = p.normal;
      double sx = 1.0, sy = 1.0, area = 1.0;
      if (std::abs(n.z()) > 1e-3 && n.allFinite()) {
        area = n.norm() / std::abs(n.z());
        sx = std::sqrt(1.0 + (n.x() * n.x()) / (n.z() * n.z()));
        sy = std::sqrt(1.0 + (n.y() * n.y()) / (n.z() * n.z()));
      }
      double& cx = carry_x[static_cast<std::size_t>(iy)];
      const bool flat = area <= kFlat;
      if (flat && cx == 0.0 && carry_y == 0.0) {
        keep(p);
        continue;
      }
      const double ex = cx + std::min(sx, 4.0);
      const double ey = carry_y + std::min(sy, 4.0);
      const int mx = std::max(1, static_cast<int>(std::floor(ex)));
      const int my = std::max(1, static_cast<int>(std::floor(ey)));
      cx = flat ? 0.0 : ex - mx;
      carry_y = flat ? 0.0 : ey - my;
      if (mx == 1 && my == 1) {
        keep(p);
        continue;
      }
      for (int a = 0; a < mx; ++a)
        for (int b = 0; b < my; ++b)
          keep(patch.evaluateLocal((ix + (a + 0.5) / mx) / nx, (iy + (b + 0.5) / my) / ny));
    }
  }
  out.positions.resize(3, static_cast<Eigen::Index>(kept.size()));
  out.normals.resize(3, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) {
    out.positions.col(static_cast<Eigen::Index>(k)) = kept[k].position;
    out.normals.col(static_cast<Eigen::Index>(k)) = kept[k].normal;
  }
  return out;
}

Eigen::Matrix2Xd
rectangleBorderPoints(const UvDomain& domain, int count)
{
  count = std::max(count, 0);
  Eigen::Matrix2Xd out(2, count);
  const Eigen::Vector2d size = domain.max - domain.min;
  const double perimeter = 2.0 * (size.x() + size.y());
  for (int k = 0; k < count; ++k) {
    double s = (k + 0.5) * perimeter / count; // arc length from the min corner
    Eigen::Vector2d p;
    if (s < size.x())
      p = {domain.min.x() + s, domain.min.y()};
    else if ((s -= size.x()) < size.y())
      p = {domain.max.x(), domain.min.y() + s};
    else if ((s -= size.y()) < size.x())
      p = {domain.max.x() - s, domain.max.y()};
    else
      p = {domain.min.x(), domain.max.y() - (s - size.x())};
    out.col(k) = p;
  }
  return out;
}

} // namespace crass
