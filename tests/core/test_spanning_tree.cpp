#include <crass/core/random.h>
#include <crass/core/spanning_tree.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <tuple>

namespace {

using Edge = std::tuple<int, int, float>;

// A graph from an undirected edge list (each edge once), through the neighbour table
// as a filter builds it.
crass::WeightedGraph
graphOf(std::size_t vertices, const std::vector<Edge>& edges)
{
  std::vector<std::vector<std::int32_t>> rows(vertices);
  for (const auto& [a, b, w] : edges)
    rows[static_cast<std::size_t>(a)].push_back(b);
  std::size_t k = 1;
  for (const auto& r : rows)
    k = std::max(k, r.size());
  std::vector<std::int32_t> table(vertices * k, -1);
  for (std::size_t v = 0; v < vertices; ++v)
    std::copy(rows[v].begin(), rows[v].end(), table.begin() + std::ptrdiff_t(v * k));
  crass::WeightedGraph g = crass::symmetricGraph(vertices, table, k);
  for (std::size_t v = 0; v < vertices; ++v)
    for (std::size_t a = g.offsets[v]; a < g.offsets[v + 1]; ++a)
      for (const auto& [x, y, w] : edges) {
        const auto u = static_cast<std::size_t>(g.targets[a]);
        if ((std::size_t(x) == v && std::size_t(y) == u) || (std::size_t(y) == v && std::size_t(x) == u))
          g.weights[a] = w;
      }
  return g;
}

double
treeWeight(const crass::WeightedGraph& g, const crass::SpanningForest& f)
{
  double sum = 0.0;
  for (std::size_t v = 0; v < f.parent.size(); ++v) {
    if (f.parent[v] < 0)
      continue;
    for (std::size_t a = g.offsets[v]; a < g.offsets[v + 1]; ++a)
      if (g.targets[a] == f.parent[v])
        sum += g.weights[a];
  }
  return sum;
}

void
checkOrder(const crass::SpanningForest& f)
{
  const std::size_t n = f.parent.size();
  REQUIRE(f.order.size() == n);
  std::vector<int> position(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = static_cast<std::size_t>(f.order[i]);
    REQUIRE(position[v] == -1);
    position[v] = static_cast<int>(i);
  }
  for (std::size_t v = 0; v < n; ++v)
    if (f.parent[v] >= 0) {
      CHECK(position[static_cast<std::size_t>(f.parent[v])] < position[v]);
      CHECK(f.component[static_cast<std::size_t>(f.parent[v])] == f.component[v]);
    }
}

} // namespace

TEST_CASE("symmetric graph merges both directions and drops self loops", "[spanning_tree]")
{
  // Row v lists 2 neighbours; 0 and 1 list each other, 2 lists itself.
  const std::vector<std::int32_t> table = {1, -1, 0, 2, 2, 3, -1, -1};
  const crass::WeightedGraph g = crass::symmetricGraph(4, table, 2);
  REQUIRE(g.vertexCount() == 4);
  REQUIRE(g.offsets == std::vector<std::size_t>{0, 1, 3, 5, 6});
  CHECK(g.targets == std::vector<std::int32_t>{1, 0, 2, 1, 3, 2});
  CHECK(g.weights.size() == g.targets.size());
}

TEST_CASE("minimum spanning forest of a small graph", "[spanning_tree]")
{
  // A square 0-1-2-3 with a heavy diagonal, and a separate pair 4-5, and 6 alone.
  const std::vector<Edge> edges = {{0, 1, 0.1f}, {1, 2, 0.5f}, {2, 3, 0.2f}, {3, 0, 0.3f}, {0, 2, 0.9f}, {4, 5, 0.7f}};
  const crass::WeightedGraph g = graphOf(7, edges);
  const crass::SpanningForest f = crass::minimumSpanningForest(g);
  checkOrder(f);
  CHECK(f.components == 3);
  CHECK(f.parent == std::vector<std::int32_t>{-1, 0, 3, 0, -1, 4, -1});
  CHECK(f.component == std::vector<std::int32_t>{0, 0, 0, 0, 1, 1, 2});
  CHECK(f.order == std::vector<std::int32_t>{0, 1, 3, 2, 4, 5, 6});
  CHECK(treeWeight(g, f) == Approx(0.1 + 0.2 + 0.3 + 0.7));
}

TEST_CASE("ties are broken by vertex index, NaN weights come last", "[spanning_tree]")
{
  // A triangle of equal weights: the edges (0,1) and (0,2) win over (1,2).
  const crass::SpanningForest f = crass::minimumSpanningForest(graphOf(3, {{1, 2, 0.5f}, {0, 2, 0.5f}, {0, 1, 0.5f}}));
  CHECK(f.parent == std::vector<std::int32_t>{-1, 0, 0});

  // A NaN edge is used only when nothing else connects.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const crass::SpanningForest h = crass::minimumSpanningForest(
      graphOf(4, {{0, 1, nan}, {1, 2, 0.4f}, {0, 2, 0.6f}, {2, 3, nan}}));
  CHECK(h.components == 1);
  CHECK(h.parent == std::vector<std::int32_t>{-1, 2, 0, 2});

  // Negative weights sort below zero and positive ones.
  const crass::SpanningForest m = crass::minimumSpanningForest(
      graphOf(3, {{0, 1, 0.0f}, {1, 2, -2.0f}, {0, 2, -1.0f}}));
  CHECK(m.parent == std::vector<std::int32_t>{-1, 2, 0});
}

TEST_CASE("the forest is minimal and unique: Kruskal reference on a grid", "[spanning_tree]")
{
  // A random grid graph against a plain Kruskal reference (std::sort, union-find).
  const int side = 40;
  const auto id = [&](int x, int y) { return y * side + x; };
  crass::SplitMix64 random(11);
  std::vector<Edge> edges;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      if (x + 1 < side)
        edges.emplace_back(id(x, y), id(x + 1, y), float(random.below(20)) / 20.0f);
      if (y + 1 < side)
        edges.emplace_back(id(x, y), id(x, y + 1), float(random.below(20)) / 20.0f);
    }
  // Cut the grid in two with a missing column of edges.
  edges.erase(std::remove_if(edges.begin(), edges.end(),
                             [&](const Edge& e) {
                               return std::get<0>(e) % side == 19 && std::get<1>(e) == std::get<0>(e) + 1;
                             }),
              edges.end());
  const std::size_t n = std::size_t(side) * std::size_t(side);
  const crass::WeightedGraph g = graphOf(n, edges);
  const crass::SpanningForest f = crass::minimumSpanningForest(g);
  checkOrder(f);
  CHECK(f.components == 2);

  std::vector<Edge> sorted = edges;
  std::sort(sorted.begin(), sorted.end(), [](const Edge& a, const Edge& b) {
    return std::make_tuple(std::get<2>(a), std::min(std::get<0>(a), std::get<1>(a)),
                           std::max(std::get<0>(a), std::get<1>(a))) <
           std::make_tuple(std::get<2>(b), std::min(std::get<0>(b), std::get<1>(b)),
                           std::max(std::get<0>(b), std::get<1>(b)));
  });
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  const auto find = [&](int v) {
    while (root[std::size_t(v)] != v)
      v = root[std::size_t(v)] = root[std::size_t(root[std::size_t(v)])];
    return v;
  };
  double kruskal = 0.0;
  std::size_t used = 0;
  for (const auto& [a, b, w] : sorted) {
    const int ra = find(a), rb = find(b);
    if (ra != rb) {
      root[std::size_t(ra)] = rb;
      kruskal += w;
      ++used;
      // Unique forest: Prim picked the same edge.
      CHECK((f.parent[std::size_t(a)] == b || f.parent[std::size_t(b)] == a));
    }
  }
  CHECK(used == n - 2);
  CHECK(treeWeight(g, f) == Approx(kruskal));
}

TEST_CASE("an empty graph gives an empty forest", "[spanning_tree]")
{
  const crass::SpanningForest f = crass::minimumSpanningForest(crass::symmetricGraph(0, {}, 8));
  CHECK(f.components == 0);
  CHECK(f.order.empty());
}
