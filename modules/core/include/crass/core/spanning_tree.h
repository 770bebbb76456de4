#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace crass {

/// An undirected weighted graph in compressed sparse row form: the neighbours of
/// vertex v are `targets[offsets[v] .. offsets[v + 1])`, with their edge weights at the
/// same positions of `weights`. Every edge is stored in both directions, with the same
/// weight both ways.
struct WeightedGraph {
  /// vertexCount() + 1 entries, non-decreasing, first 0, last targets.size().
  std::vector<std::size_t> offsets;
  std::vector<std::int32_t> targets;
  std::vector<float> weights;

  std::size_t
  vertexCount() const
  {
    return offsets.empty() ? 0 : offsets.size() - 1;
  }
};

/// The undirected graph of a neighbour table: `neighbours` holds `k` entries per
/// vertex (vertices * k in all, row v = the neighbours of v), each a vertex index or
/// -1 for none. Every entry becomes an edge in both directions; duplicates (u listed by
/// v and v by u) are merged, self loops and -1 entries dropped. Each vertex's
/// neighbours come in ascending order. Weights are set to 0, for the caller to fill.
WeightedGraph
symmetricGraph(std::size_t vertices, const std::vector<std::int32_t>& neighbours, std::size_t k);

/// A spanning forest: one tree per connected component.
struct SpanningForest {
  /// Per vertex, its parent in the tree, -1 for the roots.
  std::vector<std::int32_t> parent;
  /// Every vertex once, each after its parent (breadth first from each root), the
  /// components one after the other.
  std::vector<std::int32_t> order;
  /// Per vertex, its component: 0, 1, ... in the order of the components' roots.
  std::vector<std::int32_t> component;
  /// Number of components (isolated vertices count as components of their own).
  std::size_t components = 0;
};

/// Minimum spanning forest by Kruskal's algorithm: the edges sorted by weight, then
/// by their lower, then their higher end vertex (a strict total order, so the forest
/// is unique), with a radix sort, joined by union-find; each tree is then walked
/// breadth first from its root, its lowest-index vertex. O(E log V) at worst, in
/// practice linear in E. NaN weights count as +infinity. Each vertex's neighbours
/// should be in ascending order (as `symmetricGraph` gives them) for the tie order
/// to hold; the forest is a minimum one either way.
///
/// \code
/// crass::WeightedGraph g = crass::symmetricGraph(n, knn_table, 8);
/// for (std::size_t e = 0; e < g.targets.size(); ++e) g.weights[e] = ...;
/// const crass::SpanningForest f = crass::minimumSpanningForest(g);
/// for (std::int32_t v : f.order) if (f.parent[v] >= 0) ... // parents first
/// \endcode
SpanningForest
minimumSpanningForest(const WeightedGraph& graph);

} // namespace crass
