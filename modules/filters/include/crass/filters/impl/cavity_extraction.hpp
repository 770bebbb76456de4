#pragma once

#include <crass/core/plane_fit.h>
#include <crass/core/wedge_angle.h>
#include <crass/filters/cavity_extraction.h>
#include <crass/filters/impl/amd_estimation.hpp>
#include <crass/filters/input_checks.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <pcl/console/print.h>

#include <cmath>
#include <deque>

namespace crass {

namespace detail {

/// The angle at `end` between the directions to `previous` and to `candidate`.
inline double
turnAngle(const Eigen::Vector3d& previous, const Eigen::Vector3d& end, const Eigen::Vector3d& candidate)
{
  const Eigen::Vector3d a = previous - end;
  const Eigen::Vector3d b = candidate - end;
  const double denom = a.norm() * b.norm();
  if (denom <= 0.0)
    return 0.0;
  return std::acos(std::clamp(a.dot(b) / denom, -1.0, 1.0));
}

/// True when the points, seen from their centroid in their best-fit plane, leave no
/// angular gap wider than `max_gap`: the band goes all the way round a hole even if
/// the polyline growth stopped before its ends met.
template <typename PointT>
bool
surroundsCentroid(const pcl::PointCloud<PointT>& cloud, const pcl::Indices& points, double max_gap)
{
  if (points.size() < 3)
    return false;
  Eigen::Matrix3Xd xyz(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k)
    xyz.col(static_cast<Eigen::Index>(k)) = positionOf(cloud[ix(points[k])]);
  const Plane plane = fitPlane(xyz);
  const Eigen::Matrix2Xd offsets = plane.axes.leftCols<2>().transpose() * (xyz.colwise() - plane.centroid);
  return maxWedgeAngle(offsets) <= max_gap;
}

} // namespace detail

template <typename PointT>
void
CavityExtraction<PointT>::extract(std::vector<Cavity>& cavities)
{
  cavities.clear();
  this->resolved_amd_ = 0.0;
  if (!this->initCompute())
    return;
  const auto& cloud = *this->input_;
  if (!acceptInput(inputProblem(*this->input_, *this->indices_), "CavityExtraction")) {
    this->deinitCompute();
    return;
  }
  const pcl::Indices boundary = finiteIndices(cloud, this->indices_.get());
  if (boundary.size() < 2) {
    this->deinitCompute();
    return;
  }

  this->resolveAmd(this->input_);
  if (!this->acceptAmd("CavityExtraction")) {
    this->deinitCompute();
    return;
  }
  const double d_max = this->parameters_.max_extension_distance.resolve(this->resolved_amd_);
  const double phi = this->parameters_.forbidden_direction_angle;
  const double absorb = this->parameters_.absorb_distance.resolve(this->resolved_amd_);

  // Neighbour lists among the boundary points, searched once and in parallel (the
  // growth below is sequential and only reads them). Sorted by distance.
  const double reach = std::max(d_max, absorb);
  const float d_max2 = static_cast<float>(d_max * d_max);
  const float absorb2 = static_cast<float>(absorb * absorb);
  const auto search = makeSearch<PointT>(this->input_, boundary);
  std::vector<pcl::index_t> slot(cloud.size(), -1);
  for (std::size_t k = 0; k < boundary.size(); ++k)
    slot[ix(boundary[k])] = static_cast<pcl::index_t>(k);
  std::vector<pcl::Indices> near_ids(boundary.size());
  std::vector<std::vector<float>> near_d2(boundary.size());
  const int count = static_cast<int>(boundary.size());
  ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 256) num_threads(resolveThreads(this->threads_))
  for (int k = 0; k < count; ++k) {
    errors.run([&] { search->radiusSearch(cloud[ix(boundary[ix(k)])], reach, near_ids[ix(k)], near_d2[ix(k)]); });
  }
  errors.rethrow();
  const auto neighbours = [&](pcl::index_t i) -> std::size_t { return ix(slot[ix(i)]); };

  std::vector<unsigned char> free(cloud.size(), 0);
  for (pcl::index_t i : boundary)
    free[ix(i)] = 1;
  const auto pos = [&](pcl::index_t i) { return positionOf(cloud[ix(i)]); };

  int next_id = 0;
  for (pcl::index_t seed : boundary) {
    if (!free[ix(seed)])
      continue;
    const std::size_t ks = neighbours(seed);
    pcl::index_t partner = -1;
    for (std::size_t k = 0; k < near_ids[ks].size() && near_d2[ks][k] <= d_max2; ++k) {
      const pcl::index_t j = near_ids[ks][k];
      if (j != seed && free[ix(j)]) {
        partner = j;
        break;
      }
    }
    if (partner < 0)
      continue; // isolated: stays free, may still be absorbed by a later polyline

    std::deque<pcl::index_t> line{seed, partner};
    free[ix(seed)] = free[ix(partner)] = 0;
    double path_length = (pos(seed) - pos(partner)).norm();
    bool closed = false;

    // Grows one end; returns false when it cannot. Sets `closed` when the nearest
    // admissible neighbour of the end is the other end of a long enough polyline.
    const auto grow = [&](bool at_back) {
      const pcl::index_t end = at_back ? line.back() : line.front();
      const pcl::index_t previous = at_back ? line[line.size() - 2] : line[1];
      const pcl::index_t other = at_back ? line.front() : line.back();
      const Eigen::Vector3d p_end = pos(end);
      const Eigen::Vector3d p_prev = pos(previous);
      const std::size_t ke = neighbours(end);
      const pcl::Indices& nn = near_ids[ke];
      const std::vector<float>& d2 = near_d2[ke];
      for (std::size_t k = 0; k < nn.size() && d2[k] <= d_max2; ++k) {
        const pcl::index_t j = nn[k];
        const bool is_other = j == other && line.size() >= 6 && path_length > 3.0 * std::sqrt(double(d2[k]));
        if (!is_other && !free[ix(j)])
          continue;
        const Eigen::Vector3d p_j = pos(j);
        if (detail::turnAngle(p_prev, p_end, p_j) <= phi)
          continue;
        if (is_other) {
          closed = true;
          return false;
        }
        free[ix(j)] = 0;
        path_length += (p_j - p_end).norm();
        if (at_back)
          line.push_back(j);
        else
          line.push_front(j);
        return true;
      }
      return false;
    };
    bool back_open = true, front_open = true;
    while ((back_open || front_open) && !closed) {
      if (back_open)
        back_open = grow(true);
      if (front_open && !closed)
        front_open = grow(false);
    }
    if (!closed)
      closed = line.size() >= 3 && (pos(line.front()) - pos(line.back())).norm() <= d_max;

    Cavity cavity;
    cavity.polyline.assign(line.begin(), line.end());
    cavity.boundary = cavity.polyline;
    cavity.closed = closed;
    // The strip: free boundary points within absorb_distance of the cavity, grown
    // from the polyline through the points already absorbed (a rim is a band several
    // points wide, and a rim the growth left in pieces is one band all the same).
    for (std::size_t next = 0; next < cavity.boundary.size(); ++next) {
      const std::size_t ki = neighbours(cavity.boundary[next]);
      for (std::size_t k = 0; k < near_ids[ki].size() && near_d2[ki][k] <= absorb2; ++k)
        if (const pcl::index_t j = near_ids[ki][k]; free[ix(j)]) {
          free[ix(j)] = 0;
          cavity.boundary.push_back(j);
        }
    }
    if (cavity.boundary.size() < this->parameters_.min_cavity_points)
      continue;
    if (!cavity.closed)
      cavity.closed = detail::surroundsCentroid(cloud, cavity.boundary, this->parameters_.max_closure_gap);
    cavity.id = next_id++;
    cavities.push_back(std::move(cavity));
  }
  this->deinitCompute();
}

template <typename PointT>
void
CavityExtraction<PointT>::extract(std::vector<pcl::PointIndices>& cavities)
{
  std::vector<Cavity> found;
  extract(found);
  cavities = toPointIndices(found);
}

} // namespace crass
