#pragma once

#include <crass/core/normal_orientation.h>
#include <crass/core/plane_fit.h>
#include <crass/core/spanning_tree.h>
#include <crass/filters/impl/amd_estimation.hpp>
#include <crass/filters/input_checks.h>
#include <crass/filters/local_plane.h>
#include <crass/filters/neighbour_table.h>
#include <crass/filters/normal_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <limits>
#include <utility>

namespace crass {

namespace detail {

/// The result of the PCA of one point's neighbourhood.
struct LocalNormal {
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  float curvature = 0.0f;
  bool valid = false;
};

/// PCA of `self` and its neighbours `nn` (indices into `cloud`; `self` is skipped if
/// listed). Moments relative to the point keep the covariance accurate far from the
/// origin.
template <typename PointT>
LocalNormal
pcaNormalOf(const pcl::PointCloud<PointT>& cloud, pcl::index_t self, const pcl::Indices& nn)
{
  const LocalMoments moments = localMoments(cloud, self, nn.data(), nn.size());
  LocalNormal out;
  if (moments.used < 3)
    return out;
  const Plane plane = moments.plane();
  const Eigen::Vector3d variances = plane.variances.cwiseMax(0.0);
  const double total = variances.sum();
  // All neighbours coincide with p: no direction to speak of.
  if (!(total > 0.0) || !plane.normal().allFinite())
    return out;
  out.normal = plane.normal().cast<float>();
  out.curvature = static_cast<float>(variances(2) / total);
  out.valid = true;
  return out;
}

/// Flips the normals of the vertices whose component is marked in `flip`.
inline void
flipWhere(std::vector<Eigen::Vector3f>& normals,
          const std::vector<unsigned char>& flip,
          const std::vector<std::int32_t>& component)
{
  for (std::size_t v = 0; v < normals.size(); ++v)
    if (component[v] >= 0 && flip[ix(component[v])])
      normals[v] = -normals[v];
}

/// The finite queried points, each once, in query order, and each input point's
/// vertex number (-1 for the others).
struct VertexSet {
  pcl::Indices list;
  std::vector<std::int32_t> vertex_of;
};

/// The vertices of `indices`; their normals and curvature in `output` are set to NaN
/// until estimated.
template <typename PointT>
VertexSet
markVertices(const pcl::PointCloud<PointT>& cloud, const pcl::Indices& indices, pcl::PointCloud<PointT>& output)
{
  VertexSet out;
  out.vertex_of.assign(cloud.size(), -1);
  out.list.reserve(indices.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (pcl::index_t i : indices) {
    const auto s = ix(i);
    PointT& p = output[s];
    p.normal_x = p.normal_y = p.normal_z = p.curvature = nan;
    if (pcl::isXYZFinite(cloud[s]) && out.vertex_of[s] < 0) {
      out.vertex_of[s] = static_cast<std::int32_t>(out.list.size());
      out.list.push_back(i);
    }
  }
  return out;
}

/// The PCA direction of every vertex and its `k` nearest vertices for the orientation
/// graph (`graph_table`, k per vertex, when not empty), from the table `rows`. Where
/// the radius ball holds no more than a row (evenly sampled scans), the PCA takes the
/// row's points inside the radius, which is the radius search's answer; elsewhere a
/// radius search supplies them. With fewer than min_neighbours inside, the PCA takes the
/// min_neighbours nearest. The graph is a true k-NN graph (Hoppe's), which bridges gaps
/// wider than the radius that would otherwise split off small patches.
template <typename PointT>
void
localNormals(const pcl::PointCloud<PointT>& cloud,
             const VertexSet& vertices,
             const NeighbourTable& rows,
             const pcl::search::Search<PointT>& search,
             double radius,
             int min_neighbours,
             std::size_t k,
             int threads,
             std::vector<LocalNormal>& local,
             std::vector<std::int32_t>& graph_table)
{
  const std::size_t n = vertices.list.size();
  const std::size_t wanted = rows.k;
  // As PCL's radius searches count: strictly inside, in float.
  const float inside = static_cast<float>(radius * radius);
  ParallelErrors errors;
#pragma omp parallel num_threads(threads)
  {
    pcl::Indices nn;
    std::vector<float> d2;
#pragma omp for schedule(dynamic, 512)
    for (std::ptrdiff_t v = 0; v < static_cast<std::ptrdiff_t>(n); ++v) {
      errors.run([&] {
        const std::size_t vs = ix(v);
        const pcl::index_t idx = vertices.list[vs];
        const std::size_t count = rows.count[vs];
        const pcl::index_t* row = rows.row(vs);
        const float* row_d2 = rows.distanceRow(vs);
        const bool row_holds_ball = count < wanted || !(row_d2[count - 1] < inside);
        nn.clear();
        if (row_holds_ball) {
          for (std::size_t j = 0; j < count && row_d2[j] < inside; ++j)
            nn.push_back(row[j]);
        }
        else {
          search.radiusSearch(cloud[ix(idx)], radius, nn, d2);
          nn.erase(std::remove(nn.begin(), nn.end(), idx), nn.end());
        }
        // Too few inside: the min_neighbours nearest, by (distance, index).
        if (nn.size() < static_cast<std::size_t>(min_neighbours))
          nn.assign(row, row + std::min(count, static_cast<std::size_t>(min_neighbours)));
        local[vs] = pcaNormalOf(cloud, idx, nn);
        if (graph_table.empty())
          return;
        // The k nearest queried neighbours, by (distance, vertex).
        std::size_t m = 0;
        for (std::size_t j = 0; j < count && m < k; ++j) {
          const std::int32_t u = vertices.vertex_of[ix(row[j])];
          if (u >= 0 && u != v)
            graph_table[vs * k + m++] = u;
        }
      });
    }
  }
  errors.rethrow();
}

/// What both orientation rules read: the vertices, their PCA results and the rule.
template <typename PointT>
struct OrientationInput {
  const pcl::PointCloud<PointT>& cloud;
  const VertexSet& vertices;
  const std::vector<LocalNormal>& local;
  const NormalEstimationParameters& parameters;

  const PointT&
  point(std::size_t v) const
  {
    return cloud[ix(vertices.list[v])];
  }

  Eigen::Vector3d
  position(std::size_t v) const
  {
    return positionOf(point(v));
  }
};

/// Without the graph: each normal flipped by the orientation rule on its own (away
/// from the centroid of all vertices with a normal, towards the viewpoint, or as the
/// input's normal). One component (0) holds every vertex with a normal; returns 1, or 0
/// when none has one.
template <typename PointT>
std::size_t
orientByRule(const OrientationInput<PointT>& in,
             std::vector<Eigen::Vector3f>& normals,
             std::vector<std::int32_t>& component)
{
  using Orientation = NormalOrientation;
  const auto& [cloud, vertices, local, parameters] = in;
  const std::size_t n = vertices.list.size();
  component.assign(n, -1);
  for (std::size_t v = 0; v < n; ++v)
    if (local[v].valid)
      component[v] = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  if (parameters.orientation == Orientation::Outward) {
    for (std::size_t v = 0; v < n; ++v)
      if (local[v].valid) {
        centroid += in.position(v);
        ++count;
      }
    centroid /= double(std::max<std::size_t>(count, 1));
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (!local[v].valid)
      continue;
    const PointT& p = in.point(v);
    const Eigen::Vector3d nv = normals[v].template cast<double>();
    bool flip = false;
    if (parameters.orientation == Orientation::Outward)
      flip = nv.dot(in.position(v) - centroid) < 0.0;
    else if (parameters.orientation == Orientation::Viewpoint)
      flip = nv.dot(parameters.viewpoint - in.position(v)) < 0.0;
    else if (hasUsableNormal(p))
      flip = normals[v].dot(normalOf(p).template cast<float>().eval()) < 0.0f;
    if (flip)
      normals[v] = -normals[v];
  }
  return std::count(component.begin(), component.end(), 0) > 0 ? 1 : 0;
}

/// With the graph: Hoppe's minimum spanning forest over the k-NN graph of the vertices
/// with a normal (`core/normal_orientation.h`), signs made consistent along each tree;
/// then per component the input's sign spread from its input normals (Keep), or the
/// whole component flipped by majority (Outward from its centroid, Viewpoint, and Keep
/// components without input normals). Returns the number of components.
template <typename PointT>
std::size_t
orientByGraph(const OrientationInput<PointT>& in,
              std::vector<std::int32_t> graph_table,
              std::size_t k,
              int threads,
              std::vector<Eigen::Vector3f>& normals,
              std::vector<std::int32_t>& component)
{
  using Orientation = NormalOrientation;
  const auto& [cloud, vertices, local, parameters] = in;
  const std::size_t n = vertices.list.size();
  std::vector<unsigned char> valid(n, 0);
  for (std::size_t v = 0; v < n; ++v)
    valid[v] = local[v].valid ? 1 : 0;
  for (std::size_t e = 0; e < graph_table.size(); ++e)
    if (!valid[e / k] || (graph_table[e] >= 0 && !valid[ix(graph_table[e])]))
      graph_table[e] = -1;
  WeightedGraph graph = symmetricGraph(n, graph_table, k);
  std::vector<std::int32_t>().swap(graph_table);
#pragma omp parallel for num_threads(threads) schedule(static, 4096)
  for (std::ptrdiff_t v = 0; v < static_cast<std::ptrdiff_t>(n); ++v)
    for (std::size_t a = graph.offsets[ix(v)]; a < graph.offsets[ix(v) + 1]; ++a)
      graph.weights[a] = normalEdgeWeight(normals[ix(v)], normals[ix(graph.targets[a])]);
  const SpanningForest forest = minimumSpanningForest(graph);
  orientAlongForest(forest, normals);

  // Components renumbered over the vertices with a normal (the others are isolated
  // roots of their own), in vertex order.
  std::size_t nc = 0;
  component = renumberComponents(forest, valid, nc);

  // Keep: the input's sign where it has a normal, spread along the tree from there.
  std::vector<unsigned char> settled(nc, 0);
  if (parameters.orientation == Orientation::Keep) {
    std::vector<unsigned char> seed(n, 0);
    for (std::size_t v = 0; v < n; ++v) {
      const PointT& p = in.point(v);
      if (valid[v] && hasUsableNormal(p)) {
        if (normals[v].dot(normalOf(p).template cast<float>().eval()) < 0.0f)
          normals[v] = -normals[v];
        seed[v] = 1;
        settled[ix(component[v])] = 1;
      }
    }
    spreadAlongForest(forest, seed, normals);
  }

  // Outward / Viewpoint (and Keep components without input normals): flip whole
  // components by majority.
  std::vector<Eigen::Vector3d> centroid(nc, Eigen::Vector3d::Zero());
  std::vector<std::size_t> members(nc, 0);
  const bool outward = parameters.orientation != Orientation::Viewpoint;
  if (outward) {
    for (std::size_t v = 0; v < n; ++v)
      if (component[v] >= 0) {
        centroid[ix(component[v])] += in.position(v);
        ++members[ix(component[v])];
      }
    for (std::size_t c = 0; c < nc; ++c)
      centroid[c] /= double(std::max<std::size_t>(members[c], 1));
  }
  std::vector<std::ptrdiff_t> votes(nc, 0); // away/towards minus the others
  for (std::size_t v = 0; v < n; ++v) {
    if (component[v] < 0)
      continue;
    const auto c = ix(component[v]);
    if (settled[c])
      continue;
    const Eigen::Vector3d towards = outward ? Eigen::Vector3d(in.position(v) - centroid[c])
                                            : Eigen::Vector3d(parameters.viewpoint - in.position(v));
    const double sign = normals[v].template cast<double>().dot(towards);
    votes[c] += sign > 0.0 ? 1 : (sign < 0.0 ? -1 : 0);
  }
  std::vector<unsigned char> flip(nc, 0);
  for (std::size_t c = 0; c < nc; ++c)
    flip[c] = !settled[c] && votes[c] < 0;
  flipWhere(normals, flip, component);
  return nc;
}

} // namespace detail

template <typename PointT>
void
NormalEstimation<PointT>::applyFilter(PointCloud& output)
{
  try {
    estimate(output);
  }
  catch (const std::exception& e) { // std::bad_alloc on a huge cloud, say
    PCL_ERROR("[crass::%s::applyFilter] %s; output left unchanged.\n", this->getClassName().c_str(), e.what());
    output = *this->input_;
    component_labels_.assign(this->input_->size(), -1);
    component_count_ = 0;
    neighbours_.reset();
  }
}

template <typename PointT>
void
NormalEstimation<PointT>::estimate(PointCloud& output)
{
  const auto& cloud = *this->input_;
  output = cloud;
  this->resolved_amd_ = 0.0;
  component_labels_.assign(cloud.size(), -1);
  component_count_ = 0;
  neighbours_.reset();
  if (!acceptCloud(cloud, *this->indices_, this->getClassName()))
    return;
  const pcl::Indices finite = finiteIndices(cloud);
  if (!acceptFiniteCount(finite.size(), 3, this->getClassName()))
    return;
  const SearchPtr search = this->resolveSearchAndAmd(this->input_, &finite);
  if (this->parameters_.radius.isAmd() && !this->acceptAmd(this->getClassName()))
    return;
  const double radius = this->parameters_.radius.resolve(this->resolved_amd_);
  const int min_neighbours = std::max(2, this->parameters_.min_neighbours);
  const std::size_t k = static_cast<std::size_t>(std::max(1, this->parameters_.graph_neighbours));

  // Vertices: the finite queried points, each once, in the order of *indices_.
  const detail::VertexSet vertices = detail::markVertices(cloud, *this->indices_, output);
  const std::size_t n = vertices.list.size();

  // One table of the `wanted` nearest points of every vertex (at least the table
  // width), shared with the rim test through getNeighbourTable.
  const std::size_t wanted = std::max(
      {static_cast<std::size_t>(min_neighbours), this->parameters_.orient ? k : 0, table_width_});
  const int threads = resolveThreads(this->threads_);
  neighbours_ = std::make_shared<NeighbourTable>(
      nearestNeighbourTable(cloud, vertices.list, *search, wanted, threads, true));
  std::vector<detail::LocalNormal> local(n);
  std::vector<std::int32_t> graph_table(this->parameters_.orient ? n * k : 0, -1);
  detail::localNormals(cloud, vertices, *neighbours_, *search, radius, min_neighbours, k, threads, local, graph_table);
  std::vector<float>().swap(neighbours_->squared_distance); // only the indices are shared

  std::vector<Eigen::Vector3f> normals(n);
  for (std::size_t v = 0; v < n; ++v)
    normals[v] = local[v].normal;
  // component[v]: -1 for vertices without a normal.
  std::vector<std::int32_t> component;
  const detail::OrientationInput<PointT> in{cloud, vertices, local, this->parameters_};
  if (!this->parameters_.orient)
    component_count_ = detail::orientByRule(in, normals, component);
  else
    component_count_ = detail::orientByGraph(in, std::move(graph_table), k, threads, normals, component);

  for (std::size_t v = 0; v < n; ++v) {
    if (!local[v].valid)
      continue;
    const auto i = ix(vertices.list[v]);
    PointT& out = output[i];
    out.normal_x = normals[v].x();
    out.normal_y = normals[v].y();
    out.normal_z = normals[v].z();
    out.curvature = local[v].curvature;
    component_labels_[i] = component[v];
  }
}

} // namespace crass
