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
  for (int ix = 0; ix < nx; ++ix) {
    const double u = (ix + 0.5) / nx;
    for (int iy = 0; iy < ny; ++iy) {
      const double v = (iy + 0.5) / ny;
      const PatchPoint p = patch.evaluateLocal(u, v);
      if (pointInPolygon(polygon, p.position.head<2>(), std::max(border_tolerance, 1e-12)))
        kept.push_back(p);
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
