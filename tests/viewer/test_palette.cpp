#include <crass/viewer/palette.h>
#include <crass/viewer/scalar_colours.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace {

double
distance(const crass::Rgb& a, const crass::Rgb& b)
{
  const double dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
  return std::sqrt(dr * dr + dg * dg + db * db);
}

double
saturation(const crass::Rgb& c)
{
  const int hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b});
  return hi == 0 ? 0.0 : double(hi - lo) / hi;
}

} // namespace

TEST_CASE("the cavity palette gives distinct colours", "[palette]")
{
  std::set<std::tuple<int, int, int>> seen;
  for (int id = 0; id < 5000; ++id) {
    const crass::Rgb c = crass::cavityColour(id);
    CHECK(seen.emplace(c.r, c.g, c.b).second);
    CHECK(crass::cavityColour(id) == c); // deterministic
  }
  // The first dozen (a typical scan's cavities in one view) are far apart.
  double closest = 1e9;
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b)
      closest = std::min(closest, distance(crass::cavityColour(a), crass::cavityColour(b)));
  CHECK(closest > 40.0);
  // Consecutive ids always differ clearly.
  for (int id = 0; id < 1000; ++id)
    CHECK(distance(crass::cavityColour(id), crass::cavityColour(id + 1)) > 80.0);
}

TEST_CASE("cavity colours are saturated and stay off the wedge-angle map", "[palette]")
{
  for (int id = 0; id < 300; ++id) {
    const crass::Rgb c = crass::cavityColour(id);
    CHECK(saturation(c) >= 0.5); // never grey (grey means skipped)
    CHECK(distance(c, crass::kSkippedColour) > 60.0);
    CHECK(distance(c, crass::kNanColour) > 60.0);
    CHECK(distance(c, crass::Rgb{255, 0, 0}) > 60.0); // no reds
  }
  CHECK(crass::cavityColour(-1) == crass::kSkippedColour);
}

TEST_CASE("the strength layer's categorical colours", "[palette]")
{
  const crass::Rgb none = crass::strengthColour(0), weak = crass::strengthColour(1), strong = crass::strengthColour(2);
  CHECK(none == crass::kStrengthNoneColour);
  CHECK(weak == crass::kStrengthWeakColour);
  CHECK(strong == crass::kStrengthStrongColour);
  const crass::Rgb background{82, 87, 110}; // the scene's
  const crass::Rgb all[3] = {none, weak, strong};
  for (int a = 0; a < 3; ++a) {
    CHECK(distance(all[a], crass::kNanColour) > 60.0);
    CHECK(distance(all[a], background) > 60.0);
    for (int b = a + 1; b < 3; ++b) {
      CHECK(distance(all[a], all[b]) > 120.0);
      // Told apart without hue too (grey-scale prints, colour blindness).
      CHECK(std::abs(crass::luminance(all[a]) - crass::luminance(all[b])) > 0.1);
    }
  }
  CHECK(saturation(none) < 0.25); // the surface recedes
  CHECK(saturation(weak) > 0.5);
  CHECK(saturation(strong) > 0.5);
  // The strong rim is not a cavity colour (the palette has no reds).
  for (int id = 0; id < 300; ++id)
    CHECK(distance(crass::cavityColour(id), strong) > 40.0);
  // Anything else is the NaN grey: not on the legend.
  for (int value : {3, 7, 255})
    CHECK(crass::strengthColour(std::uint8_t(value)) == crass::kNanColour);

  CHECK(std::string(crass::strengthName(0)) == "none");
  CHECK(std::string(crass::strengthName(1)) == "weak");
  CHECK(std::string(crass::strengthName(2)) == "strong");
  CHECK(crass::strengthName(3) == nullptr);
}
