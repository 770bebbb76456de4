#include <crass/core/triangle_distance.h>

#include <catch2/catch.hpp>

TEST_CASE("point to triangle: above the inside, beside an edge, beyond a corner", "[triangle_distance]")
{
  const Eigen::Vector3d a(0, 0, 0), b(4, 0, 0), c(0, 4, 0);
  CHECK(crass::pointTriangleDistance({1, 1, 2}, a, b, c) == Approx(2.0));
  CHECK(crass::pointTriangleDistance({1, 1, -3}, a, b, c) == Approx(3.0));
  CHECK(crass::pointTriangleDistance({1, 1, 0}, a, b, c) == Approx(0.0).margin(1e-12));
  CHECK(crass::pointTriangleDistance({2, -3, 0}, a, b, c) == Approx(3.0));           // below edge ab
  CHECK(crass::pointTriangleDistance({3, 3, 0}, a, b, c) == Approx(std::sqrt(2.0))); // beyond the hypotenuse
  CHECK(crass::pointTriangleDistance({-3, -4, 0}, a, b, c) == Approx(5.0));          // beyond corner a
  CHECK(crass::pointTriangleDistance({6, 0, 0}, a, b, c) == Approx(2.0));            // beyond corner b, on the line
}

TEST_CASE("point to a degenerate triangle is the distance to its edges", "[triangle_distance]")
{
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(4, 0, 0);
  CHECK(crass::pointTriangleDistance({1, 1, 0}, a, b, c) == Approx(1.0));
  CHECK(crass::pointTriangleDistance({5, 0, 0}, a, b, c) == Approx(1.0));
  CHECK(crass::pointTriangleDistance({0, 0, 2}, a, a, a) == Approx(2.0));
}
