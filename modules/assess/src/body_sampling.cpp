#include "body_sampling.h"

#include "spatial_hash.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace crass::detail {

namespace {

constexpr double kPi = EIGEN_PI;
constexpr int kTableSteps = 1024; // cells of the parameter table along t and along v

// The area of every cell of the table, computed once per process: BodySurface has no
// state, so the areas are the same for every instance, and they cost about as much as
// the rest of a small body's sampling.
const std::vector<double>&
cellAreas(const BodySurface& body, int threads)
{
  static const std::vector<double> areas = [&] {
    const int n = kTableSteps;
    const double dt = 1.0 / n;
    const double dv = 2.0 * kPi / n;
    std::vector<double> a(static_cast<std::size_t>(n) * n);
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) {
        const Eigen::Matrix<double, 3, 2> j = body.jacobian((i + 0.5) * dt, (k + 0.5) * dv);
        a[static_cast<std::size_t>(i) * n + static_cast<std::size_t>(k)] = j.col(0).cross(j.col(1)).norm() * dt * dv;
      }
    return a;
  }();
  return areas;
}

} // namespace

ParameterTable::ParameterTable(const BodySurface& body, int threads, const Weight& weight)
{
  const std::vector<double>& cell_area = cellAreas(body, threads);
  std::vector<double> cell_weight(weight ? cell_area.size() : 0);
  if (weight) {
    const int n = kTableSteps;
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k)
        cell_weight[static_cast<std::size_t>(i) * n + static_cast<std::size_t>(k)] = weight(
            body.point((i + 0.5) / n, (k + 0.5) * (2.0 * kPi / n)));
  }
  // Serial sums, so that the table does not depend on the thread count.
  cumulative_.resize(cell_area.size());
  double sum = 0.0;
  for (std::size_t c = 0; c < cell_area.size(); ++c) {
    area_ += cell_area[c];
    sum += weight ? cell_area[c] * cell_weight[c] : cell_area[c];
    cumulative_[c] = sum;
  }
}

Eigen::Vector2d
ParameterTable::draw(SplitMix64& random) const
{
  const double pick = random.uniform() * cumulative_.back();
  const std::size_t cell = static_cast<std::size_t>(std::lower_bound(cumulative_.begin(), cumulative_.end(), pick) -
                                                    cumulative_.begin());
  const std::size_t c = std::min(cell, cumulative_.size() - 1);
  const std::size_t nv = kTableSteps;
  const double t = (double(c / nv) + random.uniform()) / kTableSteps;
  const double v = (double(c % nv) + random.uniform()) * (2.0 * kPi / kTableSteps);
  return Eigen::Vector2d(t, v);
}

double
hexSpacing(double area, double points)
{
  return std::sqrt(2.0 * area / (std::sqrt(3.0) * points));
}

BodySamples
throwDarts(const BodySurface& body,
           const ParameterTable& table,
           std::size_t wanted,
           std::uint64_t seed,
           double max_radius,
           const std::function<double(const Eigen::Vector3d&)>& radius)
{
  BodySamples out;
  out.param.reserve(wanted);
  out.pos.reserve(wanted);
  std::vector<double> kept_radius;
  kept_radius.reserve(wanted);
  SpatialHash hash(max_radius, wanted);
  SplitMix64 random(seed);
  const std::size_t max_candidates = 12 * wanted;
  for (std::size_t c = 0; c < max_candidates && out.pos.size() < wanted; ++c) {
    const Eigen::Vector2d q = table.draw(random);
    const Eigen::Vector3d p = body.point(q.x(), q.y());
    const double r = radius(p);
    bool free = true;
    hash.forNear(p, [&](int id) {
      const std::size_t u = static_cast<std::size_t>(id);
      const double apart = 0.5 * (r + kept_radius[u]);
      if ((out.pos[u] - p).squaredNorm() < apart * apart) {
        free = false;
        return false;
      }
      return true;
    });
    if (free) {
      hash.insert(static_cast<int>(out.pos.size()), p);
      out.param.push_back(q);
      out.pos.push_back(p);
      kept_radius.push_back(r);
    }
  }
  return out;
}

BodySamples
drawIndependent(const BodySurface& body, const ParameterTable& table, std::size_t wanted, std::uint64_t seed)
{
  BodySamples out;
  out.param.reserve(wanted);
  SplitMix64 random(seed);
  for (std::size_t c = 0; c < wanted; ++c)
    out.param.push_back(table.draw(random));
  out.pos.resize(wanted);
  for (std::size_t c = 0; c < wanted; ++c)
    out.pos[c] = body.point(out.param[c].x(), out.param[c].y());
  return out;
}

void
sortForLocality(BodySamples& samples, double spacing)
{
  const std::vector<Eigen::Vector3d>& pos = samples.pos;
  std::vector<std::size_t> order(pos.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::vector<std::pair<long, double>> key(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i)
    key[i] = {static_cast<long>(std::floor(pos[i].z() / (4.0 * spacing))), std::atan2(pos[i].y(), pos[i].x())};
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  BodySamples sorted;
  sorted.param.resize(pos.size());
  sorted.pos.resize(pos.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    sorted.param[i] = samples.param[order[i]];
    sorted.pos[i] = pos[order[i]];
  }
  samples = std::move(sorted);
}

void
relax(const BodySurface& body, BodySamples& samples, double spacing, int iterations, int threads)
{
  std::vector<Eigen::Vector2d>& param = samples.param;
  std::vector<Eigen::Vector3d>& pos = samples.pos;
  // Displacements are computed for all points, then applied, so the result does not
  // depend on the thread count. A soft kernel reaching 2.5 spacings: its pressure
  // closes the gaps that dart throwing leaves, which a kernel within the first ring of
  // neighbours cannot (that leaves a jammed glass whose gaps crass rightly takes for
  // small holes).
  const double reach = 2.5 * spacing;
  const double step_size = 0.75;
  const int n = static_cast<int>(pos.size());
  std::vector<Eigen::Vector2d> step(pos.size());
  for (int iteration = 0; iteration < iterations; ++iteration) {
    SpatialHash hash(reach, pos.size());
    hash.build(pos);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1024)
    for (int i = 0; i < n; ++i) {
      const std::size_t u = static_cast<std::size_t>(i);
      const Eigen::Vector3d& p = pos[u];
      Eigen::Vector3d push = Eigen::Vector3d::Zero();
      hash.forNearBuilt(p, [&](int id, const Eigen::Vector3d& q) {
        if (id != i) {
          const Eigen::Vector3d d = p - q;
          const double r2 = d.squaredNorm();
          if (r2 < reach * reach && r2 > 1e-24) {
            const double r = std::sqrt(r2);
            const double w = 1.0 - r / reach;
            push += w * w * w * d / r;
          }
        }
      });
      Eigen::Vector3d move = step_size * spacing * push;
      const double limit = 0.3 * spacing;
      if (move.norm() > limit)
        move *= limit / move.norm();
      const Eigen::Matrix<double, 3, 2> j = body.jacobian(param[u].x(), param[u].y());
      const Eigen::Matrix2d g = j.transpose() * j;
      Eigen::Vector2d delta = Eigen::Vector2d::Zero();
      if (std::abs(g.determinant()) > 1e-12 * g.squaredNorm())
        delta = g.ldlt().solve(j.transpose() * move);
      delta.y() = std::clamp(delta.y(), -0.5, 0.5); // near a pole a small move is a big turn
      step[u] = delta;
    }
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int i = 0; i < n; ++i) {
      const std::size_t u = static_cast<std::size_t>(i);
      Eigen::Vector2d& q = param[u];
      q += step[u];
      q.x() = std::clamp(q.x(), 1e-9, 1.0 - 1e-9);
      q.y() = std::fmod(q.y(), 2.0 * kPi);
      if (q.y() < 0.0)
        q.y() += 2.0 * kPi;
      pos[u] = body.point(q.x(), q.y());
    }
  }
}

BodySamples
throwAdaptiveDarts(const BodySurface& body, std::size_t wanted, double contrast, std::uint64_t seed, int threads)
{
  // The log density is a smooth field over the body scaled to [-ln(contrast) / 2,
  // ln(contrast) / 2]: higher in front and towards the chest and neck, lower at the
  // back and towards the hips. It changes over hundreds of spacings, so the sampling
  // stays blue noise locally.
  const auto shape = [](const Eigen::Vector3d& p) {
    const double front = p.y() / std::sqrt(p.x() * p.x() + p.y() * p.y() + 40.0 * 40.0);
    return 0.6 * front + 0.4 * std::cos(kPi * (p.z() - 600.0) / 450.0);
  };
  double low = shape(body.point(0.0, 0.0));
  double high = low;
  for (int i = 0; i <= 256; ++i)
    for (int k = 0; k < 256; ++k) {
      const double g = shape(body.point(i / 256.0, k * (2.0 * kPi / 256.0)));
      low = std::min(low, g);
      high = std::max(high, g);
    }
  const double half_log = 0.5 * std::log(std::max(contrast, 1.0));
  const auto log_density = [&](const Eigen::Vector3d& p) {
    const double g = high > low ? 2.0 * (shape(p) - low) / (high - low) - 1.0 : 0.0;
    return half_log * std::clamp(g, -1.0, 1.0);
  };
  const ParameterTable table(body, threads, [&](const Eigen::Vector3d& p) { return std::exp(log_density(p)); });
  // The density is wanted x exp(log density) / weightedArea, so the local lattice
  // spacing is hexSpacing(weightedArea, wanted) / sqrt(exp(log density)).
  const double spacing = hexSpacing(table.weightedArea(), double(wanted));
  const auto radius = [&](const Eigen::Vector3d& p) { return 0.7 * spacing * std::exp(-0.5 * log_density(p)); };
  BodySamples samples = throwDarts(body, table, wanted, seed, 0.7 * spacing * std::exp(0.5 * half_log), radius);
  sortForLocality(samples, spacing);
  return samples;
}

} // namespace crass::detail
