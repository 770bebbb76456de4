#pragma once

// Internal: the footprint test and the distance to a mesh, shared by assessFill and
// assessMeshFill.

#include <crass/assess/assessment_mesh.h>
#include <crass/core/plane_fit.h>
#include <crass/core/triangle_distance.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace crass::detail {

/// Where a new point lies relative to the scanned surface `cloud`.
struct FootprintTest {
  /// Distance to the nearest point of `cloud` (AMD).
  double nearest = std::numeric_limits<double>::infinity();
  /// Farther than the rim distance, and displaced more along the PCA plane of the
  /// `k` nearest points than along its normal: past the scan's edge, not above it.
  bool past_rim = false;
};

/// The footprint test of `p` against `cloud` (searched by `search`), lengths in AMD.
inline FootprintTest
footprintTest(const pcl::PointCloud<pcl::PointNormal>& cloud,
              const pcl::search::Search<pcl::PointNormal>& search,
              const Eigen::Vector3d& p,
              int k,
              double amd,
              double rim_distance)
{
  FootprintTest t;
  pcl::PointNormal q;
  q.getVector3fMap() = p.cast<float>();
  pcl::Indices nn;
  std::vector<float> d2;
  if (search.nearestKSearch(q, k, nn, d2) <= 0)
    return t;
  t.nearest = std::sqrt(double(d2[0])) / amd;
  if (!(t.nearest > rim_distance) || nn.size() < 3)
    return t;
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(nn.size()));
  for (std::size_t j = 0; j < nn.size(); ++j)
    m.col(static_cast<Eigen::Index>(j)) = positionOf(cloud[static_cast<std::size_t>(nn[j])]);
  const Eigen::Vector3d n = fitPlane(m).normal();
  const Eigen::Vector3d offset = p - positionOf(cloud[static_cast<std::size_t>(nn[0])]);
  const double along = std::abs(offset.dot(n));
  t.past_rim = (offset - offset.dot(n) * n).norm() > along;
  return t;
}

/// Distance to a triangle mesh: over the triangles incident to the `k` vertices
/// nearest the query (exact where the mesh's triangles are no larger than the spacing
/// of its vertices, an upper bound elsewhere). Thread-safe once built.
class MeshDistance {
public:
  struct Result {
    /// Unsigned distance (cloud units; infinite without a triangle nearby), the same
    /// signed by the nearest triangle's winding, and that triangle's unit normal.
    double distance = std::numeric_limits<double>::infinity();
    double signed_distance = std::numeric_limits<double>::infinity();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    /// Height of the query over the nearest triangle's plane, signed as above.
    double height = std::numeric_limits<double>::infinity();

    /// Whether the query lies beside the nearest triangle rather than above it: its
    /// offset from the triangle's nearest point runs more along the triangle's plane
    /// than along its normal (past an open edge of the mesh; over a face, or a crease
    /// of a closed mesh, the offset is mostly along the normal).
    bool
    beside() const
    {
      // A degenerate nearest triangle has no plane: its offset counts as beside it.
      if (!std::isfinite(height))
        return std::isfinite(distance);
      const double above = std::abs(height);
      return std::isfinite(distance) && distance * distance - above * above > above * above;
    }
  };

  /// `vertices` (finite indices searched) and `triangles` must outlive this.
  MeshDistance(const pcl::PointCloud<pcl::PointNormal>& vertices,
               const std::vector<MeshTriangle>& triangles,
               const pcl::Indices& finite,
               int k = 8)
  : vertices_(vertices), triangles_(triangles), k_(k), first_(vertices.size() + 1, 0)
  {
    for (const MeshTriangle& t : triangles)
      for (std::uint32_t v : t)
        ++first_[v + 1];
    for (std::size_t v = 0; v < vertices.size(); ++v)
      first_[v + 1] += first_[v];
    incident_.resize(first_.back());
    std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (std::uint32_t v : triangles[t])
        incident_[next[v]++] = static_cast<std::uint32_t>(t);
    search_ = makeSearch<pcl::PointNormal>(vertices.makeShared(), finite);
  }

  /// The search over the vertices (for callers that need their neighbours too).
  const pcl::search::Search<pcl::PointNormal>&
  search() const
  {
    return *search_;
  }

  Result
  operator()(const Eigen::Vector3d& p) const
  {
    Result r;
    pcl::PointNormal q;
    q.getVector3fMap() = p.cast<float>();
    pcl::Indices nn;
    std::vector<float> d2;
    if (search_->nearestKSearch(q, k_, nn, d2) <= 0)
      return r;
    for (pcl::index_t v : nn)
      for (std::size_t k = first_[std::size_t(v)]; k < first_[std::size_t(v) + 1]; ++k) {
        const MeshTriangle& t = triangles_[incident_[k]];
        const Eigen::Vector3d a = positionOf(vertices_[t[0]]), b = positionOf(vertices_[t[1]]),
                              c = positionOf(vertices_[t[2]]);
        const double d = pointTriangleDistance(p, a, b, c);
        if (d < r.distance) {
          r.distance = d;
          r.normal = (b - a).cross(c - a).normalized();
          r.height = (p - a).dot(r.normal);
          r.signed_distance = r.height < 0.0 ? -d : d;
        }
      }
    return r;
  }

private:
  const pcl::PointCloud<pcl::PointNormal>& vertices_;
  const std::vector<MeshTriangle>& triangles_;
  int k_;
  std::vector<std::size_t> first_;
  std::vector<std::uint32_t> incident_;
  pcl::search::Search<pcl::PointNormal>::Ptr search_;
};

} // namespace crass::detail
