#include <crass/viewer/colour_map.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

TEST_CASE("black-red-white: black at 0, red at 0.5, white at 1", "[colour_map]")
{
  CHECK(crass::blackRedWhite(0.0) == crass::Rgb{0, 0, 0});
  CHECK(crass::blackRedWhite(0.5) == crass::Rgb{255, 0, 0});
  CHECK(crass::blackRedWhite(1.0) == crass::Rgb{255, 255, 255});
  CHECK(crass::blackRedWhite(0.25) == crass::Rgb{128, 0, 0});
  CHECK(crass::blackRedWhite(0.75) == crass::Rgb{255, 128, 128});
}

TEST_CASE("black-red-white: lightness equals t and rises monotonically", "[colour_map]")
{
  double previous_lightness = -1.0, previous_luminance = -1.0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k / 1000.0;
    const crass::Rgb c = crass::blackRedWhite(t);
    const double l = crass::lightness(c);
    CHECK(l == Approx(t).margin(1.0 / 255.0));
    CHECK(l >= previous_lightness);
    CHECK(crass::luminance(c) >= previous_luminance);
    // Only black-red-white colours: green and blue together, never above red.
    CHECK(c.g == c.b);
    CHECK(c.g <= c.r);
    previous_lightness = l;
    previous_luminance = crass::luminance(c);
  }
  CHECK(crass::luminance(crass::blackRedWhite(1.0)) == Approx(1.0));
  CHECK(crass::luminance(crass::blackRedWhite(0.0)) == Approx(0.0));
}

TEST_CASE("black-red-white clamps t outside [0, 1] and NaN", "[colour_map]")
{
  CHECK(crass::blackRedWhite(-3.0) == crass::blackRedWhite(0.0));
  CHECK(crass::blackRedWhite(7.0) == crass::blackRedWhite(1.0));
  CHECK(crass::blackRedWhite(std::numeric_limits<double>::quiet_NaN()) == crass::Rgb{0, 0, 0});
  CHECK(crass::blackRedWhite(std::numeric_limits<double>::infinity()) == crass::blackRedWhite(1.0));
}
