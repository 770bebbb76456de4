#include <crass/core/wedge_angle.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

constexpr double kPi = EIGEN_PI;

Eigen::Matrix2Xd
offsetsFromAngles(const std::vector<double>& angles, double radius = 1.0)
{
  Eigen::Matrix2Xd out(2, static_cast<Eigen::Index>(angles.size()));
  for (std::size_t k = 0; k < angles.size(); ++k)
    out.col(static_cast<Eigen::Index>(k)) = radius * Eigen::Vector2d(std::cos(angles[k]), std::sin(angles[k]));
  return out;
}

std::vector<double>
hexagonAngles(double rotation)
{
  std::vector<double> angles;
  for (int k = 0; k < 6; ++k)
    angles.push_back(rotation + k * kPi / 3.0);
  return angles;
}

} // namespace

TEST_CASE("regular hexagon gives pi/3", "[wedge_angle]")
{
  CHECK(crass::maxWedgeAngle(offsetsFromAngles(hexagonAngles(0.0))) == Approx(kPi / 3.0).margin(1e-12));

  SECTION("rotated arbitrarily and shuffled")
  {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> rotation(-10.0, 10.0);
    std::uniform_real_distribution<double> radius(0.1, 5.0);
    for (int trial = 0; trial < 50; ++trial) {
      const double rot = rotation(rng);
      std::vector<double> angles = hexagonAngles(rot);
      std::shuffle(angles.begin(), angles.end(), rng);
      Eigen::Matrix2Xd offsets = offsetsFromAngles(angles);
      // Distances to the apex do not matter, only directions.
      for (Eigen::Index k = 0; k < offsets.cols(); ++k)
        offsets.col(k) *= radius(rng);
      INFO("rotation = " << rot);
      CHECK(crass::maxWedgeAngle(offsets) == Approx(kPi / 3.0).margin(1e-9));
    }
  }

  SECTION("the hexagonal lattice neighbourhood of a grid point")
  {
    // Offsets of the six neighbours of a hexagonal grid with spacing 1.
    const double h = std::sqrt(3.0) / 2.0;
    Eigen::Matrix2Xd offsets(2, 6);
    offsets << 1.0, 0.5, -0.5, -1.0, -0.5, 0.5, //
        0.0, h, h, 0.0, -h, -h;
    CHECK(crass::maxWedgeAngle(offsets) == Approx(kPi / 3.0).margin(1e-12));
  }
}

TEST_CASE("half-disc fan gives pi", "[wedge_angle]")
{
  // Directions from 0 to pi in steps of pi/8: the empty half is the largest gap.
  std::vector<double> angles;
  for (int k = 0; k <= 8; ++k)
    angles.push_back(k * kPi / 8.0);
  CHECK(crass::maxWedgeAngle(offsetsFromAngles(angles)) == Approx(kPi).margin(1e-12));

  SECTION("a boundary point of a half-plane grid, rotated")
  {
    std::vector<double> rotated;
    for (int k = 0; k <= 8; ++k)
      rotated.push_back(2.5 + k * kPi / 8.0);
    CHECK(crass::maxWedgeAngle(offsetsFromAngles(rotated)) == Approx(kPi).margin(1e-12));
  }

  SECTION("a fan slightly wider than a half disc")
  {
    std::vector<double> wide = angles;
    wide.push_back(-0.2);
    CHECK(crass::maxWedgeAngle(offsetsFromAngles(wide)) == Approx(kPi - 0.2).margin(1e-12));
  }
}

TEST_CASE("the wrap-around gap counts", "[wedge_angle]")
{
  SECTION("angles clustered in the first quarter")
  {
    const std::vector<double> angles = {0.1, 0.5, 0.9, 1.3};
    const double alpha = crass::maxWedgeAngle(offsetsFromAngles(angles));
    CHECK(alpha > 1.5 * kPi);
    CHECK(alpha == Approx(2.0 * kPi - 1.2).margin(1e-12));
  }

  SECTION("a cluster straddling angle zero")
  {
    // The largest gap is then between 0.5 and 2 pi - 0.3, not across zero.
    const std::vector<double> angles = {-0.3, -0.1, 0.2, 0.5};
    CHECK(crass::maxWedgeAngle(offsetsFromAngles(angles)) == Approx(2.0 * kPi - 0.8).margin(1e-12));
  }

  SECTION("a cluster straddling angle pi (atan2's cut)")
  {
    const std::vector<double> angles = {kPi - 0.3, kPi, kPi + 0.4};
    CHECK(crass::maxWedgeAngle(offsetsFromAngles(angles)) == Approx(2.0 * kPi - 0.7).margin(1e-12));
  }
}

TEST_CASE("zero offsets are ignored", "[wedge_angle]")
{
  const Eigen::Matrix2Xd hexagon = offsetsFromAngles(hexagonAngles(0.4));
  Eigen::Matrix2Xd with_zeros(2, hexagon.cols() + 3);
  with_zeros << Eigen::Vector2d::Zero(), hexagon.leftCols(3), Eigen::Vector2d::Zero(), hexagon.rightCols(3),
      Eigen::Vector2d::Zero();
  CHECK(crass::maxWedgeAngle(with_zeros) == Approx(kPi / 3.0).margin(1e-12));

  SECTION("one real direction among zeros is a single direction")
  {
    Eigen::Matrix2Xd offsets = Eigen::Matrix2Xd::Zero(2, 4);
    offsets.col(2) << 0.3, -0.7;
    CHECK(crass::maxWedgeAngle(offsets) == Approx(2.0 * kPi));
  }

  SECTION("only zeros")
  {
    CHECK(crass::maxWedgeAngle(Eigen::Matrix2Xd::Zero(2, 5)) == Approx(2.0 * kPi));
  }
}

TEST_CASE("fewer than two directions give 2 pi", "[wedge_angle]")
{
  CHECK(crass::maxWedgeAngle(Eigen::Matrix2Xd(2, 0)) == Approx(2.0 * kPi));
  CHECK(crass::maxWedgeAngle(offsetsFromAngles({1.0})) == Approx(2.0 * kPi));

  std::vector<double> none;
  CHECK(crass::maxAngularGap(none) == Approx(2.0 * kPi));
  std::vector<double> one = {3.0};
  CHECK(crass::maxAngularGap(one) == Approx(2.0 * kPi));

  SECTION("two opposite directions give pi, two equal directions give 2 pi")
  {
    CHECK(crass::maxWedgeAngle(offsetsFromAngles({0.3, 0.3 + kPi})) == Approx(kPi).margin(1e-12));
    Eigen::Matrix2Xd same(2, 2);
    same << 1.0, 2.0, //
        1.0, 2.0;
    CHECK(crass::maxWedgeAngle(same) == Approx(2.0 * kPi).margin(1e-12));
  }
}

TEST_CASE("maxAngularGap accepts any range and order", "[wedge_angle]")
{
  std::vector<double> base = {0.2, 1.0, 2.5, 4.0, 5.9};
  // Gaps: 0.8, 1.5, 1.5, 1.9 and the wrap-around 0.2 + 2 pi - 5.9.
  const double expected = std::max(1.9, 0.2 + 2.0 * kPi - 5.9);
  std::vector<double> copy = base;
  CHECK(crass::maxAngularGap(copy) == Approx(expected).margin(1e-12));

  std::mt19937 rng(11);
  std::uniform_int_distribution<int> turns(-5, 5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> angles = base;
    for (double& a : angles)
      a += 2.0 * kPi * turns(rng);
    std::shuffle(angles.begin(), angles.end(), rng);
    CHECK(crass::maxAngularGap(angles) == Approx(expected).margin(1e-9));
    // Sorted in place and reduced to [0, 2 pi).
    CHECK(std::is_sorted(angles.begin(), angles.end()));
    for (double a : angles) {
      CHECK(a >= 0.0);
      CHECK(a < 2.0 * kPi);
    }
  }
}

TEST_CASE("random directions agree with a brute-force gap search", "[wedge_angle]")
{
  // Brute force: for every direction, the counter-clockwise distance to the next
  // direction; alpha_max is the largest of these.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_int_distribution<int> count(2, 30);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> angles(static_cast<std::size_t>(count(rng)));
    for (double& a : angles)
      a = angle(rng);
    double brute = 0.0;
    for (double a : angles) {
      // Counter-clockwise distance from a to the nearest other direction.
      double nearest = 2.0 * kPi;
      for (double b : angles) {
        double d = std::fmod(b - a + 4.0 * kPi, 2.0 * kPi);
        if (d > 0.0)
          nearest = std::min(nearest, d);
      }
      brute = std::max(brute, nearest);
    }
    const double alpha = crass::maxWedgeAngle(offsetsFromAngles(angles));
    CHECK(alpha == Approx(brute).margin(1e-9));
    CHECK(alpha > 0.0);
    CHECK(alpha <= 2.0 * kPi);
  }
}

// A tiny negative angle becomes fmod(a, 2 pi) + 2 pi, which rounds to exactly 2 pi;
// the documented range is [0, 2 pi).
TEST_CASE("maxAngularGap reduces tiny negative angles below 2 pi", "[wedge_angle]")
{
  std::vector<double> angles = {-1e-20, 1.0};
  CHECK(crass::maxAngularGap(angles) == Approx(2.0 * kPi - 1.0));
  for (double a : angles) {
    CHECK(a >= 0.0);
    CHECK(a < 2.0 * kPi);
  }
}
