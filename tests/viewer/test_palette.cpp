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
      closest =
          std::min(closest, distance(crass::cavityColour(a), crass::cavityColour(b)));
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
