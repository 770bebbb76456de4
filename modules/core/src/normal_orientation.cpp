#include <crass/core/normal_orientation.h>

namespace crass {

void
orientAlongForest(const SpanningForest& forest, std::vector<Eigen::Vector3f>& normals)
{
  for (std::int32_t v : forest.order) {
    const std::int32_t parent = forest.parent[std::size_t(v)];
    if (parent >= 0 && normals[std::size_t(v)].dot(normals[std::size_t(parent)]) < 0.0f)
      normals[std::size_t(v)] = -normals[std::size_t(v)];
  }
}

std::vector<unsigned char>
spreadAlongForest(const SpanningForest& forest,
                  const std::vector<unsigned char>& seed,
                  std::vector<Eigen::Vector3f>& normals)
{
  const std::size_t n = forest.parent.size();
  // The tree edges as adjacency lists (compressed rows), both directions.
  std::vector<std::size_t> first(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v)
    if (forest.parent[v] >= 0) {
      ++first[v + 1];
      ++first[std::size_t(forest.parent[v]) + 1];
    }
  for (std::size_t v = 0; v < n; ++v)
    first[v + 1] += first[v];
  std::vector<std::int32_t> tree(first[n]);
  std::vector<std::size_t> fill(first.begin(), first.end() - 1);
  for (std::size_t v = 0; v < n; ++v)
    if (forest.parent[v] >= 0) {
      const auto p = std::size_t(forest.parent[v]);
      tree[fill[v]++] = std::int32_t(p);
      tree[fill[p]++] = std::int32_t(v);
    }
  std::vector<unsigned char> reached(n, 0);
  std::vector<std::int32_t> queue;
  queue.reserve(n);
  for (std::size_t v = 0; v < n; ++v)
    if (seed[v]) {
      reached[v] = 1;
      queue.push_back(std::int32_t(v));
    }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto w = std::size_t(queue[head]);
    for (std::size_t a = first[w]; a < first[w + 1]; ++a) {
      const auto u = std::size_t(tree[a]);
      if (reached[u])
        continue;
      reached[u] = 1;
      if (normals[u].dot(normals[w]) < 0.0f)
        normals[u] = -normals[u];
      queue.push_back(std::int32_t(u));
    }
  }
  return reached;
}

std::vector<std::int32_t>
renumberComponents(const SpanningForest& forest, const std::vector<unsigned char>& keep, std::size_t& count)
{
  std::vector<std::int32_t> renumber(forest.components, -1);
  std::vector<std::int32_t> component(forest.component.size(), -1);
  std::int32_t next = 0;
  for (std::size_t v = 0; v < component.size(); ++v) {
    if (!keep[v])
      continue;
    std::int32_t& c = renumber[std::size_t(forest.component[v])];
    if (c < 0)
      c = next++;
    component[v] = c;
  }
  count = std::size_t(next);
  return component;
}

} // namespace crass
