#pragma once

#include <crass/core/bernstein.h>
#include <crass/core/convex_hull.h>
#include <crass/core/degree_selection.h>
#include <crass/core/height_field_fit.h>
#include <crass/core/normal_cone.h>
#include <crass/core/patch_fit.h>
#include <crass/core/patch_sampling.h>
#include <crass/core/plane_fit.h>
#include <crass/core/point_in_polygon.h>
#include <crass/core/privileged_nearest.h>
#include <crass/core/tangent_gap.h>
#include <crass/filters/cavity_filling.h>
#include <crass/filters/impl/amd_estimation.hpp>
#include <crass/filters/impl/boundary_selection.hpp>
#include <crass/filters/impl/cavity_extraction.hpp>
#include <crass/filters/impl/loop_extraction.hpp>
#include <crass/filters/impl/robust_boundary_selection.hpp>
#include <crass/filters/input_checks.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <Eigen/Eigenvalues>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace crass {

namespace detail {

/// The cavity frame of paper Sec. 3.7: PCA plane of the boundary, origin at the
/// boundary centroid, z turned to agree with the mean boundary normal when there is
/// one. Returned with the projected boundary (2 x n) and the fitting targets (3 x n).
struct CavityGeometry {
  /// The finite boundary points, in the order of the columns below.
  pcl::Indices indices;
  LocalFrame frame;
  Eigen::Matrix3Xd world;
  Eigen::Matrix3Xd local;
  Eigen::Vector3d mean_normal = Eigen::Vector3d::Zero();
  std::size_t normals = 0;
};

/// With `normal_axis`, z is the mean boundary normal when the normals agree well
/// enough (mean resultant length >= 0.5): on a fold the rim's best-fit plane can be
/// tilted against the surface, and the patch must be a height field over the surface.
template <typename PointT>
CavityGeometry
cavityGeometry(const pcl::PointCloud<PointT>& cloud, const pcl::Indices& boundary, bool normal_axis = false)
{
  CavityGeometry g;
  g.indices = boundary;
  const auto n = static_cast<Eigen::Index>(boundary.size());
  g.world.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const PointT& p = cloud[ix(boundary[ix(k)])];
    g.world.col(k) = positionOf(p);
    if (hasUsableNormal(p)) {
      g.mean_normal += normalOf(p).normalized();
      ++g.normals;
    }
  }
  const Plane plane = fitPlane(g.world);
  g.frame.origin = plane.centroid;
  g.frame.axes = plane.axes;
  if (g.normals > 0 && g.mean_normal.dot(plane.normal()) < 0.0) {
    g.frame.axes.col(1) = -g.frame.axes.col(1); // stay right-handed
    g.frame.axes.col(2) = -g.frame.axes.col(2);
  }
  if (normal_axis && g.normals > 0 && g.mean_normal.norm() >= 0.5 * double(g.normals)) {
    const Eigen::Vector3d z = g.mean_normal.normalized();
    Eigen::Vector3d x = plane.axes.col(0) - plane.axes.col(0).dot(z) * z;
    if (x.norm() < 1e-6)
      x = plane.axes.col(1) - plane.axes.col(1).dot(z) * z;
    x.normalize();
    g.frame.axes.col(0) = x;
    g.frame.axes.col(1) = z.cross(x);
    g.frame.axes.col(2) = z;
  }
  g.local = g.frame.axes.transpose() * (g.world.colwise() - g.frame.origin);
  return g;
}

/// True when a patch sample at `p` (unit normal `n`) lies on measured surface rather
/// than in the hole: closer than `clearance` local spacings to the nearest measured
/// point, or within two spacings of it with measured points all around it (no gap of
/// half a turn or more between its 12 nearest in its tangent plane). Samples beside
/// the rim, with the hole on one side, stay. `gap2` is the squared distance to the
/// nearest point `nearest`, `spacing2` that point's squared nearest-neighbour distance.
template <typename PointT>
bool
onMeasuredSurface(const pcl::PointCloud<PointT>& cloud,
                  const pcl::search::Search<PointT>& search,
                  const Eigen::Vector3d& p,
                  const Eigen::Vector3d& n,
                  double gap2,
                  double spacing2,
                  const RimMaps* maps,
                  std::size_t nearest,
                  double clearance,
                  pcl::Indices& nn,
                  std::vector<float>& d2,
                  Eigen::Matrix2Xd& offsets,
                  std::vector<double>& angles)
{
  double h2 = spacing2;
  if (maps && nearest < maps->size() && maps->local_spacing[nearest] > 0.0f)
    h2 = std::max(h2, double(maps->local_spacing[nearest]) * double(maps->local_spacing[nearest]));
  if (gap2 < clearance * clearance * h2)
    return true;
  if (gap2 >= 4.0 * h2)
    return false;
  PointT query;
  query.getVector3fMap() = p.cast<float>();
  const int found = search.nearestKSearch(query, 12, nn, d2);
  if (found < 3)
    return false;
  const Eigen::Matrix<double, 3, 2> tangent = tangentBasis(n);
  offsets.resize(2, found);
  for (int k = 0; k < found; ++k)
    offsets.col(k) = tangent.transpose() * (positionOf(cloud[ix(nn[ix(k)])]) - p);
  return largestTangentGap(offsets, angles).angle < 0.5 * EIGEN_PI;
}

/// The median of `values` (reordered); `values` must not be empty.
inline double
median(std::vector<double>& values)
{
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

/// The fit-residual gate of the robust method: false (report set) when `residual`
/// (the `what` of the fit's residuals) exceeds `limit`.
inline bool
followsRim(double residual, double limit, double amd, const char* what, CavityReport& r)
{
  if (residual <= limit)
    return true;
  r.status = CavityStatus::FitFailed;
  r.detail = std::string(what) + " " + std::to_string(residual / amd) + " AMD above " + std::to_string(limit / amd) +
             " AMD: the patch does not follow the rim";
  return false;
}

/// The band points (`band`, sorted) that have a normal (`normals`, zero where
/// unknown), as 3 x m positions and normals; the normals a point does not own (tangent
/// planes, without a side) are turned to `side` when it is non-zero.
template <typename PointT>
void
bandWithNormals(const pcl::PointCloud<PointT>& cloud,
                const pcl::Indices& band,
                const std::vector<Eigen::Vector3d>& normals,
                const Eigen::Vector3d& side,
                Eigen::Matrix3Xd& points,
                Eigen::Matrix3Xd& unit_normals)
{
  points.resize(3, static_cast<Eigen::Index>(band.size()));
  unit_normals.resize(3, static_cast<Eigen::Index>(band.size()));
  Eigen::Index m = 0;
  for (std::size_t k = 0; k < band.size(); ++k)
    if (normals[k].squaredNorm() > 0.0) {
      const PointT& p = cloud[ix(band[k])];
      points.col(m) = positionOf(p);
      const bool turn = !hasUsableNormal(p) && normals[k].dot(side) < 0.0;
      unit_normals.col(m) = turn ? Eigen::Vector3d(-normals[k]) : normals[k];
      ++m;
    }
  points.conservativeResize(3, m);
  unit_normals.conservativeResize(3, m);
}

/// The cavity's radius round its centre: the farthest rim point from the frame's
/// origin.
inline double
reach(const CavityGeometry& g)
{
  double r = 0.0;
  for (Eigen::Index k = 0; k < g.world.cols(); ++k)
    r = std::max(r, (g.world.col(k) - g.frame.origin).norm());
  return r;
}

/// The normal of band point `i` (zero when `i` is not in the sorted `band` or has
/// none).
inline Eigen::Vector3d
bandNormal(const pcl::Indices& band, const std::vector<Eigen::Vector3d>& normals, pcl::index_t i)
{
  const auto at = std::lower_bound(band.begin(), band.end(), i);
  if (at == band.end() || *at != i)
    return Eigen::Vector3d::Zero();
  return normals[ix(at - band.begin())];
}

} // namespace detail

template <typename PointT>
bool
CavityFilling<PointT>::passesGate(const Cavity& cavity,
                                  const PatchParameters& patch,
                                  const detail::CavityGeometry& g,
                                  std::size_t hull_size,
                                  double amd,
                                  CavityReport& r) const
{
  const auto fail = [&r](CavityStatus status, std::string detail) {
    r.status = status;
    r.detail = std::move(detail);
    return false;
  };
  if (patch.skip)
    return fail(CavityStatus::Skipped, "skipped on request");
  if (!cavity.closed || cavity.kind == CavityKind::OpenFragment)
    return fail(CavityStatus::Open, cavity.reason.empty() ? "boundary polyline is not closed" : cavity.reason);
  if (cavity.kind == CavityKind::OuterRim)
    return fail(CavityStatus::OuterRim, cavity.reason);
  if (cavity.kind == CavityKind::Opening && !this->parameters_.fill_openings)
    return fail(CavityStatus::Opening, cavity.reason + " (set fill_openings to fill it)");
  const double max_diameter = this->parameters_.max_cavity_diameter.resolve(amd);
  if (r.diameter > max_diameter)
    return fail(CavityStatus::TooLarge, "diameter " + std::to_string(r.diameter / amd) + " AMD above " +
                                            std::to_string(max_diameter / amd) + " AMD");
  // The band fit judges the rim itself (max_rim_tilt, the cylinder chart).
  if (g.normals > 0 && this->parameters_.fit == FitMethod::Paper) {
    const auto& cloud = *this->input_;
    const double cos_max = std::cos(this->parameters_.max_boundary_normal_angle);
    const Eigen::Vector3d z = g.frame.axes.col(2);
    std::size_t aligned = 0;
    for (pcl::index_t i : g.indices) {
      const PointT& p = cloud[ix(i)];
      if (hasUsableNormal(p) && normalOf(p).normalized().dot(z) >= cos_max)
        ++aligned;
    }
    if (double(aligned) < 0.9 * double(g.normals))
      return fail(CavityStatus::NotHeightField, std::to_string(g.normals - aligned) + " of " +
                                                    std::to_string(g.normals) +
                                                    " boundary normals beyond the angle limit");
  }
  if (hull_size < 3)
    return fail(CavityStatus::TooFewPoints, "boundary is degenerate (collinear in its plane)");
  return true;
}

template <typename PointT>
std::vector<Eigen::Vector3d>
CavityFilling<PointT>::surroundingPoints(const detail::CavityGeometry& g,
                                         const UvDomain& domain,
                                         int count,
                                         const pcl::search::Search<PointT>& search,
                                         double amd) const
{
  // For each sample of the rectangle border, the cloud point nearest to it in the
  // cavity frame with the paper's z privilege (Sec. 3.7).
  const auto& cloud = *this->input_;
  const Eigen::Matrix2Xd border = rectangleBorderPoints(domain, count);
  std::vector<Eigen::Vector3d> surrounding;
  surrounding.reserve(static_cast<std::size_t>(border.cols()));
  pcl::Indices nn;
  std::vector<float> d2;
  for (Eigen::Index k = 0; k < border.cols(); ++k) {
    const Eigen::Vector3d at = g.frame.toWorld(Eigen::Vector3d(border(0, k), border(1, k), 0.0));
    PointT query;
    query.getVector3fMap() = at.cast<float>();
    // PCL's k-d tree asserts (and aborts) on a non-finite query.
    if (!query.getVector3fMap().allFinite() || search.nearestKSearch(query, 1, nn, d2) < 1)
      continue;
    search.radiusSearch(query, privilegedSearchRadius(std::sqrt(double(d2[0])), amd), nn, d2);
    const auto local = [&](std::size_t j) { return g.frame.toLocal(positionOf(cloud[ix(nn[j])])); };
    const std::size_t best = privilegedNearest(nn.size(), [&](std::size_t j) {
      const Eigen::Vector3d q = local(j);
      return LocalOffset{(q.head<2>() - border.col(k)).norm(), std::abs(q.z())};
    });
    if (best < nn.size())
      surrounding.push_back(local(best));
  }
  return surrounding;
}

template <typename PointT>
Eigen::Vector3d
CavityFilling<PointT>::FittedPatch::toPatch(const Eigen::Vector3d& world) const
{
  if (dome)
    return dome->toChart(world);
  return cylinder ? cylinder->toChart(world) : frame.toLocal(world);
}

template <typename PointT>
void
CavityFilling<PointT>::FittedPatch::toWorld(const Eigen::Vector3d& local,
                                            const Eigen::Vector3d& local_normal,
                                            Eigen::Vector3d& position,
                                            Eigen::Vector3d& normal) const
{
  if (dome) {
    const double nz = std::abs(local_normal.z()) > 1e-12 ? local_normal.z() : 1e-12;
    position = dome->toWorld(local);
    normal = dome->slopesToNormal(local, Eigen::Vector2d(-local_normal.x() / nz, -local_normal.y() / nz));
    return;
  }
  if (!cylinder) {
    position = frame.toWorld(local);
    normal = frame.directionToWorld(local_normal);
    if (normal.dot(frame.axes.col(2)) * side < 0.0)
      normal = -normal;
    return;
  }
  // The chart's height field z(x, y) wraps round the axis: its tangents are
  // (rho / R) t + z_x r along x and a + z_y r along y (r radial, t tangential).
  const CylinderChart& c = *cylinder;
  position = c.toWorld(local);
  const double theta = local.x() / c.radius;
  const Eigen::Vector3d radial = std::cos(theta) * c.e1 + std::sin(theta) * c.e2;
  const Eigen::Vector3d tangential = c.axis.cross(radial);
  const double nz = std::abs(local_normal.z()) > 1e-12 ? local_normal.z() : 1e-12;
  const double zx = -local_normal.x() / nz;
  const double zy = -local_normal.y() / nz;
  const Eigen::Vector3d dx = ((c.radius + local.z()) / c.radius) * tangential + zx * radial;
  const Eigen::Vector3d dy = c.axis + zy * radial;
  normal = dx.cross(dy).normalized();
  if (normal.dot(radial) * side < 0.0)
    normal = -normal;
}

template <typename PointT>
bool
CavityFilling<PointT>::wrapCylinder(const pcl::Indices& band,
                                    const std::vector<Eigen::Vector3d>& normals,
                                    const detail::CavityGeometry& g,
                                    FittedPatch& fitted,
                                    std::string& why) const
{
  const auto& cloud = *this->input_;
  Eigen::Matrix3Xd wp, wn;
  detail::bandWithNormals(cloud, band, normals, Eigen::Vector3d::Zero(), wp, wn);
  CylinderChart chart;
  if (!fitCylinderChart(wp, wn, g.frame.origin, chart)) {
    why = "the rim normals turn more than max_rim_tilt from the cavity plane's normal, the band wraps round "
          "no cylinder";
    return false;
  }
  double outward = 0.0;
  for (Eigen::Index k = 0; k < wp.cols(); ++k) {
    const Eigen::Vector3d q = wp.col(k) - chart.origin;
    outward += wn.col(k).dot(q - q.dot(chart.axis) * chart.axis);
  }
  const double side = outward < 0.0 ? -1.0 : 1.0;
  // In the chart the rim must face outward as a height field does: a dome or a saddle
  // that the cylinder does not describe is no cylinder's.
  std::size_t usable = 0, steep = 0;
  const double cos_tilt = std::cos(this->parameters_.max_rim_tilt);
  for (pcl::index_t i : g.indices) {
    const Eigen::Vector3d n = detail::bandNormal(band, normals, i);
    if (!(n.squaredNorm() > 0.0))
      continue;
    const Eigen::Vector3d q = positionOf(cloud[ix(i)]) - chart.origin;
    const Eigen::Vector3d radial = (q - q.dot(chart.axis) * chart.axis).normalized();
    const bool own = hasUsableNormal(cloud[ix(i)]);
    const double along = own ? n.dot(radial) * side : std::abs(n.dot(radial));
    ++usable;
    steep += along < cos_tilt ? 1 : 0;
  }
  if (2 * steep > usable) {
    why = "the rim normals turn more than max_rim_tilt from the cavity plane's normal and from the cylinder "
          "the band wraps round";
    return false;
  }
  fitted.cylinder = chart;
  fitted.side = side;
  return true;
}

template <typename PointT>
bool
CavityFilling<PointT>::steepPlane(const detail::CavityGeometry& g,
                                  const std::vector<Eigen::Vector3d>& rim_normals,
                                  FittedPatch& fitted,
                                  std::string& why,
                                  double& half_angle,
                                  double limit,
                                  const char* limit_name) const
{
  Eigen::Matrix3Xd n(3, static_cast<Eigen::Index>(rim_normals.size()));
  for (std::size_t k = 0; k < rim_normals.size(); ++k)
    n.col(static_cast<Eigen::Index>(k)) = rim_normals[k];
  const NormalCone cone = narrowestNormalCone(n, 0.1);
  half_angle = cone.half_angle;
  if (!cone.ok || !(cone.half_angle <= limit)) {
    why += "; 90 % of them lie within " +
           (cone.ok ? std::to_string(cone.half_angle * 180.0 / EIGEN_PI) + " deg" : std::string("no cone")) +
           " of one axis, more than " + limit_name + " (" + std::to_string(limit * 180.0 / EIGEN_PI) +
           " deg): the surface curves away across the cavity";
    return false;
  }
  // z along the cone's axis; x along the direction the normals tilt most, so that the
  // patch's slope lies along x (the sampling follows its length there).
  const Eigen::Vector3d z = cone.axis;
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  const Eigen::Vector3d x0 = g.frame.axes.col(0) - g.frame.axes.col(0).dot(z) * z;
  const Eigen::Vector3d u0 = x0.norm() > 1e-6 ? Eigen::Vector3d(x0.normalized()) : z.unitOrthogonal();
  const Eigen::Vector3d v0 = z.cross(u0);
  for (Eigen::Index k = 0; k < n.cols(); ++k) {
    const Eigen::Vector2d t(n.col(k).dot(u0), n.col(k).dot(v0));
    spread += t * t.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(spread);
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  const Eigen::Vector3d x = (major.x() * u0 + major.y() * v0).normalized();
  fitted.frame.origin = g.frame.origin;
  fitted.frame.axes.col(0) = x;
  fitted.frame.axes.col(1) = z.cross(x);
  fitted.frame.axes.col(2) = z;
  fitted.cylinder.reset();
  fitted.side = 1.0;
  return true;
}

template <typename PointT>
bool
CavityFilling<PointT>::wrapDome(const pcl::Indices& band,
                                const std::vector<Eigen::Vector3d>& normals,
                                const detail::CavityGeometry& g,
                                FittedPatch& fitted,
                                std::string& why,
                                double& half_angle) const
{
  const auto& cloud = *this->input_;
  // The lines do not care for the normals' side, the chart's side does.
  Eigen::Matrix3Xd wp, wn;
  detail::bandWithNormals(cloud, band, normals, g.frame.axes.col(2), wp, wn);
  DomeChart chart;
  if (!fitDomeChart(wp, wn, g.frame.origin, 0.5 * detail::reach(g), chart)) {
    why += "; the normal lines of the band meet in no centre (no dome)";
    return false;
  }
  // The rim at the chart's radius: chart lengths are then lengths on the surface.
  std::vector<double> distance, angle;
  for (pcl::index_t i : g.indices) {
    const PointT& p = cloud[ix(i)];
    const Eigen::Vector3d n = detail::bandNormal(band, normals, i);
    if (!(n.squaredNorm() > 0.0))
      continue;
    const Eigen::Vector3d d = positionOf(p) - chart.centre;
    distance.push_back(d.norm());
    const double along = n.dot(d.normalized()) * chart.side;
    angle.push_back(std::acos(std::clamp(hasUsableNormal(p) ? along : std::abs(along), -1.0, 1.0)));
  }
  if (angle.size() < 3) {
    why += "; too few rim normals for a dome";
    return false;
  }
  std::sort(angle.begin(), angle.end());
  half_angle = angle[std::min(angle.size() - 1, (9 * angle.size()) / 10)];
  const double limit = this->parameters_.max_height_field_tilt;
  if (!(half_angle <= limit)) {
    why += "; 90 % of them lie within " + std::to_string(half_angle * 180.0 / EIGEN_PI) +
           " deg of the directions from the centre their normal lines meet nearest, more than "
           "max_height_field_tilt: no dome or bowl";
    return false;
  }
  chart.radius = detail::median(distance);
  fitted.dome = chart;
  fitted.cylinder.reset();
  fitted.side = 1.0;
  return true;
}

template <typename PointT>
bool
CavityFilling<PointT>::fitBand(const detail::CavityGeometry& g,
                               const PatchParameters& patch,
                               const pcl::search::Search<PointT>& search,
                               double amd,
                               FittedPatch& fitted,
                               CavityReport& r) const
{
  const auto& cloud = *this->input_;
  const RimMaps* maps = rim_maps_.get();
  // The local spacing of the rim: the unit of the smoothing, the robust scale floor
  // and the sampling.
  double h = amd;
  if (maps) {
    std::vector<double> spacing;
    for (pcl::index_t i : g.indices)
      if (ix(i) < maps->size() && maps->local_spacing[ix(i)] > 0.0f)
        spacing.push_back(maps->local_spacing[ix(i)]);
    if (!spacing.empty())
      h = detail::median(spacing);
  }

  // Round a hole the surface goes on across it. Where the rim normals turn far from
  // the cavity plane's normal (a cavity round a neck or a limb, the base of a bust, a
  // tube's end) a height field over one plane cannot continue it: the patch is then a
  // height field over the unrolled cylinder the band wraps round, if there is one.
  bool wraps = false;
  double steep_cone = 0.0;                  // the half-angle of steepPlane's cone
  double dome_cone = 0.0;                   // the same for wrapDome's directions
  std::vector<Eigen::Vector3d> rim_normals; // turned to the cavity plane's side
  {
    std::vector<double> tilt;
    const Eigen::Vector3d z = g.frame.axes.col(2);
    for (pcl::index_t i : g.indices) {
      const PointT& p = cloud[ix(i)];
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      if (hasUsableNormal(p))
        n = normalOf(p).normalized();
      else if (maps && ix(i) < maps->size()) {
        n = maps->surface_normal[ix(i)].template cast<double>();
        if (n.dot(z) < 0.0)
          n = -n; // a tangent plane's normal has no side
      }
      if (!(n.squaredNorm() > 0.5))
        continue;
      tilt.push_back(std::acos(std::clamp(n.dot(z), -1.0, 1.0)));
      rim_normals.push_back(n);
    }
    if (!tilt.empty())
      wraps = detail::median(tilt) > this->parameters_.max_rim_tilt;
  }

  // The band: measured points within rim_band of a boundary point.
  const double radius = std::max(patch.rim_band.resolve(amd), 3.0 * h);
  pcl::Indices band;
  {
    pcl::Indices nn;
    std::vector<float> d2;
    for (pcl::index_t i : g.indices) {
      search.radiusSearch(cloud[ix(i)], radius, nn, d2);
      band.insert(band.end(), nn.begin(), nn.end());
    }
    std::sort(band.begin(), band.end());
    band.erase(std::unique(band.begin(), band.end()), band.end());
  }
  pcl::Indices rim = g.indices;
  std::sort(rim.begin(), rim.end());

  // The band's normals: the point's own, else the tangent plane of the selection.
  std::vector<pcl::index_t> kept_ids;
  std::vector<Eigen::Vector3d> normals;
  std::vector<bool> own_normal;
  for (pcl::index_t i : band) {
    const PointT& p = cloud[ix(i)];
    if (!pcl::isFinite(p))
      continue;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    bool own = false;
    if (hasUsableNormal(p)) {
      n = normalOf(p).normalized();
      own = true;
    }
    else if (maps && ix(i) < maps->size())
      n = maps->surface_normal[ix(i)].template cast<double>();
    kept_ids.push_back(i);
    normals.push_back(n);
    own_normal.push_back(own);
  }

  fitted.frame = g.frame;
  fitted.cylinder.reset();
  fitted.dome.reset();
  fitted.side = 1.0;
  if (wraps) {
    std::string why;
    const auto& q = this->parameters_;
    const bool small = 2.0 * detail::reach(g) <= q.small_cavity_diameter.resolve(amd);
    if (!wrapCylinder(kept_ids, normals, g, fitted, why) &&
        !steepPlane(g, rim_normals, fitted, why, steep_cone, q.max_height_field_tilt, "max_height_field_tilt") &&
        !wrapDome(kept_ids, normals, g, fitted, why, dome_cone) &&
        !(small && steepPlane(g, rim_normals, fitted, why, steep_cone, q.max_small_cavity_tilt,
                              "max_small_cavity_tilt for a cavity within small_cavity_diameter"))) {
      r.status = CavityStatus::NotHeightField;
      r.detail = why;
      return false;
    }
  }

  // Positions and weights in patch coordinates, slopes from the normals, folds of
  // 30-degree sectors round the centre.
  const Eigen::Matrix3d to_local = fitted.frame.axes.transpose();
  const double cos_slope = 0.5; // slopes only where the surface is within 60 degrees of the plane
  const double cos_steep = std::cos(this->parameters_.max_boundary_normal_angle);
  HeightFieldData data;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights, slope_weights;
  std::vector<Eigen::Vector2d> slopes;
  for (std::size_t k = 0; k < kept_ids.size(); ++k) {
    const pcl::index_t i = kept_ids[k];
    const Eigen::Vector3d& n = normals[k];
    const Eigen::Vector3d q = fitted.toPatch(positionOf(cloud[ix(i)]));
    const bool boundary = std::binary_search(rim.begin(), rim.end(), i);
    const double w = boundary ? patch.boundary_weight : 1.0;
    Eigen::Vector2d slope = Eigen::Vector2d::Zero();
    bool has_slope = false;
    if (n.squaredNorm() > 0.0) {
      // The far side of a thin part (another sheet), or surface too steep for a height
      // field over the chart (the wall of a tube behind an opening), is left out.
      double along = 0.0;
      if (fitted.dome) {
        along = n.dot(fitted.dome->direction(q.template head<2>())) * fitted.dome->side;
        has_slope = fitted.dome->normalToSlopes(q, n, slope);
      }
      else if (fitted.cylinder) {
        const double theta = q.x() / fitted.cylinder->radius;
        const Eigen::Vector3d radial = std::cos(theta) * fitted.cylinder->e1 + std::sin(theta) * fitted.cylinder->e2;
        along = n.dot(radial) * fitted.side;
        has_slope = fitted.cylinder->normalToSlopes(q, n, slope);
      }
      else {
        Eigen::Vector3d nl = to_local * n;
        if (!own_normal[k] && nl.z() < 0.0)
          nl = -nl; // a tangent plane's normal has no side
        along = nl.z();
        has_slope = nl.z() >= cos_slope;
        if (has_slope)
          slope << -nl.x() / nl.z(), -nl.y() / nl.z();
      }
      if (!own_normal[k])
        along = std::abs(along);
      if (along < cos_steep)
        continue;
    }
    points.push_back(q); // the cavity centre is at x = y = 0 in either chart
    weights.push_back(w);
    const bool use_slope = has_slope && patch.normal_weight > 0.0;
    slopes.push_back(use_slope ? slope : Eigen::Vector2d::Zero());
    slope_weights.push_back(use_slope ? patch.normal_weight * h * h * w : 0.0);
  }
  const auto count = static_cast<Eigen::Index>(points.size());
  r.fit_points = points.size();

  data.points.resize(3, count);
  data.weights.resize(count);
  data.slopes.resize(2, count);
  data.slope_weights.resize(count);
  data.fold.resize(points.size());
  for (Eigen::Index k = 0; k < count; ++k) {
    const std::size_t ks = ix(k);
    data.points.col(k) = points[ks];
    data.weights(k) = weights[ks];
    data.slopes.col(k) = slopes[ks];
    data.slope_weights(k) = slope_weights[ks];
    const double a = std::atan2(points[ks].y(), points[ks].x()) + EIGEN_PI; // [0, 2 pi]
    data.fold[ks] = std::min(11, static_cast<int>(a / (EIGEN_PI / 6.0))) % 4;
  }
  if (count < 3) {
    r.status = CavityStatus::TooFewPoints;
    r.detail = std::to_string(count) + " measured points round the rim";
    return false;
  }
  const Eigen::Vector2d lo = data.points.topRows<2>().rowwise().minCoeff();
  const Eigen::Vector2d hi = data.points.topRows<2>().rowwise().maxCoeff();
  const Eigen::Vector2d pad = 0.01 * (hi - lo) + Eigen::Vector2d::Constant(1e-3 * h);
  fitted.domain.min = lo - pad;
  fitted.domain.max = hi + pad;

  HeightFieldFitOptions options;
  options.max_degree = std::clamp(patch.max_auto_degree, 1, kMaxBezierDegree);
  if (patch.degree_u > 0 && patch.degree_v > 0) {
    options.degree_u = patch.degree_u;
    options.degree_v = patch.degree_v;
  }
  options.spacing = h;
  options.robust_iterations = std::max(0, patch.robust_iterations);
  const HeightFieldFit fit = fitHeightField(data, fitted.domain, options);
  if (!fit.ok) {
    r.status = CavityStatus::FitFailed;
    r.detail = fit.error;
    return false;
  }
  fitted.patch = fit.patch;
  fitted.step = patch.sampling_spacing * h;
  r.degree_u = fit.degree_u;
  r.degree_v = fit.degree_v;
  r.degree_chosen = options.degree_u == 0;
  r.held_out_residual_amd = fit.held_out_rms / amd;
  r.smoothing = fit.smoothing;
  r.downweighted_points = fit.downweighted;
  r.rms_residual_amd = fit.rms_residual / amd;
  r.detail = fit.note;
  if (fitted.dome)
    r.detail += std::string(r.detail.empty() ? "" : "; ") + "height field over the directions from a centre " +
                std::to_string(fitted.dome->radius / amd) + " AMD " + (fitted.dome->side > 0.0 ? "inside" : "outside") +
                " the surface (rim normals within " + std::to_string(dome_cone * 180.0 / EIGEN_PI) + " deg of them)";
  else if (wraps && !fitted.cylinder)
    r.detail += std::string(r.detail.empty() ? "" : "; ") + "height field over the plane of the rim normals' " +
                "narrowest cone (" + std::to_string(steep_cone * 180.0 / EIGEN_PI) + " deg)";
  return detail::followsRim(fit.robust_scale, this->parameters_.max_fit_residual.resolve(amd), amd, "residual scale",
                            r);
}

template <typename PointT>
bool
CavityFilling<PointT>::fitPaper(const detail::CavityGeometry& g,
                                PatchParameters& patch,
                                const pcl::search::Search<PointT>& search,
                                double amd,
                                FittedPatch& fitted,
                                CavityReport& r) const
{
  // The (u,v) domain (bounding rectangle of the projected boundary, enlarged) and
  // the surrounding points on its border.
  const Eigen::Matrix2Xd xy = g.local.topRows<2>();
  UvDomain& domain = fitted.domain;
  {
    const Eigen::Vector2d lo = xy.rowwise().minCoeff();
    const Eigen::Vector2d hi = xy.rowwise().maxCoeff();
    const Eigen::Vector2d centre = 0.5 * (lo + hi);
    const Eigen::Vector2d half = 0.5 * (hi - lo) * (1.0 + patch.uv_margin);
    domain.min = centre - half;
    domain.max = centre + half;
  }
  if (!((domain.max - domain.min).maxCoeff() <= kMaxCoordinate)) {
    r.status = CavityStatus::FitFailed;
    r.detail = "the patch domain is not finite (uv_margin " + std::to_string(patch.uv_margin) + ")";
    return false;
  }
  const bool choose = patch.degree_u <= 0 || patch.degree_v <= 0;
  const int max_degree = std::clamp(patch.max_auto_degree, 1, kMaxBezierDegree);
  const int border_degree = choose ? max_degree : std::max(patch.degree_u, patch.degree_v);
  const std::vector<Eigen::Vector3d> surrounding = surroundingPoints(
      g, domain, std::max(8, (border_degree + 1) * (border_degree + 1)), search, amd);

  // Weighted least squares over boundary (mu_b) and surrounding (mu_r) points.
  const Eigen::Index nb = g.local.cols();
  const Eigen::Index ns = static_cast<Eigen::Index>(surrounding.size());
  Eigen::Matrix3Xd targets(3, nb + ns);
  Eigen::VectorXd weights(nb + ns);
  targets.leftCols(nb) = g.local;
  weights.head(nb).setConstant(patch.boundary_weight);
  for (Eigen::Index k = 0; k < ns; ++k)
    targets.col(nb + k) = surrounding[ix(k)];
  weights.tail(ns).setConstant(patch.surrounding_weight);
  Eigen::Matrix2Xd uv(2, nb + ns);
  for (Eigen::Index k = 0; k < nb + ns; ++k)
    uv.col(k) = domain.toUv(targets.col(k).head<2>());
  if (choose) {
    // Four folds of three 30-degree sectors each, spread round the centre: a held-out
    // sector is predicted between its neighbours. (Whole quarters held out made every
    // degree above 1 extrapolate, and degree 1 won everywhere.)
    std::vector<int> fold(static_cast<std::size_t>(nb + ns));
    for (Eigen::Index k = 0; k < nb + ns; ++k) {
      const double a = std::atan2(targets(1, k), targets(0, k)) + EIGEN_PI; // [0, 2 pi]
      fold[ix(k)] = std::min(11, static_cast<int>(a / (EIGEN_PI / 6.0))) % 4;
    }
    const DegreeChoice chosen = chooseDegreeByCrossValidation(uv, targets, weights, fold, 4, 1, max_degree);
    r.degree_chosen = true;
    r.degree_u = r.degree_v = patch.degree_u = patch.degree_v = chosen.degree > 0 ? chosen.degree : 1;
    r.held_out_residual_amd = chosen.held_out_rms / amd;
  }
  const int unknowns = (patch.degree_u + 1) * (patch.degree_v + 1);
  if (nb + ns < unknowns) {
    r.status = CavityStatus::TooFewPoints;
    r.detail = std::to_string(nb + ns) + " fitting points for " + std::to_string(unknowns) + " control points";
    return false;
  }
  const PatchFitResult fit = fitBezierPatch(patch.degree_u, patch.degree_v, uv, targets, weights, g.frame);
  if (!fit.ok) {
    r.status = CavityStatus::FitFailed;
    r.detail = fit.error;
    return false;
  }
  fitted.patch = fit.patch;
  fitted.frame = g.frame;
  fitted.step = patch.sampling_step.resolve(amd);
  r.rms_residual_amd = fit.rms_residual / amd;
  return this->parameters_.method != BoundaryMethod::Robust ||
         detail::followsRim(fit.rms_residual, this->parameters_.max_fit_residual.resolve(amd), amd, "RMS residual", r);
}

template <typename PointT>
double
CavityFilling<PointT>::rimNormalJump(const detail::CavityGeometry& g, const FittedPatch& fitted) const
{
  // Where the patch meets the rim: at each rim point's own (u, v), which is where the
  // height field lies over it.
  const auto& cloud = *this->input_;
  std::vector<double> angles;
  for (pcl::index_t i : g.indices) {
    const PointT& p = cloud[ix(i)];
    if (!hasUsableNormal(p))
      continue;
    const Eigen::Vector3d local = fitted.toPatch(positionOf(p));
    const Eigen::Vector2d uv = fitted.domain.toUv(local.template head<2>());
    const PatchPoint at = fitted.patch.evaluateLocal(uv.x(), uv.y());
    if (at.normal.squaredNorm() == 0.0)
      continue;
    Eigen::Vector3d position, normal;
    fitted.toWorld(at.position, at.normal, position, normal);
    const double c = std::min(1.0, std::abs(normal.dot(normalOf(p).normalized())));
    angles.push_back(std::acos(c) * 180.0 / double(EIGEN_PI));
  }
  return angles.empty() ? std::numeric_limits<double>::quiet_NaN() : detail::median(angles);
}

template <typename PointT>
Eigen::Matrix2Xd
CavityFilling<PointT>::clipOutline(const Cavity& cavity,
                                   const detail::CavityGeometry& g,
                                   const FittedPatch& fitted,
                                   double amd,
                                   double& tolerance) const
{
  // The ordered outline when there is one (folds and bent blobs are not convex),
  // else the convex hull of the boundary (the paper's clip), in patch coordinates.
  const auto& cloud = *this->input_;
  tolerance = 0.0;
  const bool ordered = this->parameters_.method == BoundaryMethod::Robust && cavity.ordered_outline &&
                       cavity.polyline.size() >= 3;
  const pcl::Indices ring = ordered ? finiteIndices(cloud, &cavity.polyline) : g.indices;
  Eigen::Matrix2Xd xy(2, static_cast<Eigen::Index>(ring.size()));
  for (std::size_t k = 0; k < ring.size(); ++k)
    xy.col(static_cast<Eigen::Index>(k)) = fitted.toPatch(positionOf(cloud[ix(ring[k])])).template head<2>();
  if (ordered) {
    // The walk follows one line of a rim band a few points wide; siftSamples trims
    // what reaches over the band onto measured surface.
    tolerance = 2.0 * amd;
    return xy;
  }
  const std::vector<int> hull = convexHull2d(xy);
  Eigen::Matrix2Xd outline(2, static_cast<Eigen::Index>(hull.size()));
  for (std::size_t k = 0; k < hull.size(); ++k)
    outline.col(static_cast<Eigen::Index>(k)) = xy.col(hull[k]);
  return outline;
}

template <typename PointT>
double
CavityFilling<PointT>::siftSamples(const PatchSamples& samples,
                                   const FittedPatch& fitted,
                                   const pcl::search::Search<PointT>& search,
                                   double amd,
                                   std::vector<Sample>& kept) const
{
  // Each sample in world coordinates; it counts as empty when no input point lies
  // within 1 AMD nor within the nearest point's own spacing (in a region sampled more
  // sparsely than the AMD a sample farther than 1 AMD from the scan is no hole). The
  // robust method also drops the samples that lie on measured surface.
  const auto& cloud = *this->input_;
  const bool robust = this->parameters_.method == BoundaryMethod::Robust;
  const double clearance = robust ? this->parameters_.min_sample_clearance : 0.0;
  const double amd2 = amd * amd;
  pcl::Indices nn;
  std::vector<float> d2;
  Eigen::Matrix2Xd offsets;
  std::vector<double> angles;
  std::unordered_map<std::size_t, double> spacing_of; // squared; -1: no second point
  std::size_t empty = 0;
  // Consecutive samples are neighbours: the previous one's distance to the scan, less
  // the step, bounds this one's, and the grid then skips the cells it knows empty.
  const auto* grid = dynamic_cast<const GridSearch<PointT>*>(&search);
  Eigen::Vector3d previous = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double previous_gap = 0.0;
  kept.clear();
  kept.reserve(static_cast<std::size_t>(samples.positions.cols()));
  for (Eigen::Index k = 0; k < samples.positions.cols(); ++k) {
    Eigen::Vector3d p, n;
    fitted.toWorld(samples.positions.col(k), samples.normals.col(k), p, n);
    Sample s;
    s.position = p.cast<float>();
    s.normal = n.cast<float>();
    // A patch blown up by extreme parameters (uv_margin 1e300) gives infinite samples:
    // they never reach the k-d tree, whose FLANN backend asserts on them, nor the output.
    if (!s.position.allFinite() || s.position.cwiseAbs().maxCoeff() > kMaxCoordinate)
      continue;
    PointT query;
    query.getVector3fMap() = s.position;
    // The searches see the float position: the step between those, less a margin for
    // float distances at these coordinates.
    const Eigen::Vector3d at = s.position.template cast<double>();
    const double slack = 8.0 * double(std::numeric_limits<float>::epsilon()) *
                         (at.cwiseAbs().maxCoeff() + previous_gap);
    const double at_least = previous_gap - (at - previous).norm() - slack; // NaN at first
    const int found = grid && at_least > 0.0 ? grid->nearestKSearchBeyond(query, 1, at_least, nn, d2)
                                             : search.nearestKSearch(query, 1, nn, d2);
    previous = at;
    previous_gap = 0.0;
    if (found < 1) {
      ++empty;
      kept.push_back(s);
      continue;
    }
    const double gap2 = double(d2[0]);
    previous_gap = std::sqrt(gap2);
    if (gap2 <= amd2 && clearance <= 0.0) {
      kept.push_back(s);
      continue;
    }
    const std::size_t nearest = ix(nn[0]);
    // Neighbouring samples share their nearest point: its spacing is looked up once.
    auto known = spacing_of.find(nearest);
    if (known == spacing_of.end()) {
      const bool has_second = search.nearestKSearch(cloud[nearest], 2, nn, d2) >= 2;
      known = spacing_of.emplace(nearest, has_second ? double(d2[1]) : -1.0).first;
    }
    const bool spaced = known->second >= 0.0;
    const double spacing2 = spaced ? known->second : 0.0;
    if (gap2 > amd2 && (!spaced || gap2 > spacing2))
      ++empty;
    if (!robust || !detail::onMeasuredSurface(cloud, search, p, n, gap2, spacing2, rim_maps_.get(), nearest, clearance,
                                              nn, d2, offsets, angles))
      kept.push_back(s);
  }
  return samples.positions.cols() ? double(empty) / double(samples.positions.cols()) : 0.0;
}

template <typename PointT>
typename CavityFilling<PointT>::Fill
CavityFilling<PointT>::fillCavity(const Cavity& cavity, const pcl::search::Search<PointT>& search, double amd) const
{
  const auto& cloud = *this->input_;
  Fill fill;
  CavityReport& r = fill.report;
  r.id = cavity.id;
  r.closed = cavity.closed;
  r.kind = cavity.kind;
  r.kind_reason = cavity.reason;
  const pcl::Indices boundary = finiteIndices(cloud, &cavity.boundary);
  r.boundary_points = boundary.size();
  if (boundary.size() < 3) {
    r.status = CavityStatus::TooFewPoints;
    r.detail = "fewer than 3 finite boundary points";
    return fill;
  }

  // 1. Frame, outline and size of the cavity; per-cavity parameters.
  const detail::CavityGeometry g = detail::cavityGeometry(cloud, boundary,
                                                          this->parameters_.method == BoundaryMethod::Robust);
  r.centroid = g.frame.origin;
  const Eigen::Matrix2Xd xy = g.local.topRows<2>();
  const std::vector<int> hull_ids = convexHull2d(xy);
  for (std::size_t a = 0; a < hull_ids.size(); ++a)
    for (std::size_t b = a + 1; b < hull_ids.size(); ++b)
      r.diameter = std::max(r.diameter, (g.world.col(hull_ids[a]) - g.world.col(hull_ids[b])).norm());
  PatchParameters patch = this->parameters_.patch;
  if (patch_override_)
    patch_override_(cavity, r.centroid, patch);
  r.degree_u = patch.degree_u;
  r.degree_v = patch.degree_v;

  // 2. The gate: only closed, small, height-field holes are filled.
  if (!passesGate(cavity, patch, g, hull_ids.size(), amd, r))
    return fill;

  // 3-4. The patch: fitted to the band round the rim, or the paper's way.
  FittedPatch fitted;
  const bool fitted_ok = this->parameters_.fit == FitMethod::Band ? fitBand(g, patch, search, amd, fitted, r)
                                                                  : fitPaper(g, patch, search, amd, fitted, r);
  if (!fitted_ok)
    return fill;
  r.rim_normal_jump_deg = rimNormalJump(g, fitted);

  // 5. Sample the patch inside the outline.
  double tolerance = 0.0;
  const Eigen::Matrix2Xd outline = clipOutline(cavity, g, fitted, amd, tolerance);
  const PatchSamples samples = samplePatchInPolygon(fitted.patch, fitted.domain, outline, fitted.step, tolerance);
  if (samples.positions.cols() == 0) {
    r.status = CavityStatus::NoSamples;
    r.detail = "no patch sample inside the cavity outline";
    return fill;
  }

  // 6. The emptiness gate, and the samples that lie in the hole.
  const double empty_fraction = siftSamples(samples, fitted, search, amd, fill.samples);
  if (empty_fraction < this->parameters_.min_empty_fraction) {
    fill.samples.clear();
    r.status = CavityStatus::Covered;
    r.detail = "only " + std::to_string(100.0 * empty_fraction) + " % of the outline is unsampled: not a hole";
    return fill;
  }
  if (fill.samples.empty()) {
    r.status = CavityStatus::NoSamples;
    r.detail = "every patch sample lies on measured surface";
    return fill;
  }

  if constexpr (pcl::traits::has_color_v<PointT>) {
    for (pcl::index_t i : boundary)
      fill.colour += cloud[ix(i)].getRGBVector3i().template cast<float>();
    fill.colour /= float(boundary.size());
  }
  r.points_added = fill.samples.size();
  r.status = CavityStatus::Filled;
  return fill;
}

template <typename PointT>
void
CavityFilling<PointT>::findCavities(const SearchPtr& search)
{
  const auto boundary = std::make_shared<pcl::Indices>();
  if (this->parameters_.method == BoundaryMethod::Robust) {
    if (given_boundary_ && given_maps_) {
      *boundary = *given_boundary_;
      rim_maps_ = given_maps_;
    }
    else {
      if (given_boundary_)
        PCL_WARN("[crass::%s::applyFilter] Boundary points were given without their rim maps; "
                 "running the robust selection.\n",
                 this->getClassName().c_str());
      RobustBoundarySelection<PointT> selection;
      selection.setInputCloud(this->input_);
      selection.setIndices(this->indices_);
      selection.setParameters(this->parameters_.robust);
      selection.setSearchMethod(search);
      selection.setNumberOfThreads(this->threads_);
      selection.filter(*boundary);
      rim_maps_ = selection.getMaps();
    }
    wedge_angles_ = rim_maps_->gap_angle;
    LoopExtraction<PointT> loops;
    loops.setInputCloud(this->input_);
    loops.setIndices(boundary);
    loops.setRimMaps(rim_maps_);
    loops.setParameters(this->parameters_.loops);
    loops.setNumberOfThreads(this->threads_);
    loops.extract(cavities_);
  }
  else {
    if (given_boundary_) {
      *boundary = *given_boundary_;
    }
    else {
      BoundarySelection<PointT> selection;
      selection.setInputCloud(this->input_);
      selection.setIndices(this->indices_);
      selection.setParameters(this->parameters_.boundary);
      selection.setAmd(this->resolved_amd_);
      selection.setSearchMethod(search);
      selection.setNumberOfThreads(this->threads_);
      selection.filter(*boundary);
      wedge_angles_ = selection.getWedgeAngles();
      centroid_offsets_ = selection.getCentroidOffsets();
    }
    CavityExtraction<PointT> extraction;
    extraction.setInputCloud(this->input_);
    extraction.setIndices(boundary);
    extraction.setParameters(this->parameters_.extraction);
    extraction.setAmd(this->resolved_amd_);
    extraction.setNumberOfThreads(this->threads_);
    extraction.extract(cavities_);
  }
  boundary_indices_ = *boundary;
}

template <typename PointT>
void
CavityFilling<PointT>::applyFilter(PointCloud& output)
{
  report_.clear();
  cavities_.clear();
  boundary_indices_.clear();
  added_indices_.clear();
  labels_.clear();
  wedge_angles_.clear();
  centroid_offsets_.clear();
  rim_maps_.reset();
  this->resolved_amd_ = 0.0;

  const auto& cloud = *this->input_;
  // Whatever happens below, the output starts as the unchanged input.
  output = cloud;
  labels_.assign(cloud.size(), -1);
  if (!acceptCloud(cloud, *this->indices_, this->getClassName()))
    return;
  if (given_cavities_)
    for (std::size_t c = 0; c < given_cavities_->size(); ++c) {
      const Cavity& cavity = (*given_cavities_)[c];
      const std::string name = "cavity " + std::to_string(c);
      std::string problem = indicesProblem(cloud, cavity.boundary, name + "'s boundary");
      if (problem.empty())
        problem = indicesProblem(cloud, cavity.polyline, name + "'s polyline");
      if (!acceptInput(problem, this->getClassName()))
        return;
    }
  if (given_boundary_ &&
      !acceptInput(indicesProblem(cloud, *given_boundary_, "the boundary indices"), this->getClassName()))
    return;
  if (given_maps_ && given_maps_->size() != cloud.size() &&
      !acceptInput("the rim maps hold " + std::to_string(given_maps_->size()) + " points, the cloud " +
                       std::to_string(cloud.size()),
                   this->getClassName()))
    return;
  const pcl::Indices finite = finiteIndices(cloud);
  if (!acceptFiniteCount(finite.size(), 10, this->getClassName()))
    return;
  if (!acceptInput(normalsProblem(cloud, finite), this->getClassName()))
    return;
  if (finite.size() < cloud.size())
    PCL_WARN("[crass::%s::applyFilter] Ignoring %zu non-finite points (kept in the output).\n",
             this->getClassName().c_str(), cloud.size() - finite.size());

  const SearchPtr search = this->resolveSearchAndAmd(this->input_, &finite);
  if (!this->acceptAmd(this->getClassName()))
    return;

  if (given_cavities_)
    cavities_ = *given_cavities_;
  else
    findCavities(search);
  if (cavities_.empty()) {
    PCL_WARN("[crass::%s::applyFilter] No cavities found; output equals input.\n", this->getClassName().c_str());
    return;
  }

  std::vector<Fill> fills(cavities_.size());
  const int count = static_cast<int>(cavities_.size());
  // Each cavity is independent; results land in their own slot, so the output does
  // not depend on the thread count.
  std::size_t done = 0;
  ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1) num_threads(resolveThreads(this->threads_))
  for (int c = 0; c < count; ++c) {
    errors.run([&] {
      fills[ix(c)] = fillCavity(cavities_[ix(c)], *search, this->resolved_amd_);
      if (progress_) {
#pragma omp critical(crass_cavity_filling_progress)
        progress_(++done, cavities_.size());
      }
    });
  }
  errors.rethrow();

  std::size_t added = 0;
  for (const Fill& f : fills)
    added += f.samples.size();
  output.reserve(cloud.size() + added);
  labels_.reserve(cloud.size() + added);
  added_indices_.reserve(added);
  for (const Fill& f : fills) {
    report_.push_back(f.report);
    for (const Sample& s : f.samples) {
      PointT p;
      p.getVector3fMap() = s.position;
      if constexpr (pcl::traits::has_normal_v<PointT>) {
        p.normal_x = s.normal.x();
        p.normal_y = s.normal.y();
        p.normal_z = s.normal.z();
        p.curvature = 0.0f;
      }
      if constexpr (pcl::traits::has_color_v<PointT>) {
        p.r = static_cast<std::uint8_t>(std::lround(f.colour.x()));
        p.g = static_cast<std::uint8_t>(std::lround(f.colour.y()));
        p.b = static_cast<std::uint8_t>(std::lround(f.colour.z()));
        p.a = 255;
      }
      added_indices_.push_back(static_cast<pcl::index_t>(output.size()));
      output.push_back(p);
      labels_.push_back(f.report.id);
    }
  }
  output.width = static_cast<std::uint32_t>(output.size());
  output.height = 1;
}

} // namespace crass
