#include <crass/core/spanning_tree.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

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

/// A float's bits as an unsigned integer that sorts like the float (negative values
/// first, -0 as +0); NaN counts as +infinity.
inline std::uint32_t
sortableBits(float w)
{
  if (std::isnan(w))
    w = std::numeric_limits<float>::infinity();
  if (w == 0.0f)
    w = 0.0f;
  std::uint32_t bits;
  std::memcpy(&bits, &w, sizeof bits);
  return (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
}

/// Sorts keys of `bits` significant bits in place, least significant 11-bit digit
/// first (all digit histograms from one read), skipping digits that are the same in
/// every key. Linear in the number of keys.
void
radixSort(std::vector<std::uint64_t>& keys, int bits)
{
  constexpr int digit = 11;
  constexpr std::size_t buckets = std::size_t(1) << digit;
  const int passes = (bits + digit - 1) / digit;
  std::vector<std::size_t> count(std::size_t(passes) * buckets, 0);
  for (std::uint64_t key : keys)
    for (int d = 0; d < passes; ++d)
      ++count[std::size_t(d) * buckets + ((key >> (d * digit)) & (buckets - 1))];
  std::vector<std::uint64_t> scratch(keys.size());
  for (int d = 0; d < passes; ++d) {
    std::size_t* c = count.data() + std::size_t(d) * buckets;
    if (std::any_of(c, c + buckets, [&](std::size_t n) { return n == keys.size(); }))
      continue;
    std::size_t start = 0;
    for (std::size_t b = 0; b < buckets; ++b)
      start += std::exchange(c[b], start);
    const int shift = d * digit;
    for (std::uint64_t key : keys)
      scratch[c[(key >> shift) & (buckets - 1)]++] = key;
    keys.swap(scratch);
  }
}

} // namespace

SpanningForest
minimumSpanningForest(const WeightedGraph& graph)
{
  const std::size_t n = graph.vertexCount();

  // Each undirected edge once, numbered in (lower end, higher end) order as the rows
  // are walked in order and sorted: the key (weight, number) is the total order.
  std::vector<std::int32_t> lower, higher;
  lower.reserve(graph.targets.size() / 2);
  higher.reserve(graph.targets.size() / 2);
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t a = graph.offsets[v]; a < graph.offsets[v + 1]; ++a)
      if (graph.targets[a] >= 0 && static_cast<std::size_t>(graph.targets[a]) > v) {
        lower.push_back(static_cast<std::int32_t>(v));
        higher.push_back(graph.targets[a]);
      }
  int number_bits = 1;
  while (number_bits < 32 && (std::size_t(1) << number_bits) < lower.size())
    ++number_bits;
  std::vector<std::uint64_t> keys;
  keys.reserve(lower.size());
  std::size_t e = 0;
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t a = graph.offsets[v]; a < graph.offsets[v + 1]; ++a)
      if (graph.targets[a] >= 0 && static_cast<std::size_t>(graph.targets[a]) > v)
        keys.push_back((std::uint64_t(sortableBits(graph.weights[a])) << number_bits) | e++);
  radixSort(keys, 32 + number_bits);
  const std::uint64_t number_mask = (std::uint64_t(1) << number_bits) - 1;

  // Kruskal: take the edges in order when they join two trees (union-find with path
  // halving; which root survives does not change the edges taken).
  std::vector<std::int32_t> root(n);
  for (std::size_t v = 0; v < n; ++v)
    root[v] = static_cast<std::int32_t>(v);
  const auto find = [&](std::int32_t v) {
    while (root[static_cast<std::size_t>(v)] != v) {
      const std::int32_t up = root[static_cast<std::size_t>(root[static_cast<std::size_t>(v)])];
      root[static_cast<std::size_t>(v)] = up;
      v = up;
    }
    return v;
  };
  std::vector<std::uint32_t> taken;
  taken.reserve(n);
  for (std::uint64_t key : keys) {
    if (taken.size() + 1 >= n)
      break; // a spanning tree already
    const auto e = static_cast<std::uint32_t>(key & number_mask);
    std::int32_t a = find(lower[e]);
    std::int32_t b = find(higher[e]);
    if (a == b)
      continue;
    if (a < b)
      std::swap(a, b);
    root[static_cast<std::size_t>(a)] = b;
    taken.push_back(e);
  }
  std::vector<std::uint64_t>().swap(keys);

  // The forest's adjacency, then each tree breadth first from its lowest vertex.
  std::vector<std::size_t> first(n + 1, 0);
  for (std::uint32_t e : taken) {
    ++first[static_cast<std::size_t>(lower[e]) + 1];
    ++first[static_cast<std::size_t>(higher[e]) + 1];
  }
  for (std::size_t v = 0; v < n; ++v)
    first[v + 1] += first[v];
  std::vector<std::int32_t> adjacent(first[n]);
  std::vector<std::size_t> fill(first.begin(), first.end() - 1);
  for (std::uint32_t e : taken) {
    adjacent[fill[static_cast<std::size_t>(lower[e])]++] = higher[e];
    adjacent[fill[static_cast<std::size_t>(higher[e])]++] = lower[e];
  }

  SpanningForest forest;
  forest.parent.assign(n, -1);
  forest.component.assign(n, -1);
  forest.order.reserve(n);
  for (std::size_t r = 0; r < n; ++r) {
    if (forest.component[r] >= 0)
      continue;
    const auto id = static_cast<std::int32_t>(forest.components++);
    std::size_t head = forest.order.size();
    forest.component[r] = id;
    forest.order.push_back(static_cast<std::int32_t>(r));
    for (; head < forest.order.size(); ++head) {
      const auto v = static_cast<std::size_t>(forest.order[head]);
      for (std::size_t a = first[v]; a < first[v + 1]; ++a) {
        const auto u = static_cast<std::size_t>(adjacent[a]);
        if (forest.component[u] >= 0)
          continue;
        forest.component[u] = id;
        forest.parent[u] = static_cast<std::int32_t>(v);
        forest.order.push_back(adjacent[a]);
      }
    }
  }
  return forest;
}

} // namespace crass
