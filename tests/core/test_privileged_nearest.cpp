#include <crass/core/privileged_nearest.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using crass::LocalOffset;
using crass::privilegedCloser;

TEST_CASE("the privilege ratio is sqrt(5)", "[privileged_nearest]")
{
  CHECK(crass::kPrivilegeRatio == Approx(std::sqrt(5.0)).epsilon(1e-15));
}

TEST_CASE("privilegedCloser: z dominates", "[privileged_nearest]")
{
  const double r = crass::kPrivilegeRatio;
  // b is nearer in xy by 0.5, a nearer in z by 2 > sqrt(5) * 0.5: a wins.
  const LocalOffset a{1.0, 0.0};
  const LocalOffset b{0.5, 2.0};
  CHECK(privilegedCloser(a, b, r));
  CHECK_FALSE(privilegedCloser(b, a, r));

  SECTION("the sign of z does not matter")
  {
    const LocalOffset below{0.5, -2.0};
    CHECK(privilegedCloser(a, below, r));
    CHECK_FALSE(privilegedCloser(below, a, r));
    const LocalOffset a_below{1.0, -0.1};
    CHECK(privilegedCloser(a_below, b, r));
  }

  SECTION("z is compared as a distance: opposite sides at similar depth")
  {
    // |z| differ by 0.1 only, so xy decides (b is nearer in xy), although the signed z
    // values differ by 4.1.
    const LocalOffset above{1.0, 2.0};
    const LocalOffset below{0.5, -2.1};
    CHECK(privilegedCloser(below, above, r));
    CHECK_FALSE(privilegedCloser(above, below, r));
  }

  SECTION("a point on the far side of a thin body loses to a farther one on this side")
  {
    // Far side: 0.2 away in xy, 3 away in z. This side: 1.0 away in xy, 0.05 in z.
    const LocalOffset far_side{0.2, 3.0};
    const LocalOffset this_side{1.0, 0.05};
    CHECK(privilegedCloser(this_side, far_side, r));
    CHECK_FALSE(privilegedCloser(far_side, this_side, r));
  }
}

TEST_CASE("privilegedCloser: xy dominates", "[privileged_nearest]")
{
  const double r = crass::kPrivilegeRatio;
  // a nearer in xy by 0.8, b nearer in z by 0.5 < sqrt(5) * 0.8: a wins.
  const LocalOffset a{0.2, 1.0};
  const LocalOffset b{1.0, 0.5};
  CHECK(privilegedCloser(a, b, r));
  CHECK_FALSE(privilegedCloser(b, a, r));

  SECTION("equal z: plain xy comparison")
  {
    CHECK(privilegedCloser(LocalOffset{0.3, 0.7}, LocalOffset{0.4, 0.7}, r));
    CHECK_FALSE(privilegedCloser(LocalOffset{0.4, 0.7}, LocalOffset{0.3, 0.7}, r));
  }

  SECTION("a point nearer in both wins either way")
  {
    CHECK(privilegedCloser(LocalOffset{0.1, 0.1}, LocalOffset{1.0, 1.0}, r));
    CHECK(privilegedCloser(LocalOffset{0.1, 0.1}, LocalOffset{0.2, 5.0}, r));
    CHECK(privilegedCloser(LocalOffset{0.1, 0.1}, LocalOffset{5.0, 0.2}, r));
  }
}

TEST_CASE("privilegedCloser: the sqrt(5) threshold", "[privileged_nearest]")
{
  const double r = crass::kPrivilegeRatio;
  // xy differ by 1 (a nearer in xy), z differ by just above / below sqrt(5) (b nearer
  // in z).
  const LocalOffset a{1.0, 10.0};
  const LocalOffset b_above{2.0, 10.0 - (r + 1e-6)};
  const LocalOffset b_below{2.0, 10.0 - (r - 1e-6)};
  CHECK_FALSE(privilegedCloser(a, b_above, r)); // z branch: b wins
  CHECK(privilegedCloser(b_above, a, r));
  CHECK(privilegedCloser(a, b_below, r)); // xy branch: a wins
  CHECK_FALSE(privilegedCloser(b_below, a, r));

  SECTION("the ratio argument is used")
  {
    // A z difference of 1.5 against an xy difference of 1: z wins for ratio 1, xy for 3.
    const LocalOffset p{1.0, 2.0};
    const LocalOffset q{2.0, 0.5};
    CHECK(privilegedCloser(q, p, 1.0));
    CHECK(privilegedCloser(p, q, 3.0));
  }
}

TEST_CASE("privilegedCloser is antisymmetric for distinct offsets", "[privileged_nearest]")
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(0.0, 3.0), z(-3.0, 3.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const LocalOffset a{xy(rng), z(rng)};
    const LocalOffset b{xy(rng), z(rng)};
    INFO("a = (" << a.xy << ", " << a.z << "), b = (" << b.xy << ", " << b.z << ")");
    CHECK(privilegedCloser(a, b, crass::kPrivilegeRatio) != privilegedCloser(b, a, crass::kPrivilegeRatio));
    CHECK_FALSE(privilegedCloser(a, a, crass::kPrivilegeRatio));
  }
}

TEST_CASE("privilegedNearest picks the privileged candidate of a hand-made set", "[privileged_nearest]")
{
  // A reference on a thin sheet: the far side lies 0.2 away in xy but 3 below; this
  // side has points 1.0 and 0.6 away in xy, nearly in the plane.
  const std::vector<LocalOffset> candidates{{0.2, 3.0}, {1.0, 0.05}, {0.6, 0.1}, {2.0, 0.0}};
  const auto offset_of = [&](std::size_t i) { return candidates[i]; };
  CHECK(crass::privilegedNearest(candidates.size(), offset_of) == 2);

  SECTION("none: the count")
  {
    CHECK(crass::privilegedNearest(0, offset_of) == 0);
  }

  SECTION("one: that one, whatever its offset")
  {
    CHECK(crass::privilegedNearest(1, offset_of) == 0);
  }

  SECTION("equal offsets: the first")
  {
    const std::vector<LocalOffset> same{{0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}};
    CHECK(crass::privilegedNearest(same.size(), [&](std::size_t i) { return same[i]; }) == 0);
  }

  SECTION("the ratio argument is used")
  {
    // xy differ by 1, |z| by 1.5: z decides for ratio 1, xy for 3.
    const std::vector<LocalOffset> pair{{1.0, 2.0}, {2.0, 0.5}};
    const auto of = [&](std::size_t i) { return pair[i]; };
    CHECK(crass::privilegedNearest(pair.size(), of, 1.0) == 1);
    CHECK(crass::privilegedNearest(pair.size(), of, 3.0) == 0);
  }
}

TEST_CASE("privilegedSearchRadius: the nearest distance plus 2 AMD", "[privileged_nearest]")
{
  CHECK(crass::privilegedSearchRadius(1.5, 0.5) == 2.5);
  CHECK(crass::privilegedSearchRadius(0.0, 2.0) == 4.0);
}
