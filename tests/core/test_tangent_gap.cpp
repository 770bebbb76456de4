#include <crass/core/tangent_gap.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

Eigen::Matrix2Xd
ring(int count, double radius, double start = 0.0, double span = 2.0 * EIGEN_PI)
{
  Eigen::Matrix2Xd out(2, count);
  for (int k = 0; k < count; ++k) {
    const double a = start + span * k / (span >= 2.0 * EIGEN_PI - 1e-12 ? count : count - 1);
    out.col(k) = radius * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  return out;
}

} // namespace

TEST_CASE("largest tangent gap of a full hexagon is a sixth of the circle", "[tangent_gap]")
{
  std::vector<double> scratch;
  const crass::TangentGap gap = crass::largestTangentGap(ring(6, 1.0), scratch);
  CHECK(gap.angle == Approx(EIGEN_PI / 3.0));
  CHECK(gap.bisector.norm() == Approx(1.0));
}

TEST_CASE("the bisector of a half disc points into the empty half", "[tangent_gap]")
{
  std::vector<double> scratch;
  // Neighbours on the lower half (angles pi .. 2 pi): the void is up (+y).
  const crass::TangentGap gap = crass::largestTangentGap(ring(9, 1.0, EIGEN_PI, EIGEN_PI), scratch);
  CHECK(gap.angle == Approx(EIGEN_PI));
  CHECK(gap.bisector.y() == Approx(1.0).margin(1e-9));
  CHECK(gap.bisector.x() == Approx(0.0).margin(1e-9));
}

TEST_CASE("the wrap-around gap gives its bisector too", "[tangent_gap]")
{
  std::vector<double> scratch;
  // Directions from -60 to +240 degrees... i.e. the gap straddles -90 degrees.
  const double deg = EIGEN_PI / 180.0;
  const crass::TangentGap gap = crass::largestTangentGap(ring(11, 2.0, -30.0 * deg, 240.0 * deg), scratch);
  CHECK(gap.angle == Approx(120.0 * deg));
  CHECK(gap.bisector.x() == Approx(std::cos(-90.0 * deg)).margin(1e-9));
  CHECK(gap.bisector.y() == Approx(std::sin(-90.0 * deg)).margin(1e-9));
}

TEST_CASE("no direction gives the full circle and a zero bisector", "[tangent_gap]")
{
  std::vector<double> scratch;
  const Eigen::Matrix2Xd zeros = Eigen::Matrix2Xd::Zero(2, 3);
  const crass::TangentGap gap = crass::largestTangentGap(zeros, scratch);
  CHECK(gap.angle == Approx(2.0 * EIGEN_PI));
  CHECK(gap.bisector.norm() == 0.0);
}

TEST_CASE("empty circle through the apex of a hexagon has radius 1/sqrt(3)", "[tangent_gap]")
{
  std::vector<double> scratch;
  const Eigen::Matrix2Xd hex = ring(6, 1.0);
  const crass::TangentGap gap = crass::largestTangentGap(hex, scratch);
  CHECK(crass::emptyCircleRadius(hex, gap.bisector) == Approx(1.0 / std::sqrt(3.0)));
}

TEST_CASE("empty circle is bounded by the far side of a hole and unbounded at a straight edge", "[tangent_gap]")
{
  // A rim point of a circular hole of radius 5 centred at (0, 5): the point across
  // the hole, at (0, 10), bounds the circle at radius 5.
  Eigen::Matrix2Xd offsets(2, 4);
  offsets << -1.0, 1.0, 0.0, 0.0, -0.2, -0.2, -1.0, 10.0;
  CHECK(crass::emptyCircleRadius(offsets, Eigen::Vector2d(0.0, 1.0)) == Approx(5.0));
  // Without it, nothing lies in front: the limit comes back.
  CHECK(crass::emptyCircleRadius(offsets.leftCols(3), Eigen::Vector2d(0.0, 1.0), 7.5) == 7.5);
  CHECK(std::isinf(crass::emptyCircleRadius(offsets.leftCols(3), Eigen::Vector2d(0.0, 1.0))));
}

TEST_CASE("tangent gaps are accurate to 2e-5 rad in every octant", "[tangent_gap]")
{
  std::vector<double> scratch;
  // Two directions at angles a and a + w: the gaps are w and 2 pi - w.
  for (int k = 0; k < 720; ++k) {
    const double a = 2.0 * EIGEN_PI * k / 720.0 + 0.0013;
    for (double w : {0.1, 1.0, 2.5}) {
      Eigen::Matrix2Xd two(2, 2);
      two.col(0) = 3.0 * Eigen::Vector2d(std::cos(a), std::sin(a));
      two.col(1) = 0.5 * Eigen::Vector2d(std::cos(a + w), std::sin(a + w));
      const crass::TangentGap gap = crass::largestTangentGap(two, scratch);
      CHECK(std::abs(gap.angle - (2.0 * EIGEN_PI - w)) < 2e-5);
      // The bisector of the wide gap points away from the pair.
      const Eigen::Vector2d away(std::cos(a + 0.5 * w + EIGEN_PI), std::sin(a + 0.5 * w + EIGEN_PI));
      CHECK(gap.bisector.dot(away) > 1.0 - 1e-8);
    }
  }
}

TEST_CASE("largestTangentGap without a sort agrees with the sorted scan", "[tangent_gap]")
{
  // The reference: every direction's angle, sorted, the widest consecutive gap.
  const auto reference = [](const Eigen::Matrix2Xd& offsets) {
    std::vector<double> a;
    for (Eigen::Index k = 0; k < offsets.cols(); ++k)
      if (offsets(0, k) != 0.0 || offsets(1, k) != 0.0) {
        double t = std::atan2(offsets(1, k), offsets(0, k));
        a.push_back(t < 0.0 ? t + 2.0 * EIGEN_PI : t);
      }
    std::sort(a.begin(), a.end());
    double best = a.front() + 2.0 * EIGEN_PI - a.back();
    for (std::size_t k = 1; k < a.size(); ++k)
      best = std::max(best, a[k] - a[k - 1]);
    return best;
  };
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> count(2, 90); // both sides of the 64 without a sort
  std::vector<double> scratch;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = count(rng);
    Eigen::Matrix2Xd offsets(2, n);
    for (int k = 0; k < n; ++k)
      offsets.col(k) << normal(rng), normal(rng);
    if (trial % 3 == 0) // a half-plane of neighbours: a rim point
      offsets.row(1) = offsets.row(1).cwiseAbs();
    if (trial % 5 == 0 && n > 4) { // repeated directions
      offsets.col(1) = 2.0 * offsets.col(0);
      offsets.col(3) = offsets.col(2);
    }
    const crass::TangentGap gap = crass::largestTangentGap(offsets, scratch);
    INFO("trial " << trial << ", " << n << " offsets");
    CHECK(gap.angle == Approx(reference(offsets)).margin(1e-4));
    CHECK(gap.bisector.norm() == Approx(1.0));
  }
}

TEST_CASE("gap and empty circle read strided offsets as packed ones", "[tangent_gap]")
{
  // The offsets as rows 1-2 of a 3 x n matrix (outer stride 3), zero offsets among
  // them, against the same offsets packed.
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> scratch;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 40;
    Eigen::Matrix3Xd wide(3, n);
    for (int k = 0; k < n; ++k)
      wide.col(k) << g(rng), (k % 7 == 0 ? 0.0 : g(rng)), (k % 7 == 0 ? 0.0 : g(rng));
    const Eigen::Matrix2Xd packed = wide.bottomRows<2>();
    const crass::TangentGap a = crass::largestTangentGap(wide.bottomRows<2>(), scratch);
    const crass::TangentGap b = crass::largestTangentGap(packed, scratch);
    CHECK(a.angle == b.angle);
    CHECK(a.bisector == b.bisector);
    CHECK(crass::emptyCircleRadius(wide.bottomRows<2>(), b.bisector) == crass::emptyCircleRadius(packed, b.bisector));
  }
}
