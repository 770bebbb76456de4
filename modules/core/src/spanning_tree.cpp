#include <crass/core/spanning_tree.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crass {

WeightedGraph
symmetricGraph(std::size_t vertices, const std::vector<std::int32_t>& neighbours, std::size_t k)
{
  WeightedGraph graph;
  graph.offsets.assign(vertices + 1, 0);
  const auto usable = [&](std::size_t v, std::int32_t u) {
    return u >= 0 && static_cast<std::size_t>(u) < vertices && static_cast<std::size_t>(u) != v;
  };
  // Count both directions, place them, then sort and merge each row in place.
  std::vector<std::size_t> degree(vertices, 0);
  for (std::size_t v = 0; v < vertices; ++v)
    for (std::size_t j = 0; j < k; ++j) {
      const std::int32_t u = neighbours[v * k + j];
      if (usable(v, u)) {
        ++degree[v];
        ++degree[static_cast<std::size_t>(u)];
      }
    }
  std::vector<std::size_t> start(vertices + 1, 0);
  for (std::size_t v = 0; v < vertices; ++v)
    start[v + 1] = start[v] + degree[v];
  std::vector<std::int32_t> raw(start[vertices]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t v = 0; v < vertices; ++v)
    for (std::size_t j = 0; j < k; ++j) {
      const std::int32_t u = neighbours[v * k + j];
      if (usable(v, u)) {
        raw[fill[v]++] = u;
        raw[fill[static_cast<std::size_t>(u)]++] = static_cast<std::int32_t>(v);
      }
    }
  graph.targets.reserve(raw.size());
  for (std::size_t v = 0; v < vertices; ++v) {
    const auto first = raw.begin() + static_cast<std::ptrdiff_t>(start[v]);
    const auto last = raw.begin() + static_cast<std::ptrdiff_t>(start[v + 1]);
    std::sort(first, last);
    graph.targets.insert(graph.targets.end(), first, std::unique(first, last));
    graph.offsets[v + 1] = graph.targets.size();
  }
  graph.targets.shrink_to_fit();
  graph.weights.assign(graph.targets.size(), 0.0f);
  return graph;
}

namespace {

/// An edge as Prim's heap sees it: weight, the tree vertex it leaves, the vertex it
/// reaches.
struct HeapEdge {
  float weight;
  std::int32_t from;
  std::int32_t to;
};

/// The strict total order on edges: weight, then lower end, then higher end.
inline bool
lighter(const HeapEdge& a, const HeapEdge& b)
{
  if (a.weight != b.weight)
    return a.weight < b.weight;
  const std::int32_t a_lo = std::min(a.from, a.to), b_lo = std::min(b.from, b.to);
  if (a_lo != b_lo)
    return a_lo < b_lo;
  return std::max(a.from, a.to) < std::max(b.from, b.to);
}

} // namespace

SpanningForest
minimumSpanningForest(const WeightedGraph& graph)
{
  const std::size_t n = graph.vertexCount();
  constexpr float infinity = std::numeric_limits<float>::infinity();
  constexpr std::int32_t unseen = -1, in_tree = -2;
  SpanningForest forest;
  forest.parent.assign(n, -1);
  forest.component.assign(n, -1);
  forest.order.reserve(n);

  // best[v]: the lightest known edge from the tree to v, its `from` `unseen` before
  // any, `in_tree` once v is attached (one array, so a neighbour costs one cache
  // miss). The heap is lazy: an edge is pushed only when it beats best[v], stale
  // entries are skipped when popped.
  std::vector<HeapEdge> best(n, HeapEdge{infinity, unseen, -1});
  std::vector<HeapEdge> heap;
  const auto heavier = [](const HeapEdge& a, const HeapEdge& b) { return lighter(b, a); };

  for (std::size_t root = 0; root < n; ++root) {
    if (best[root].from == in_tree)
      continue;
    const auto id = static_cast<std::int32_t>(forest.components++);
    heap.push_back(HeapEdge{0.0f, -1, static_cast<std::int32_t>(root)});
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), heavier);
      const HeapEdge e = heap.back();
      heap.pop_back();
      const auto v = static_cast<std::size_t>(e.to);
      if (best[v].from == in_tree)
        continue;
      best[v].from = in_tree;
      forest.parent[v] = e.from;
      forest.component[v] = id;
      forest.order.push_back(e.to);
      for (std::size_t a = graph.offsets[v]; a < graph.offsets[v + 1]; ++a) {
        const std::int32_t u = graph.targets[a];
        HeapEdge& known = best[static_cast<std::size_t>(u)];
        if (known.from == in_tree)
          continue;
        const float w = std::isnan(graph.weights[a]) ? infinity : graph.weights[a];
        const HeapEdge candidate{w, e.to, u};
        if (known.from == unseen || lighter(candidate, known)) {
          known = candidate;
          heap.push_back(candidate);
          std::push_heap(heap.begin(), heap.end(), heavier);
        }
      }
    }
  }
  return forest;
}

} // namespace crass
