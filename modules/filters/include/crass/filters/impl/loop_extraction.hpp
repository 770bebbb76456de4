#pragma once

#include <crass/core/plane_fit.h>
#include <crass/core/wedge_angle.h>
#include <crass/filters/input_checks.h>
#include <crass/filters/loop_extraction.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <pcl/console/print.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace crass {

namespace detail {

/// Union-find with path halving; the smaller index becomes the root, so components
/// are named by their first point whatever the order of the unions.
class DisjointSets {
public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }

  std::size_t
  find(std::size_t i)
  {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }

  void
  unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent_[std::max(a, b)] = std::min(a, b);
  }

private:
  std::vector<std::size_t> parent_;
};

/// One loop's points as slots into the boundary list, with their geometry.
struct LoopPoints {
  Eigen::Matrix3Xd position;
  Eigen::Matrix3Xd void_direction;
  Eigen::Matrix3Xd normal;
  std::vector<double> spacing;
};

/// Walks along the rim from `start` (a column of `loop`), stepping each time to the
/// forward point (within 60 degrees of the rim tangent normal x void) that advances
/// farthest along the tangent, within `reach` h. Points within one h of a visited
/// point are used up. Returns the visited columns; `closed` when the walk came back
/// to the start after going round.
inline std::vector<Eigen::Index>
walkRim(const LoopPoints& loop,
        const std::vector<std::vector<Eigen::Index>>& near,
        Eigen::Index start,
        double direction_sign,
        double reach,
        std::vector<unsigned char>& used,
        bool& closed)
{
  closed = false;
  std::vector<Eigen::Index> path{start};
  used[ix(start)] = 1;
  const auto tangentAt = [&](Eigen::Index c) -> Eigen::Vector3d {
    return loop.normal.col(c).cross(loop.void_direction.col(c));
  };
  Eigen::Vector3d heading = direction_sign * tangentAt(start);
  if (heading.squaredNorm() < 1e-12)
    return path;
  heading.normalize();
  double length = 0.0;
  Eigen::Index current = start;
  const Eigen::Vector3d p_start = loop.position.col(start);
  const std::size_t limit = static_cast<std::size_t>(loop.position.cols());
  while (path.size() <= limit) {
    const Eigen::Vector3d p = loop.position.col(current);
    const double h = loop.spacing[ix(current)];
    Eigen::Vector3d t = tangentAt(current);
    if (t.squaredNorm() < 1e-12)
      t = heading;
    t.normalize();
    if (t.dot(heading) < 0.0)
      t = -t;
    for (Eigen::Index j : near[ix(current)]) // used up around here
      if ((loop.position.col(j) - p).norm() <= h)
        used[ix(j)] = 1;
    if (path.size() >= 4 && length > 3.0 * reach * h && (p_start - p).norm() <= reach * h) {
      closed = true;
      return path;
    }
    Eigen::Index best = -1;
    double best_score = 0.0;
    for (Eigen::Index j : near[ix(current)]) {
      if (used[ix(j)])
        continue;
      const Eigen::Vector3d d = loop.position.col(j) - p;
      const double dist = d.norm();
      if (dist <= 0.0)
        continue;
      const double along = d.dot(t);
      if (along < 0.5 * dist)
        continue;
      const double score = along - 0.5 * std::sqrt(std::max(0.0, dist * dist - along * along));
      if (best < 0 || score > best_score) {
        best = j;
        best_score = score;
      }
    }
    if (best < 0)
      return path;
    const Eigen::Vector3d step = loop.position.col(best) - p;
    length += step.norm();
    heading = step.normalized();
    used[ix(best)] = 1;
    path.push_back(best);
    current = best;
  }
  return path;
}

} // namespace detail

template <typename PointT>
void
LoopExtraction<PointT>::extract(std::vector<Cavity>& cavities)
{
  cavities.clear();
  if (!this->initCompute())
    return;
  const auto& cloud = *this->input_;
  if (!acceptInput(inputProblem(*this->input_, *this->indices_), "LoopExtraction")) {
    this->deinitCompute();
    return;
  }
  if (!maps_ || maps_->size() != cloud.size()) {
    PCL_ERROR("[crass::LoopExtraction::extract] The rim maps are missing or do not match the "
              "input cloud (%zu maps for %zu points); run RobustBoundarySelection first.\n",
              maps_ ? maps_->size() : std::size_t(0), cloud.size());
    this->deinitCompute();
    return;
  }
  const RimMaps& maps = *maps_;
  const Parameters& par = this->parameters_;
  // Usable boundary points: finite, with a spacing and a void direction.
  pcl::Indices boundary;
  for (pcl::index_t i : finiteIndices(cloud, this->indices_.get())) {
    const std::size_t s = ix(i);
    if (maps.local_spacing[s] > 0.0f && maps.void_direction[s].squaredNorm() > 0.5f)
      boundary.push_back(i);
  }
  if (boundary.size() < par.min_loop_points || boundary.size() < 2) {
    this->deinitCompute();
    return;
  }

  // Neighbours among the boundary points within link_radius h, searched in parallel.
  const auto search = makeSearch<PointT>(this->input_, boundary);
  std::vector<pcl::index_t> slot(cloud.size(), -1);
  for (std::size_t k = 0; k < boundary.size(); ++k)
    slot[ix(boundary[k])] = static_cast<pcl::index_t>(k);
  std::vector<pcl::Indices> near(boundary.size());
  const int count = static_cast<int>(boundary.size());
  ParallelErrors errors;
#pragma omp parallel num_threads(resolveThreads(this->threads_))
  {
    std::vector<float> d2;
#pragma omp for schedule(dynamic, 256)
    for (int k = 0; k < count; ++k) {
      errors.run([&] {
        const std::size_t i = ix(boundary[ix(k)]);
        search->radiusSearch(cloud[i], par.link_radius * double(maps.local_spacing[i]), near[ix(k)], d2);
      });
    }
  }
  errors.rethrow();
  const double cos_turn = std::cos(par.max_void_turn);
  detail::DisjointSets sets(boundary.size());
  for (std::size_t k = 0; k < boundary.size(); ++k) {
    const Eigen::Vector3f& vk = maps.void_direction[ix(boundary[k])];
    for (pcl::index_t j : near[k])
      if (maps.void_direction[ix(j)].dot(vk) >= cos_turn)
        sets.unite(k, ix(slot[ix(j)]));
  }
  std::vector<std::vector<std::size_t>> components;
  {
    std::vector<pcl::index_t> component_of(boundary.size(), -1);
    for (std::size_t k = 0; k < boundary.size(); ++k) {
      const std::size_t root = sets.find(k);
      if (component_of[root] < 0) {
        component_of[root] = static_cast<pcl::index_t>(components.size());
        components.emplace_back();
      }
      components[ix(component_of[root])].push_back(k);
    }
  }
  components.erase(std::remove_if(components.begin(), components.end(),
                                  [&](const auto& c) { return c.size() < par.min_loop_points; }),
                   components.end());

  // Components are disjoint, so one table names every slot's loop and column in it.
  std::vector<pcl::index_t> loop_of(boundary.size(), -1), column_of(boundary.size(), -1);
  for (std::size_t c = 0; c < components.size(); ++c)
    for (std::size_t k = 0; k < components[c].size(); ++k) {
      loop_of[components[c][k]] = static_cast<pcl::index_t>(c);
      column_of[components[c][k]] = static_cast<pcl::index_t>(k);
    }

  std::vector<Cavity> loops(components.size());
  const int loop_count = static_cast<int>(components.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(resolveThreads(this->threads_))
  for (int c = 0; c < loop_count; ++c) {
    errors.run([&] {
      const std::vector<std::size_t>& members = components[ix(c)];
      detail::LoopPoints loop;
      const auto m = static_cast<Eigen::Index>(members.size());
      loop.position.resize(3, m);
      loop.void_direction.resize(3, m);
      loop.normal.resize(3, m);
      loop.spacing.resize(members.size());
      for (Eigen::Index k = 0; k < m; ++k) {
        const std::size_t s = members[ix(k)];
        const std::size_t i = ix(boundary[s]);
        loop.position.col(k) = positionOf(cloud[i]);
        loop.void_direction.col(k) = maps.void_direction[i].template cast<double>();
        loop.normal.col(k) = maps.surface_normal[i].template cast<double>();
        loop.spacing[ix(k)] = double(maps.local_spacing[i]);
      }
      std::vector<std::vector<Eigen::Index>> local_near(members.size());
      for (Eigen::Index k = 0; k < m; ++k)
        for (pcl::index_t j : near[members[ix(k)]]) {
          const std::size_t s = ix(slot[ix(j)]);
          if (loop_of[s] == c && column_of[s] != k)
            local_near[ix(k)].push_back(column_of[s]);
        }

      Cavity& cavity = loops[ix(c)];
      for (std::size_t s : members)
        cavity.boundary.push_back(boundary[s]);

      // The plane of the loop, its centre, and how its void directions face it.
      const Plane plane = fitPlane(loop.position);
      const Eigen::Matrix<double, 2, 3> to_plane = plane.axes.leftCols<2>().transpose();
      const Eigen::Matrix2Xd offsets = to_plane * (loop.position.colwise() - plane.centroid);
      Eigen::Matrix2Xd voids = to_plane * loop.void_direction;
      double inward = 0.0, radius = 0.0;
      for (Eigen::Index k = 0; k < m; ++k) {
        const Eigen::Vector2d to_centre = -offsets.col(k);
        radius = std::max(radius, to_centre.norm());
        if (to_centre.norm() > 0.0 && voids.col(k).norm() > 1e-6)
          inward += voids.col(k).normalized().dot(to_centre.normalized());
      }
      inward /= double(m);
      const double centroid_gap = maxWedgeAngle(offsets);
      const double void_gap = maxWedgeAngle(voids);

      // Ordered outline: walk the rim from the point nearest the centre's far side (the
      // first point), both ways when the first walk does not close.
      std::vector<unsigned char> used(members.size(), 0);
      bool walk_closed = false;
      std::vector<Eigen::Index> path = detail::walkRim(loop, local_near, 0, 1.0, par.link_radius, used, walk_closed);
      if (!walk_closed) {
        bool unused = false;
        std::vector<Eigen::Index> back = detail::walkRim(loop, local_near, 0, -1.0, par.link_radius, used, unused);
        std::reverse(back.begin(), back.end());
        back.pop_back(); // the start, already in `path`
        path.insert(path.begin(), back.begin(), back.end());
      }
      for (Eigen::Index k : path)
        cavity.polyline.push_back(boundary[members[ix(k)]]);
      const bool covers = centroid_gap <= par.max_centroid_gap && void_gap <= par.max_void_gap;
      // An arc has ends: points with no loop point ahead of them, or none behind, along
      // the rim tangent. A closed rim of any shape (folds, bent blobs) has none.
      std::size_t ends = 0;
      for (Eigen::Index k = 0; k < m; ++k) {
        const Eigen::Vector3d t = loop.normal.col(k).cross(loop.void_direction.col(k));
        bool ahead = false, behind = false;
        for (Eigen::Index j : local_near[ix(k)]) {
          const Eigen::Vector3d d = loop.position.col(j) - loop.position.col(k);
          const double along = d.dot(t);
          ahead = ahead || along > 0.3 * d.norm();
          behind = behind || along < -0.3 * d.norm();
        }
        ends += !(ahead && behind);
      }
      cavity.closed = walk_closed || covers || ends == 0;
      cavity.ordered_outline = walk_closed;

      std::vector<double> spacing = loop.spacing;
      std::nth_element(spacing.begin(), spacing.begin() + static_cast<std::ptrdiff_t>(spacing.size() / 2),
                       spacing.end());
      const double h = spacing[spacing.size() / 2];
      // The surface's own axis over the loop: the mean of the rim normals. A mouth or a
      // tube (normals facing each other across the void) has none; a fold has one even
      // when the rim's best-fit plane is tilted against it.
      constexpr bool oriented = pcl::traits::has_normal_v<PointT>;
      Eigen::Vector3d z = plane.normal();
      if (oriented) {
        const Eigen::Vector3d resultant = loop.normal.rowwise().sum() / double(m);
        z = resultant.norm() >= 0.5 ? resultant.normalized() : Eigen::Vector3d::Zero();
      }
      std::size_t aligned = 0;
      const double cos_normal = std::cos(par.max_normal_angle);
      // Without point normals the PCA normals have no orientation to compare.
      for (Eigen::Index k = 0; k < m; ++k) {
        const double c = loop.normal.col(k).dot(z);
        if ((oriented ? c : std::abs(c)) >= cos_normal)
          ++aligned;
      }
      const double aligned_share = double(aligned) / double(m);
      // Where the rim normals spread that far, what they face: across the void towards
      // each other (a mouth, the inside of a tube: an opening), or away from the rim's
      // centre (the surface goes on round a convex part). Facing away, they either turn
      // all round their axis (the direction they are most nearly normal to: the open
      // end of a limb or of a tube, tapered or not: an outer rim) or leave a wide gap
      // round it (a hole wrapped round a limb). Only the points' own normals have a
      // side: PCA normals of the tangent plane do not say where the surface faces.
      const bool spread = aligned_share < 0.9;
      double facing = 0.0;
      double normal_gap = 2.0 * EIGEN_PI;
      std::size_t own = 0;
      if (oriented && spread) {
        Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
        for (Eigen::Index k = 0; k < m; ++k) {
          own += hasUsableNormal(cloud[ix(boundary[members[ix(k)]])]) ? 1 : 0;
          const Eigen::Vector3d to_centre = plane.centroid - loop.position.col(k);
          if (to_centre.norm() > 0.0)
            facing += loop.normal.col(k).dot(to_centre.normalized());
          scatter += loop.normal.col(k) * loop.normal.col(k).transpose();
        }
        facing /= double(m);
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(scatter);
        const Eigen::Matrix<double, 2, 3> round = axes.eigenvectors().rightCols<2>().transpose();
        normal_gap = maxWedgeAngle(round * loop.normal);
      }
      const bool away = oriented && spread && double(own) >= 0.9 * double(m) && facing <= -par.min_facing_away;

      std::ostringstream why;
      why.precision(3);
      if (!cavity.closed) {
        cavity.kind = CavityKind::OpenFragment;
        why << "the rim has " << ends << " end points and leaves a gap of " << centroid_gap / EIGEN_PI
            << " pi around its centre";
      }
      else if (inward < 0.0) {
        cavity.kind = CavityKind::OuterRim;
        why << "the void lies outside the loop (mean cosine of the void directions to the centre " << inward << ")";
      }
      else if (away && normal_gap <= par.max_wrap_gap) {
        cavity.kind = CavityKind::OuterRim;
        why << "the rim normals face away from its centre (mean cosine " << -facing
            << ") all round their axis (largest gap " << normal_gap * 180.0 / EIGEN_PI
            << " deg): the open end of a limb or a tube";
      }
      else if (spread && !away) {
        cavity.kind = CavityKind::Opening;
        why << 100.0 * (1.0 - aligned_share) << " % of the rim normals are more than "
            << par.max_normal_angle * 180.0 / EIGEN_PI << " deg off their mean: the surface curls inward";
      }
      else if (2.0 * radius <= par.sampling_gap_diameter * h) {
        cavity.kind = CavityKind::SamplingGap;
        why << "about " << 2.0 * radius / h << " local spacings across";
      }
      else if (spread)
        why << 100.0 * (1.0 - aligned_share) << " % of the rim normals are more than "
            << par.max_normal_angle * 180.0 / EIGEN_PI << " deg off their mean, facing away from its centre (mean "
            << "cosine " << -facing << ") and leaving a gap of " << normal_gap * 180.0 / EIGEN_PI
            << " deg round their axis: a hole wrapped round a convex part";
      cavity.reason = why.str();
    });
  }
  errors.rethrow();

  int next_id = 0;
  for (Cavity& loop : loops) {
    loop.id = next_id++;
    cavities.push_back(std::move(loop));
  }
  this->deinitCompute();
}

template <typename PointT>
void
LoopExtraction<PointT>::extract(std::vector<pcl::PointIndices>& cavities)
{
  std::vector<Cavity> found;
  extract(found);
  cavities = toPointIndices(found);
}

} // namespace crass
