#pragma once

#include <crass/core/plane_fit.h>
#include <crass/core/tangent_gap.h>
#include <crass/filters/input_checks.h>
#include <crass/filters/local_plane.h>
#include <crass/filters/neighbour_table.h>
#include <crass/filters/point_access.h>
#include <crass/filters/robust_boundary_selection.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crass {

namespace detail {

/// The tangent-plane measurements of one point from its neighbours.
struct RimMeasure {
  double gap = 2.0 * EIGEN_PI;
  double empty_circle = std::numeric_limits<double>::infinity(); // cloud units
  Eigen::Vector3d void_direction = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  /// Spacing from the density of the neighbours: sqrt(area they cover / count), the
  /// area being the disc sector of their largest in-plane distance outside the gap
  /// (so a rim point, whose neighbours fill half a disc, gets the interior's value).
  double density_spacing = 0.0;
};

/// Gap, void direction and empty circle of `self` from `count` neighbours.
template <typename PointT>
RimMeasure
measureRim(const pcl::PointCloud<PointT>& cloud,
           pcl::index_t self,
           const pcl::index_t* neighbours,
           std::size_t count,
           Eigen::Matrix2Xd& offsets,
           std::vector<double>& scratch)
{
  RimMeasure m;
  const PointT& pt = cloud[ix(self)];
  const Eigen::Vector3d p = positionOf(pt);
  Eigen::Vector3d n;
  if (hasUsableNormal(pt)) {
    n = normalOf(pt).normalized();
  }
  else
    n = localMoments(cloud, self, neighbours, count).plane().normal();
  m.normal = n;
  // Any right-handed basis of the tangent plane will do.
  const Eigen::Matrix<double, 3, 2> tangent = tangentBasis(n);
  const Eigen::Vector3d ex = tangent.col(0);
  const Eigen::Vector3d ey = tangent.col(1);
  offsets.resize(2, static_cast<Eigen::Index>(count));
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d d = positionOf(cloud[ix(neighbours[k])]) - p;
    offsets.col(static_cast<Eigen::Index>(k)) = Eigen::Vector2d(d.dot(ex), d.dot(ey));
  }
  if (count < 3)
    return m; // nothing closes the fan: a rim point, direction unknown
  const TangentGap gap = largestTangentGap(offsets, scratch);
  m.gap = gap.angle;
  const double reach2 = offsets.colwise().squaredNorm().maxCoeff();
  constexpr double two_pi = 2.0 * EIGEN_PI; // in double (EIGEN_PI is a long double)
  m.density_spacing = std::sqrt(0.5 * (two_pi - gap.angle) * reach2 / double(count));
  m.void_direction = gap.bisector.x() * ex + gap.bisector.y() * ey;
  m.empty_circle = emptyCircleRadius(offsets, gap.bisector);
  return m;
}

} // namespace detail

template <typename PointT>
void
RobustBoundarySelection<PointT>::applyFilter(pcl::Indices& indices)
{
  indices.clear();
  this->removed_indices_->clear();
  const auto& cloud = *this->input_;
  RimMaps& maps = *maps_;
  maps.reset(cloud.size());
  const Parameters& par = this->parameters_;
  if (!acceptCloud(cloud, *this->indices_, this->getClassName()))
    return;
  if (par.neighbours < 3 || par.spacing_neighbours < 0 || !(par.hysteresis_radius >= 0.0)) {
    PCL_ERROR("[crass::%s::applyFilter] Invalid parameters: neighbours must be >= 3, "
              "spacing_neighbours >= 0, hysteresis_radius >= 0.\n",
              this->getClassName().c_str());
    this->removed_indices_->assign(this->indices_->begin(), this->indices_->end());
    if (this->negative_)
      indices = *this->indices_;
    return;
  }
  const pcl::Indices& query = *this->indices_;
  const std::size_t k = static_cast<std::size_t>(par.neighbours);
  const int n = static_cast<int>(query.size());
  const int threads = resolveThreads(this->threads_);
  // Pass 1: the k nearest other points of every query point, kept for the passes
  // below (-1 pads short lists); a table handed in (from normal estimation) serves
  // when it covers these queries.
  std::shared_ptr<const NeighbourTable> table = table_;
  if (!table || table->k < k || table->queries != query) {
    const SearchPtr search = this->searchFor(this->input_);
    table = std::make_shared<NeighbourTable>(nearestNeighbourTable(cloud, query, *search, k, threads));
  }
  const std::size_t stride = table->k;
  const std::vector<pcl::index_t>& knn = table->index;
  std::vector<std::uint32_t> found(query.size());
  for (std::size_t q = 0; q < query.size(); ++q)
    found[q] = std::min<std::uint32_t>(table->count[q], static_cast<std::uint32_t>(k));
  ParallelErrors errors;

  // Pass 2: tangent-plane gap, void direction, empty circle and density spacing.
  std::vector<float> circle_length(cloud.size(), std::numeric_limits<float>::quiet_NaN());
  std::vector<float> raw_spacing(cloud.size(), std::numeric_limits<float>::quiet_NaN());
#pragma omp parallel num_threads(threads)
  {
    Eigen::Matrix2Xd offsets;
    std::vector<double> scratch;
#pragma omp for schedule(dynamic, 1024)
    for (int q = 0; q < n; ++q) {
      errors.run([&] {
        const std::size_t qs = ix(q);
        const pcl::index_t idx = query[qs];
        if (!pcl::isXYZFinite(cloud[ix(idx)]))
          return;
        const detail::RimMeasure m = detail::measureRim(cloud, idx, &knn[qs * stride], found[qs], offsets, scratch);
        const std::size_t i = ix(idx);
        maps.gap_angle[i] = static_cast<float>(m.gap);
        maps.void_direction[i] = m.void_direction.cast<float>();
        maps.surface_normal[i] = m.normal.cast<float>();
        circle_length[i] = static_cast<float>(m.empty_circle);
        raw_spacing[i] = static_cast<float>(m.density_spacing);
      });
    }
  }
  errors.rethrow();

  // Pass 3: the local spacing h (median of the density spacings of the point and its
  // nearest neighbours), the empty circle in h, strong and weak points.
  const std::size_t ks = static_cast<std::size_t>(par.spacing_neighbours);
  std::vector<std::uint8_t> level(query.size(), 0);
#pragma omp parallel num_threads(threads)
  {
    std::vector<float> values;
#pragma omp for schedule(dynamic, 1024)
    for (int q = 0; q < n; ++q) {
      errors.run([&] {
        const std::size_t qs = ix(q);
        const std::size_t i = ix(query[qs]);
        if (!pcl::isXYZFinite(cloud[i]))
          return;
        const std::size_t count = found[qs];
        values.clear();
        const auto add = [&](float v) {
          if (v > 0.0f)
            values.push_back(v);
        };
        add(raw_spacing[i]);
        for (std::size_t j = 0; j < std::min(ks, count); ++j)
          add(raw_spacing[ix(knn[qs * stride + j])]);
        double h = 0.0;
        if (!values.empty()) {
          std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2),
                           values.end());
          h = values[values.size() / 2];
        }
        const double gap = maps.gap_angle[i];
        const double circle = h > 0.0 ? double(circle_length[i]) / h : std::numeric_limits<double>::infinity();
        maps.local_spacing[i] = static_cast<float>(h);
        maps.empty_circle[i] = static_cast<float>(circle);
        if (count < 3 || (gap >= par.strong_gap_angle && circle >= par.strong_empty_circle))
          level[qs] = 2;
        else if (gap >= par.weak_gap_angle && circle >= par.weak_empty_circle)
          level[qs] = 1;
      });
    }
  }
  errors.rethrow();

  // Pass 3, hysteresis: weak points reached from a strong one through weak points
  // within hysteresis_radius h. The neighbour lists hold input indices; map them
  // back to query slots.
  std::vector<pcl::index_t> slot(cloud.size(), -1);
  for (std::size_t q = 0; q < query.size(); ++q)
    slot[ix(query[q])] = static_cast<pcl::index_t>(q);
  std::vector<std::size_t> frontier;
  for (std::size_t q = 0; q < query.size(); ++q)
    if (level[q] == 2)
      frontier.push_back(q);
  std::vector<std::uint8_t> kept(query.size(), 0);
  for (std::size_t q : frontier)
    kept[q] = 1;
  while (!frontier.empty()) {
    const std::size_t q = frontier.back();
    frontier.pop_back();
    const std::size_t i = ix(query[q]);
    const Eigen::Vector3d p = positionOf(cloud[i]);
    const double reach = par.hysteresis_radius * double(maps.local_spacing[i]);
    for (std::size_t j = 0; j < found[q]; ++j) {
      const pcl::index_t nb = knn[q * stride + j];
      const pcl::index_t s = slot[ix(nb)];
      if (s < 0 || kept[ix(s)] || level[ix(s)] != 1)
        continue;
      if ((positionOf(cloud[ix(nb)]) - p).norm() > reach)
        continue;
      kept[ix(s)] = 1;
      frontier.push_back(ix(s));
    }
  }

  indices.reserve(query.size());
  for (std::size_t q = 0; q < query.size(); ++q) {
    const std::size_t i = ix(query[q]);
    if (kept[q])
      maps.strength[i] = static_cast<std::uint8_t>(level[q] == 2 ? RimStrength::Strong : RimStrength::Weak);
    if ((kept[q] != 0) != this->negative_)
      indices.push_back(query[q]);
    else if (this->extract_removed_indices_)
      this->removed_indices_->push_back(query[q]);
  }
}

} // namespace crass
