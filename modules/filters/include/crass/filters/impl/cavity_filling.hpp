#pragma once

#include <crass/core/bernstein.h>
#include <crass/core/convex_hull.h>
#include <crass/core/degree_selection.h>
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
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>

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
    const PointT& p = cloud[static_cast<std::size_t>(boundary[static_cast<std::size_t>(k)])];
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
    offsets.col(k) =
        tangent.transpose() * (positionOf(cloud[static_cast<std::size_t>(nn[static_cast<std::size_t>(k)])]) - p);
  return largestTangentGap(offsets, angles).angle < 0.5 * EIGEN_PI;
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
  if (g.normals > 0) {
    const auto& cloud = *this->input_;
    const double cos_max = std::cos(this->parameters_.max_boundary_normal_angle);
    const Eigen::Vector3d z = g.frame.axes.col(2);
    std::size_t aligned = 0;
    for (pcl::index_t i : g.indices) {
      const PointT& p = cloud[static_cast<std::size_t>(i)];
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
    if (search.nearestKSearch(query, 1, nn, d2) < 1)
      continue;
    search.radiusSearch(query, std::sqrt(double(d2[0])) + 2.0 * amd, nn, d2);
    bool found = false;
    LocalOffset best_offset;
    Eigen::Vector3d best = Eigen::Vector3d::Zero();
    for (pcl::index_t j : nn) {
      const Eigen::Vector3d q = g.frame.toLocal(positionOf(cloud[static_cast<std::size_t>(j)]));
      const LocalOffset offset{(q.head<2>() - border.col(k)).norm(), std::abs(q.z())};
      if (!found || privilegedCloser(offset, best_offset, kPrivilegeRatio)) {
        best_offset = offset;
        best = q;
        found = true;
      }
    }
    if (found)
      surrounding.push_back(best);
  }
  return surrounding;
}

template <typename PointT>
Eigen::Matrix2Xd
CavityFilling<PointT>::clipOutline(const Cavity& cavity,
                                   const detail::CavityGeometry& g,
                                   const std::vector<int>& hull_ids,
                                   double amd,
                                   double& tolerance) const
{
  // The ordered outline when there is one (folds and bent blobs are not convex),
  // else the convex hull of the projected boundary (the paper's clip).
  const auto& cloud = *this->input_;
  Eigen::Matrix2Xd outline;
  tolerance = 0.0;
  if (this->parameters_.method == BoundaryMethod::Robust && cavity.ordered_outline && cavity.polyline.size() >= 3) {
    const pcl::Indices ring = finiteIndices(cloud, &cavity.polyline);
    outline.resize(2, static_cast<Eigen::Index>(ring.size()));
    for (std::size_t k = 0; k < ring.size(); ++k)
      outline.col(static_cast<Eigen::Index>(k)) =
          g.frame.toLocal(positionOf(cloud[static_cast<std::size_t>(ring[k])])).template head<2>();
    // The walk follows one line of a rim band a few points wide; siftSamples trims
    // what reaches over the band onto measured surface.
    tolerance = 2.0 * amd;
    return outline;
  }
  outline.resize(2, static_cast<Eigen::Index>(hull_ids.size()));
  for (std::size_t k = 0; k < hull_ids.size(); ++k)
    outline.col(static_cast<Eigen::Index>(k)) = g.local.col(hull_ids[k]).template head<2>();
  return outline;
}

template <typename PointT>
double
CavityFilling<PointT>::siftSamples(const PatchSamples& samples,
                                   const detail::CavityGeometry& g,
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
  const Eigen::Vector3d z = g.frame.axes.col(2);
  pcl::Indices nn;
  std::vector<float> d2;
  Eigen::Matrix2Xd offsets;
  std::vector<double> angles;
  std::size_t empty = 0;
  kept.clear();
  kept.reserve(static_cast<std::size_t>(samples.positions.cols()));
  for (Eigen::Index k = 0; k < samples.positions.cols(); ++k) {
    const Eigen::Vector3d p = g.frame.toWorld(samples.positions.col(k));
    Eigen::Vector3d n = g.frame.directionToWorld(samples.normals.col(k));
    if (n.dot(z) < 0.0)
      n = -n;
    Sample s;
    s.position = p.cast<float>();
    s.normal = n.cast<float>();
    PointT query;
    query.getVector3fMap() = s.position;
    if (search.nearestKSearch(query, 1, nn, d2) < 1) {
      ++empty;
      kept.push_back(s);
      continue;
    }
    const double gap2 = double(d2[0]);
    if (gap2 <= amd2 && clearance <= 0.0) {
      kept.push_back(s);
      continue;
    }
    const std::size_t nearest = static_cast<std::size_t>(nn[0]);
    const bool spaced = search.nearestKSearch(cloud[nearest], 2, nn, d2) >= 2;
    const double spacing2 = spaced ? double(d2[1]) : 0.0;
    if (gap2 > amd2 && (!spaced || gap2 > spacing2))
      ++empty;
    if (!robust || !detail::onMeasuredSurface(cloud, search, p, n, gap2, spacing2, rim_maps_.get(), nearest,
                                              clearance, nn, d2, offsets, angles))
      kept.push_back(s);
  }
  return samples.positions.cols() ? double(empty) / double(samples.positions.cols()) : 0.0;
}

template <typename PointT>
typename CavityFilling<PointT>::Fill
CavityFilling<PointT>::fillCavity(const Cavity& cavity,
                                  const pcl::search::Search<PointT>& search,
                                  double amd) const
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
  const detail::CavityGeometry g =
      detail::cavityGeometry(cloud, boundary, this->parameters_.method == BoundaryMethod::Robust);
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

  // 3. The (u,v) domain (bounding rectangle of the projected boundary, enlarged) and
  // the surrounding points on its border.
  UvDomain domain;
  {
    const Eigen::Vector2d lo = xy.rowwise().minCoeff();
    const Eigen::Vector2d hi = xy.rowwise().maxCoeff();
    const Eigen::Vector2d centre = 0.5 * (lo + hi);
    const Eigen::Vector2d half = 0.5 * (hi - lo) * (1.0 + patch.uv_margin);
    domain.min = centre - half;
    domain.max = centre + half;
  }
  const bool choose = patch.degree_u <= 0 || patch.degree_v <= 0;
  const int max_degree = std::clamp(patch.max_auto_degree, 1, kMaxBezierDegree);
  const int border_degree = choose ? max_degree : std::max(patch.degree_u, patch.degree_v);
  const std::vector<Eigen::Vector3d> surrounding =
      surroundingPoints(g, domain, std::max(8, (border_degree + 1) * (border_degree + 1)), search, amd);

  // 4. Weighted least squares over boundary (mu_b) and surrounding (mu_r) points.
  const Eigen::Index nb = g.local.cols();
  const Eigen::Index ns = static_cast<Eigen::Index>(surrounding.size());
  Eigen::Matrix3Xd targets(3, nb + ns);
  Eigen::VectorXd weights(nb + ns);
  targets.leftCols(nb) = g.local;
  weights.head(nb).setConstant(patch.boundary_weight);
  for (Eigen::Index k = 0; k < ns; ++k)
    targets.col(nb + k) = surrounding[static_cast<std::size_t>(k)];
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
      fold[static_cast<std::size_t>(k)] = std::min(11, static_cast<int>(a / (EIGEN_PI / 6.0))) % 4;
    }
    const DegreeChoice chosen = chooseDegreeByCrossValidation(uv, targets, weights, fold, 4, 1, max_degree);
    r.degree_chosen = true;
    r.degree_u = r.degree_v = patch.degree_u = patch.degree_v = chosen.degree > 0 ? chosen.degree : 1;
    r.held_out_residual_amd = chosen.held_out_rms / amd;
  }
  const int unknowns = (patch.degree_u + 1) * (patch.degree_v + 1);
  if (nb + ns < unknowns) {
    r.status = CavityStatus::TooFewPoints;
    r.detail = std::to_string(nb + ns) + " fitting points for " + std::to_string(unknowns) +
               " control points";
    return fill;
  }
  const PatchFitResult fit = fitBezierPatch(patch.degree_u, patch.degree_v, uv, targets, weights, g.frame);
  if (!fit.ok) {
    r.status = CavityStatus::FitFailed;
    r.detail = fit.error;
    return fill;
  }
  r.rms_residual_amd = fit.rms_residual / amd;
  if (this->parameters_.method == BoundaryMethod::Robust) {
    const double limit = this->parameters_.max_fit_residual.resolve(amd);
    if (fit.rms_residual > limit) {
      r.status = CavityStatus::FitFailed;
      r.detail = "RMS residual " + std::to_string(fit.rms_residual / amd) + " AMD above " +
                 std::to_string(limit / amd) + " AMD: the patch does not follow the rim";
      return fill;
    }
  }

  // 5. Sample the patch inside the outline.
  double tolerance = 0.0;
  const Eigen::Matrix2Xd outline = clipOutline(cavity, g, hull_ids, amd, tolerance);
  const PatchSamples samples =
      samplePatchInPolygon(fit.patch, domain, outline, patch.sampling_step.resolve(amd), tolerance);
  if (samples.positions.cols() == 0) {
    r.status = CavityStatus::NoSamples;
    r.detail = "no patch sample inside the cavity outline";
    return fill;
  }

  // 6. The emptiness gate, and the samples that lie in the hole.
  const double empty_fraction = siftSamples(samples, g, search, amd, fill.samples);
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
      fill.colour += cloud[static_cast<std::size_t>(i)].getRGBVector3i().template cast<float>();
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
  if (cloud.empty()) {
    PCL_ERROR("[crass::%s::applyFilter] The input cloud is empty.\n", this->getClassName().c_str());
    return;
  }
  const pcl::Indices finite = finiteIndices(cloud);
  if (finite.size() < 10) {
    PCL_ERROR("[crass::%s::applyFilter] The input cloud has %zu finite points; at least 10 "
              "are needed. Output left unchanged.\n",
              this->getClassName().c_str(), finite.size());
    return;
  }
  if (finite.size() < cloud.size())
    PCL_WARN("[crass::%s::applyFilter] Ignoring %zu non-finite points (kept in the output).\n",
             this->getClassName().c_str(), cloud.size() - finite.size());

  SearchPtr search = this->search_;
  if (!search)
    search = makeSearch<PointT>(this->input_, finite);
  this->resolved_amd_ = this->amd_ > 0.0 ? this->amd_ : estimateAmd(cloud, finite, *search, this->amd_parameters_);
  if (!(this->resolved_amd_ > 0.0)) {
    PCL_ERROR("[crass::%s::applyFilter] Cannot estimate the average minimum distance (all "
              "points duplicated?). Output left unchanged.\n",
              this->getClassName().c_str());
    return;
  }

  if (given_cavities_)
    cavities_ = *given_cavities_;
  else
    findCavities(search);
  if (cavities_.empty()) {
    PCL_WARN("[crass::%s::applyFilter] No cavities found; output equals input.\n",
             this->getClassName().c_str());
    return;
  }

  std::vector<Fill> fills(cavities_.size());
  const int count = static_cast<int>(cavities_.size());
  // Each cavity is independent; results land in their own slot, so the output does
  // not depend on the thread count.
  std::size_t done = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(resolveThreads(this->threads_))
  for (int c = 0; c < count; ++c) {
    fills[static_cast<std::size_t>(c)] = fillCavity(cavities_[static_cast<std::size_t>(c)], *search, this->resolved_amd_);
    if (progress_) {
#pragma omp critical(crass_cavity_filling_progress)
      progress_(++done, cavities_.size());
    }
  }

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
