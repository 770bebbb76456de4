#include <crass/viewer/scalar_colours.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace {
const float kNan = std::numeric_limits<float>::quiet_NaN();
}

TEST_CASE("finiteRange ignores NaN and Inf", "[scalar_colours]")
{
  const crass::ScalarRange r = crass::finiteRange({kNan, 2.0f, -1.0f, std::numeric_limits<float>::infinity(), 5.0f});
  CHECK(r.valid());
  CHECK(r.min == -1.0);
  CHECK(r.max == 5.0);
  CHECK(!crass::finiteRange({kNan, kNan}).valid());
  CHECK(!crass::finiteRange({}).valid());
}

TEST_CASE("map to colour: ends, midpoint, clamping, NaN", "[scalar_colours]")
{
  const crass::ScalarRange range{1.0, 3.0};
  CHECK(crass::scalarColour(1.0, range) == crass::Rgb{0, 0, 0});
  CHECK(crass::scalarColour(2.0, range) == crass::Rgb{255, 0, 0});
  CHECK(crass::scalarColour(3.0, range) == crass::Rgb{255, 255, 255});
  // Outside the range: the colour of the nearer end.
  CHECK(crass::scalarColour(-10.0, range) == crass::Rgb{0, 0, 0});
  CHECK(crass::scalarColour(99.0, range) == crass::Rgb{255, 255, 255});
  CHECK(crass::normaliseScalar(0.0, range) == 0.0);
  CHECK(crass::normaliseScalar(2.5, range) == Approx(0.75));
  // NaN: the fixed NaN colour, mid grey, which is not on the map.
  CHECK(crass::scalarColour(kNan, range) == crass::kNanColour);
  CHECK(crass::kNanColour == crass::Rgb{128, 128, 128});
  for (int k = 0; k <= 255; ++k)
    CHECK(crass::blackRedWhite(k / 255.0) != crass::kNanColour);
  // Every value, also finite ones, is NaN-coloured when the range is not valid.
  const crass::ScalarRange invalid{std::nan(""), std::nan("")};
  CHECK(crass::scalarColour(1.0, invalid) == crass::kNanColour);
  CHECK(std::isnan(crass::normaliseScalar(1.0, invalid)));
}

TEST_CASE("map to colour: a degenerate range and whole arrays", "[scalar_colours]")
{
  const crass::ScalarRange flat{2.0, 2.0};
  CHECK(crass::scalarColour(2.0, flat) == crass::Rgb{255, 0, 0});
  CHECK(crass::scalarColour(1.0, flat) == crass::Rgb{0, 0, 0});
  CHECK(crass::scalarColour(3.0, flat) == crass::Rgb{255, 255, 255});

  const std::vector<float> values{0.0f, 0.5f, kNan, 1.0f, 2.0f};
  const auto colours = crass::scalarColours(values, crass::finiteRange(values));
  REQUIRE(colours.size() == values.size());
  CHECK(colours[0] == crass::Rgb{0, 0, 0});
  CHECK(colours[2] == crass::kNanColour);
  CHECK(colours[3] == crass::Rgb{255, 0, 0});
  CHECK(colours[4] == crass::Rgb{255, 255, 255});
  // Larger values are never darker.
  CHECK(crass::lightness(colours[1]) < crass::lightness(colours[3]));
}
