#include "body_sampling.h"

#include <algorithm>
#include <cmath>

namespace crass::detail {

namespace {

constexpr double kPi = EIGEN_PI;

// Arc length along meridians (v fixed) of the body, cumulated over even steps in t. A
// scan line is the set of points at a fixed fraction of their meridian's length: the
// lines are then evenly spaced along every meridian, over the domes and shoulders as
// on the torso wall, and closed around the body.
class MeridianTable {
public:
  static constexpr int kMeridians = 512;
  static constexpr int kSteps = 2048;

  MeridianTable(const BodySurface& body, int threads) : arc_(static_cast<std::size_t>(kMeridians) * (kSteps + 1))
  {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int j = 0; j < kMeridians; ++j) {
      const double v = j * (2.0 * kPi / kMeridians);
      double* row = &arc_[static_cast<std::size_t>(j) * (kSteps + 1)];
      Eigen::Vector3d previous = body.point(0.0, v);
      row[0] = 0.0;
      for (int i = 1; i <= kSteps; ++i) {
        const Eigen::Vector3d p = body.point(double(i) / kSteps, v);
        row[i] = row[i - 1] + (p - previous).norm();
        previous = p;
      }
    }
  }

  double
  meanLength() const
  {
    double sum = 0.0;
    for (int j = 0; j < kMeridians; ++j)
      sum += row(j)[kSteps];
    return sum / kMeridians;
  }

  /// The t of the line at `fraction` (0 bottom pole, 1 top) at angle v, linear in v
  /// between the two meridians around it.
  double
  t(double fraction, double v) const
  {
    const double x = v / (2.0 * kPi) * kMeridians;
    const double below = std::floor(x);
    const double w = x - below;
    const int j0 = ((static_cast<int>(below) % kMeridians) + kMeridians) % kMeridians;
    const int j1 = (j0 + 1) % kMeridians;
    return (1.0 - w) * onMeridian(j0, fraction) + w * onMeridian(j1, fraction);
  }

private:
  const double*
  row(int j) const
  {
    return &arc_[static_cast<std::size_t>(j) * (kSteps + 1)];
  }

  double
  onMeridian(int j, double fraction) const
  {
    const double* s = row(j);
    const double target = std::clamp(fraction, 0.0, 1.0) * s[kSteps];
    const int i = std::clamp(static_cast<int>(std::upper_bound(s, s + kSteps + 1, target) - s) - 1, 0, kSteps - 1);
    const double w = s[i + 1] > s[i] ? (target - s[i]) / (s[i + 1] - s[i]) : 0.0;
    return (i + std::clamp(w, 0.0, 1.0)) / kSteps;
  }

  std::vector<double> arc_;
};

// One scan line traced as a closed polyline over even steps in v.
struct Line {
  static constexpr int kSteps = 2048;
  double fraction = 0.0;
  std::vector<double> arc; // cumulated length at each step, kSteps + 1 entries

  Line(const BodySurface& body, const MeridianTable& table, double f) : fraction(f), arc(kSteps + 1)
  {
    Eigen::Vector3d previous = body.point(table.t(f, 0.0), 0.0);
    arc[0] = 0.0;
    for (int m = 1; m <= kSteps; ++m) {
      const double v = m * (2.0 * kPi / kSteps);
      const Eigen::Vector3d p = body.point(table.t(f, v), v);
      arc[static_cast<std::size_t>(m)] = arc[static_cast<std::size_t>(m) - 1] + (p - previous).norm();
      previous = p;
    }
  }

  double
  length() const
  {
    return arc.back();
  }

  /// The angle v at arc length `s` in [0, length()).
  double
  angleAt(double s) const
  {
    const int m = std::clamp(static_cast<int>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin()) - 1, 0,
                             kSteps - 1);
    const std::size_t u = static_cast<std::size_t>(m);
    const double w = arc[u + 1] > arc[u] ? (s - arc[u]) / (arc[u + 1] - arc[u]) : 0.0;
    return (m + std::clamp(w, 0.0, 1.0)) * (2.0 * kPi / kSteps);
  }
};

// A generator of its own for every line, so that lines can be sampled in any order.
SplitMix64
lineRandom(std::uint64_t seed, std::size_t line)
{
  SplitMix64 mix(seed ^ (0xD1B54A32D192ED03ULL * (line + 1)));
  return SplitMix64(mix.next());
}

} // namespace

BodySamples
traceScanlines(
    const BodySurface& body, double area, std::size_t wanted, double line_ratio, std::uint64_t seed, int threads)
{
  BodySamples out;
  if (wanted == 0)
    return out;
  // Lines `gap` apart with points `gap / line_ratio` apart along them give `wanted`
  // points on `area`.
  const MeridianTable table(body, threads);
  const double gap = std::sqrt(line_ratio * area / double(wanted));
  const std::size_t count = std::max<std::size_t>(2, static_cast<std::size_t>(std::llround(table.meanLength() / gap)));
  std::vector<Line> lines;
  lines.reserve(count);
  for (std::size_t k = 0; k < count; ++k)
    lines.emplace_back(body, table, (double(k) + 0.5) / double(count));
  // Shares of the points in proportion to the lines' lengths, rounded so that they sum
  // to `wanted`. The lines are traced serially; tracing is cheap next to the points.
  double total = 0.0;
  for (const Line& line : lines)
    total += line.length();
  std::vector<std::size_t> first(count + 1, 0);
  double cumulated = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    cumulated += lines[k].length();
    first[k + 1] = std::min<std::size_t>(wanted,
                                         static_cast<std::size_t>(std::llround(cumulated / total * double(wanted))));
  }
  first[count] = wanted;

  // Jitter: 10 % of the spacing along a line, 4 % of the gap across it (a line
  // scanner's sub-pixel noise and the wobble of its sweep).
  constexpr double kAlongJitter = 0.1;
  constexpr double kAcrossJitter = 0.04;
  out.param.resize(wanted);
  out.pos.resize(wanted);
  const long n_lines = static_cast<long>(count);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
  for (long k = 0; k < n_lines; ++k) {
    const std::size_t line_index = static_cast<std::size_t>(k);
    const Line& line = lines[line_index];
    const std::size_t begin = first[line_index];
    const std::size_t n = first[line_index + 1] - begin;
    if (n == 0)
      continue;
    SplitMix64 random = lineRandom(seed, line_index);
    const double step = line.length() / double(n);
    const double phase = random.uniform();
    for (std::size_t i = 0; i < n; ++i) {
      const double along = (double(i) + phase + kAlongJitter * (2.0 * random.uniform() - 1.0)) * step;
      const double s = std::fmod(along + line.length(), line.length());
      const double v = line.angleAt(s);
      const double f = line.fraction + kAcrossJitter * (2.0 * random.uniform() - 1.0) / double(count);
      const double t = table.t(f, v);
      out.param[begin + i] = Eigen::Vector2d(t, v);
      out.pos[begin + i] = body.point(t, v);
    }
  }
  return out;
}

} // namespace crass::detail
