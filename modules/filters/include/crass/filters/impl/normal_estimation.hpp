#pragma once

#include <crass/core/plane_fit.h>
#include <crass/core/spanning_tree.h>
#include <crass/filters/impl/amd_estimation.hpp>
#include <crass/filters/normal_estimation.h>
#include <crass/filters/input_checks.h>
#include <crass/filters/neighbour_table.h>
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
pcaNormalOf(const pcl::PointCloud<PointT>& cloud,
            pcl::index_t self,
            const pcl::Indices& nn)
{
  const Eigen::Vector3d p = positionOf(cloud[static_cast<std::size_t>(self)]);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  std::size_t used = 1; // p itself, at offset zero
  for (pcl::index_t j : nn) {
    if (j == self)
      continue;
    const Eigen::Vector3d d = positionOf(cloud[static_cast<std::size_t>(j)]) - p;
    sum += d;
    outer += d * d.transpose();
    ++used;
  }
  LocalNormal out;
  if (used < 3)
    return out;
  const Eigen::Vector3d mean = sum / double(used);
  const Eigen::Matrix3d covariance = outer / double(used) - mean * mean.transpose();
  const Plane plane = fitPlane(mean, covariance);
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
    if (component[v] >= 0 && flip[static_cast<std::size_t>(component[v])])
      normals[v] = -normals[v];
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
    PCL_ERROR("[crass::%s::applyFilter] %s; output left unchanged.\n",
              this->getClassName().c_str(),
              e.what());
    output = *this->input_;
    component_labels_.assign(this->input_->size(), -1);
    component_count_ = 0;
    neighbours_.reset();
    neighbour_queries_.clear();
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
  neighbour_queries_.clear();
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
  const std::size_t k =
      static_cast<std::size_t>(std::max(1, this->parameters_.graph_neighbours));

  // Vertices: the finite queried points, each once, in the order of *indices_.
  std::vector<std::int32_t> vertex_of(cloud.size(), -1);
  std::vector<pcl::index_t> vertices;
  vertices.reserve(this->indices_->size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (pcl::index_t i : *this->indices_) {
    PointT& out = output[static_cast<std::size_t>(i)];
    out.normal_x = out.normal_y = out.normal_z = out.curvature = nan;
    if (pcl::isXYZFinite(cloud[static_cast<std::size_t>(i)]) &&
        vertex_of[static_cast<std::size_t>(i)] < 0) {
      vertex_of[static_cast<std::size_t>(i)] =
          static_cast<std::int32_t>(vertices.size());
      vertices.push_back(i);
    }
  }
  const std::size_t n = vertices.size();

  // Directions, in parallel, and each vertex's k nearest queried neighbours for the
  // orientation graph, from one table of the `wanted` nearest points of every vertex
  // (at least the table width; shared with the rim test through getNeighbourTable). Where the radius ball holds
  // no more than the table's row (evenly sampled scans), the PCA takes the row's
  // points inside the radius, which is the radius search's answer; elsewhere a radius
  // search supplies them. With too few inside, the PCA takes the min_neighbours nearest.
  // The graph is a true k-NN graph (Hoppe's), which bridges gaps wider than the
  // radius that would otherwise split off small patches.
  const std::size_t wanted = std::max(
      {static_cast<std::size_t>(min_neighbours), this->parameters_.orient ? k : 0, table_width_});
  neighbours_ = std::make_shared<NeighbourTable>(
      nearestNeighbourTable(cloud, vertices, *search, wanted, resolveThreads(this->threads_), true));
  neighbour_queries_ = vertices;
  const NeighbourTable& rows = *neighbours_;
  // As PCL's radius searches count: strictly inside, in float.
  const float inside = static_cast<float>(radius * radius);
  std::vector<detail::LocalNormal> local(n);
  std::vector<std::int32_t> table(this->parameters_.orient ? n * k : 0, -1);
  ParallelErrors errors;
#pragma omp parallel num_threads(resolveThreads(this->threads_))
  {
    pcl::Indices nn;
    std::vector<float> d2;
#pragma omp for schedule(dynamic, 512)
    for (std::ptrdiff_t v = 0; v < static_cast<std::ptrdiff_t>(n); ++v) {
      errors.run([&] {
        const std::size_t vs = static_cast<std::size_t>(v);
        const pcl::index_t idx = vertices[vs];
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
          search->radiusSearch(cloud[static_cast<std::size_t>(idx)], radius, nn, d2);
          nn.erase(std::remove(nn.begin(), nn.end(), idx), nn.end());
        }
        if (nn.size() >= static_cast<std::size_t>(min_neighbours))
          local[vs] = detail::pcaNormalOf(cloud, idx, nn);
        else {
          // The min_neighbours nearest, by (distance, index).
          nn.assign(row, row + std::min(count, static_cast<std::size_t>(min_neighbours)));
          local[vs] = detail::pcaNormalOf(cloud, idx, nn);
        }
        if (table.empty())
          return;
        // The k nearest queried neighbours, by (distance, vertex).
        std::size_t m = 0;
        for (std::size_t j = 0; j < count && m < k; ++j) {
          const std::int32_t u = vertex_of[static_cast<std::size_t>(row[j])];
          if (u >= 0 && u != v)
            table[vs * k + m++] = u;
        }
      });
    }
  }
  errors.rethrow();
  std::vector<float>().swap(neighbours_->squared_distance); // only the indices are shared

  std::vector<Eigen::Vector3f> normals(n);
  for (std::size_t v = 0; v < n; ++v)
    normals[v] = local[v].normal;
  const auto valid = [&](std::size_t v) { return local[v].valid; };
  const auto position = [&](std::size_t v) {
    return positionOf(cloud[static_cast<std::size_t>(vertices[v])]);
  };
  const auto keyed = [&](std::size_t v) {
    return hasUsableNormal(cloud[static_cast<std::size_t>(vertices[v])]);
  };
  const auto input_normal = [&](std::size_t v) {
    return normalOf(cloud[static_cast<std::size_t>(vertices[v])])
        .template cast<float>()
        .eval();
  };

  // component[v]: -1 for vertices without a normal.
  std::vector<std::int32_t> component(n, -1);
  if (!this->parameters_.orient) {
    for (std::size_t v = 0; v < n; ++v)
      if (valid(v))
        component[v] = 0;
    component_count_ = std::count(component.begin(), component.end(), 0) > 0 ? 1 : 0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    if (this->parameters_.orientation == Orientation::Outward) {
      for (std::size_t v = 0; v < n; ++v)
        if (valid(v)) {
          centroid += position(v);
          ++count;
        }
      centroid /= double(std::max<std::size_t>(count, 1));
    }
    for (std::size_t v = 0; v < n; ++v) {
      if (!valid(v))
        continue;
      const Eigen::Vector3d nv = normals[v].template cast<double>();
      bool flip = false;
      if (this->parameters_.orientation == Orientation::Outward)
        flip = nv.dot(position(v) - centroid) < 0.0;
      else if (this->parameters_.orientation == Orientation::Viewpoint)
        flip = nv.dot(this->parameters_.viewpoint - position(v)) < 0.0;
      else if (keyed(v))
        flip = normals[v].dot(input_normal(v)) < 0.0f;
      if (flip)
        normals[v] = -normals[v];
    }
  }
  else {
    // The graph over vertices with a normal. Hoppe's weight 1 - |n_i . n_j| loses its
    // float precision between nearly parallel normals (most edges tie); the tree
    // depends only on the order of the weights, so use |n_i x n_j|^2 =
    // (1 - |c|)(1 + |c|), which orders the edges the same way with full precision.
    for (std::size_t e = 0; e < table.size(); ++e)
      if (!valid(e / k) ||
          (table[e] >= 0 && !valid(static_cast<std::size_t>(table[e]))))
        table[e] = -1;
    WeightedGraph graph = symmetricGraph(n, table, k);
    std::vector<std::int32_t>().swap(table);
#pragma omp parallel for num_threads(resolveThreads(this->threads_)) schedule(static, 4096)
    for (std::ptrdiff_t v = 0; v < static_cast<std::ptrdiff_t>(n); ++v)
      for (std::size_t a = graph.offsets[static_cast<std::size_t>(v)];
           a < graph.offsets[static_cast<std::size_t>(v) + 1];
           ++a) {
        graph.weights[a] =
            normals[static_cast<std::size_t>(v)]
                .cross(normals[static_cast<std::size_t>(graph.targets[a])])
                .squaredNorm();
      }
    const SpanningForest forest = minimumSpanningForest(graph);

    // Consistent orientation: parents come before their children.
    for (std::int32_t v : forest.order) {
      const std::int32_t parent = forest.parent[static_cast<std::size_t>(v)];
      if (parent >= 0 && normals[static_cast<std::size_t>(v)].dot(
                             normals[static_cast<std::size_t>(parent)]) < 0.0f)
        normals[static_cast<std::size_t>(v)] = -normals[static_cast<std::size_t>(v)];
    }

    // Components renumbered over the vertices with a normal (the others are isolated
    // roots of their own), in vertex order.
    std::vector<std::int32_t> renumber(forest.components, -1);
    std::int32_t components = 0;
    for (std::size_t v = 0; v < n; ++v) {
      if (!valid(v))
        continue;
      std::int32_t& c = renumber[static_cast<std::size_t>(forest.component[v])];
      if (c < 0)
        c = components++;
      component[v] = c;
    }
    component_count_ = static_cast<std::size_t>(components);
    const auto nc = static_cast<std::size_t>(components);

    // Keep: the input's sign where it has a normal, spread along the tree from there
    // (breadth first over the tree edges, sources in vertex order).
    std::vector<unsigned char> settled(nc, 0);
    if (this->parameters_.orientation == Orientation::Keep) {
      std::vector<std::size_t> first(n + 1, 0);
      for (std::size_t v = 0; v < n; ++v)
        if (forest.parent[v] >= 0) {
          ++first[v + 1];
          ++first[static_cast<std::size_t>(forest.parent[v]) + 1];
        }
      for (std::size_t v = 0; v < n; ++v)
        first[v + 1] += first[v];
      std::vector<std::int32_t> tree(first[n]);
      std::vector<std::size_t> fill(first.begin(), first.end() - 1);
      for (std::size_t v = 0; v < n; ++v)
        if (forest.parent[v] >= 0) {
          const auto p = static_cast<std::size_t>(forest.parent[v]);
          tree[fill[v]++] = static_cast<std::int32_t>(p);
          tree[fill[p]++] = static_cast<std::int32_t>(v);
        }
      std::vector<unsigned char> reached(n, 0);
      std::vector<std::int32_t> queue;
      queue.reserve(n);
      for (std::size_t v = 0; v < n; ++v)
        if (valid(v) && keyed(v)) {
          if (normals[v].dot(input_normal(v)) < 0.0f)
            normals[v] = -normals[v];
          reached[v] = 1;
          settled[static_cast<std::size_t>(component[v])] = 1;
          queue.push_back(static_cast<std::int32_t>(v));
        }
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const auto w = static_cast<std::size_t>(queue[head]);
        for (std::size_t a = first[w]; a < first[w + 1]; ++a) {
          const auto u = static_cast<std::size_t>(tree[a]);
          if (reached[u])
            continue;
          reached[u] = 1;
          if (normals[u].dot(normals[w]) < 0.0f)
            normals[u] = -normals[u];
          queue.push_back(static_cast<std::int32_t>(u));
        }
      }
    }

    // Outward / Viewpoint (and Keep components without input normals): flip whole
    // components by majority.
    std::vector<Eigen::Vector3d> centroid(nc, Eigen::Vector3d::Zero());
    std::vector<std::size_t> members(nc, 0);
    const bool outward = this->parameters_.orientation != Orientation::Viewpoint;
    if (outward) {
      for (std::size_t v = 0; v < n; ++v)
        if (component[v] >= 0) {
          centroid[static_cast<std::size_t>(component[v])] += position(v);
          ++members[static_cast<std::size_t>(component[v])];
        }
      for (std::size_t c = 0; c < nc; ++c)
        centroid[c] /= double(std::max<std::size_t>(members[c], 1));
    }
    std::vector<std::ptrdiff_t> votes(nc, 0); // away/towards minus the others
    for (std::size_t v = 0; v < n; ++v) {
      if (component[v] < 0)
        continue;
      const auto c = static_cast<std::size_t>(component[v]);
      if (settled[c])
        continue;
      const Eigen::Vector3d towards =
          outward ? Eigen::Vector3d(position(v) - centroid[c])
                  : Eigen::Vector3d(this->parameters_.viewpoint - position(v));
      const double s = normals[v].template cast<double>().dot(towards);
      votes[c] += s > 0.0 ? 1 : (s < 0.0 ? -1 : 0);
    }
    std::vector<unsigned char> flip(nc, 0);
    for (std::size_t c = 0; c < nc; ++c)
      flip[c] = !settled[c] && votes[c] < 0;
    detail::flipWhere(normals, flip, component);
  }

  for (std::size_t v = 0; v < n; ++v) {
    if (!valid(v))
      continue;
    const auto i = static_cast<std::size_t>(vertices[v]);
    PointT& out = output[i];
    out.normal_x = normals[v].x();
    out.normal_y = normals[v].y();
    out.normal_z = normals[v].z();
    out.curvature = local[v].curvature;
    component_labels_[i] = component[v];
  }
}

} // namespace crass
