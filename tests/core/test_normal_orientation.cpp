#include <crass/core/normal_orientation.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace {

/// A forest by hand: 0 - 1 - 2 - 3 (root 0), 4 - 5 (root 4), 6 alone.
crass::SpanningForest
handForest()
{
  crass::SpanningForest f;
  f.parent = {-1, 0, 1, 2, -1, 4, -1};
  f.order = {0, 1, 2, 3, 4, 5, 6};
  f.component = {0, 0, 0, 0, 1, 1, 2};
  f.components = 3;
  return f;
}

std::vector<Eigen::Vector3f>
alternating()
{
  const Eigen::Vector3f up(0.0f, 0.0f, 1.0f);
  return {up, -up, up, -up, up, -up, -up};
}

} // namespace

TEST_CASE("the edge weight orders like Hoppe's 1 - |cos| and keeps precision", "[normal_orientation]")
{
  const Eigen::Vector3f a(0.0f, 0.0f, 1.0f);
  const Eigen::Vector3f near(std::sin(1e-4f), 0.0f, std::cos(1e-4f));
  const Eigen::Vector3f nearer(std::sin(1e-5f), 0.0f, std::cos(1e-5f));
  // 1 - cos is 0 in float for both; the cross form tells them apart.
  CHECK(1.0f - a.dot(nearer) == 0.0f);
  CHECK(crass::normalEdgeWeight(a, nearer) < crass::normalEdgeWeight(a, near));
  CHECK(crass::normalEdgeWeight(a, near) > 0.0f);
  CHECK(crass::normalEdgeWeight(a, -a) == Approx(0.0f).margin(1e-12)); // flipped: same plane
  CHECK(crass::normalEdgeWeight(a, Eigen::Vector3f(1.0f, 0.0f, 0.0f)) == Approx(1.0f));
}

TEST_CASE("signs follow the parents along each tree", "[normal_orientation]")
{
  std::vector<Eigen::Vector3f> n = alternating();
  crass::orientAlongForest(handForest(), n);
  for (int v : {0, 1, 2, 3})
    CHECK(n[std::size_t(v)].z() == 1.0f); // root 0 points up
  CHECK(n[4].z() == 1.0f);
  CHECK(n[5].z() == 1.0f);
  CHECK(n[6].z() == -1.0f); // alone: unchanged
}

TEST_CASE("seeded signs spread over the tree edges, not past them", "[normal_orientation]")
{
  std::vector<Eigen::Vector3f> n = alternating();
  // Seed vertex 2 (pointing up) only: its tree flips to agree, the other trees keep theirs.
  const std::vector<unsigned char> seed = {0, 0, 1, 0, 0, 0, 0};
  const std::vector<unsigned char> reached = crass::spreadAlongForest(handForest(), seed, n);
  CHECK(reached == std::vector<unsigned char>{1, 1, 1, 1, 0, 0, 0});
  for (int v : {0, 1, 2, 3})
    CHECK(n[std::size_t(v)].z() == 1.0f);
  CHECK(n[4].z() == 1.0f);
  CHECK(n[5].z() == -1.0f);
}

TEST_CASE("components are renumbered over the kept vertices in vertex order", "[normal_orientation]")
{
  crass::SpanningForest f = handForest();
  f.component = {2, 2, 2, 2, 0, 0, 1}; // numbered in another order
  std::size_t count = 0;
  const std::vector<std::int32_t> c = crass::renumberComponents(f, {1, 1, 1, 1, 0, 0, 1}, count);
  CHECK(count == 2);
  CHECK(c == std::vector<std::int32_t>{0, 0, 0, 0, -1, -1, 1});
}
