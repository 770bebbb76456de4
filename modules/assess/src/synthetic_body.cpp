#include "spatial_hash.h"

#include <crass/assess/synthetic_body.h>
#include <crass/core/random.h>
#include <crass/filters/threads.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>

namespace crass {

namespace {

constexpr double kPi = EIGEN_PI;

double
smoothstep(double a, double b, double x)
{
  const double s = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

// The meridian profile: semi-axes (a along x, b along y) of the cross-section at
// height z. Six C1-joined segments; their parameter lengths follow their arc lengths
// (mm) so that t is close to arc length along the meridian.
struct Section {
  double a, b, z;
};

constexpr double kBottom = 70.0;   // bottom dome: heights 0-70
constexpr double kShoulder = 560.0; // torso wall: 70-560
constexpr double kNeckRadius = 55.0;
constexpr double kFillet = 20.0;
constexpr double kNeckBase = 640.0; // shoulder 560-620, fillet 620-640
constexpr double kNeckTop = 720.0;  // neck 640-720, top dome 720-750

constexpr std::array<double, 6> kSegmentLength{190.0, 490.0, 122.0, 31.4, 80.0, 68.0};

// Torso keyframes (height, half width, half depth): hips, waist, chest.
constexpr std::array<std::array<double, 3>, 5> kKeys{{{kBottom, 165.0, 115.0},
                                                      {160.0, 163.0, 112.0},
                                                      {330.0, 138.0, 96.0},
                                                      {470.0, 162.0, 112.0},
                                                      {kShoulder, 168.0, 104.0}}};

Eigen::Vector2d
torsoAxes(double z)
{
  for (std::size_t k = 0; k + 1 < kKeys.size(); ++k)
    if (z <= kKeys[k + 1][0] || k + 2 == kKeys.size()) {
      const double s = smoothstep(kKeys[k][0], kKeys[k + 1][0], z);
      return Eigen::Vector2d(kKeys[k][1] + s * (kKeys[k + 1][1] - kKeys[k][1]),
                             kKeys[k][2] + s * (kKeys[k + 1][2] - kKeys[k][2]));
    }
  return Eigen::Vector2d(kKeys.back()[1], kKeys.back()[2]);
}

double
totalLength()
{
  double sum = 0.0;
  for (double l : kSegmentLength)
    sum += l;
  return sum;
}

Section
section(double t)
{
  const double total = totalLength();
  double at = std::clamp(t, 0.0, 1.0) * total;
  std::size_t seg = 0;
  while (seg + 1 < kSegmentLength.size() && at > kSegmentLength[seg]) {
    at -= kSegmentLength[seg];
    ++seg;
  }
  const double s = std::clamp(at / kSegmentLength[seg], 0.0, 1.0);
  const Eigen::Vector2d hips = torsoAxes(kBottom);
  const Eigen::Vector2d top = torsoAxes(kShoulder);
  const double ring = kNeckRadius + kFillet;
  switch (seg) {
  case 0: { // bottom dome, a quarter ellipse from the pole up to the hips
    const double alpha = -0.5 * kPi + s * 0.5 * kPi;
    return {hips.x() * std::cos(alpha), hips.y() * std::cos(alpha), kBottom + kBottom * std::sin(alpha)};
  }
  case 1: {
    const double z = kBottom + s * (kShoulder - kBottom);
    const Eigen::Vector2d ab = torsoAxes(z);
    return {ab.x(), ab.y(), z};
  }
  case 2: { // shoulders: a quarter ellipse from the chest in to the fillet's ring
    const double alpha = s * 0.5 * kPi;
    return {ring + (top.x() - ring) * std::cos(alpha), ring + (top.y() - ring) * std::cos(alpha),
            kShoulder + (kNeckBase - kFillet - kShoulder) * std::sin(alpha)};
  }
  case 3: { // concave fillet into the neck
    const double beta = -0.5 * kPi - s * 0.5 * kPi;
    const double rho = ring + kFillet * std::cos(beta);
    return {rho, rho, kNeckBase + kFillet * std::sin(beta)};
  }
  case 4:
    return {kNeckRadius, kNeckRadius, kNeckBase + s * (kNeckTop - kNeckBase)};
  default: { // top dome
    const double alpha = s * 0.5 * kPi;
    const double rho = kNeckRadius * std::cos(alpha);
    return {rho, rho, kNeckTop + 30.0 * std::sin(alpha)};
  }
  }
}

// A Gaussian bump in (arc length around, height) coordinates centred on angle
// `centre` (radians), offset `s0` along the arc (mm) and height `z0`.
struct Bump {
  double centre, s0, z0, amplitude, sigma_s, sigma_z;
};

constexpr double kFront = 0.5 * kPi;
constexpr double kBack = -0.5 * kPi;

const std::array<Bump, 17> kBumps{{
    {kFront, 0.0, BodySurface::kNavelHeight, -9.0, 6.0, 6.0}, // navel
    {kFront, -34.0, 355.0, 2.5, 18.0, 20.0},                  // abdominal muscles
    {kFront, 34.0, 355.0, 2.5, 18.0, 20.0},
    {kFront, -34.0, 405.0, 2.5, 18.0, 20.0},
    {kFront, 34.0, 405.0, 2.5, 18.0, 20.0},
    {kFront, -34.0, 455.0, 2.5, 18.0, 20.0},
    {kFront, 34.0, 455.0, 2.5, 18.0, 20.0},
    {kFront, -78.0, 505.0, 9.0, 50.0, 38.0}, // pectorals
    {kFront, 78.0, 505.0, 9.0, 50.0, 38.0},
    {kBack, 0.0, 350.0, -4.0, 12.0, 200.0}, // spine groove
    {kBack, -75.0, 480.0, 6.0, 40.0, 45.0}, // shoulder blades
    {kBack, 75.0, 480.0, 6.0, 40.0, 45.0},
    {kBack, -62.0, 165.0, 12.0, 48.0, 45.0}, // buttocks
    {kBack, 62.0, 165.0, 12.0, 48.0, 45.0},
    {0.0, 0.0, 300.0, -3.0, 60.0, 50.0}, // flanks drawn in at the waist
    {kPi, 0.0, 300.0, -3.0, 60.0, 50.0},
    {kFront, 0.0, 240.0, 4.0, 70.0, 45.0}, // lower belly
}};

// Radial (horizontal) displacement of the torso wall, mm.
double
relief(double a, double b, double z, double v)
{
  const double window = smoothstep(90.0, 130.0, z) * (1.0 - smoothstep(555.0, 600.0, z));
  if (window <= 0.0)
    return 0.0;
  const double around = std::sqrt(0.5 * (a * a + b * b));
  double d = 0.6 * std::sin(5.0 * v) * std::sin(2.0 * kPi * z / 110.0); // ripple
  for (const Bump& bump : kBumps) {
    const double s = std::remainder(v - bump.centre, 2.0 * kPi) * around - bump.s0;
    const double h = z - bump.z0;
    const double e = 0.5 * (s * s / (bump.sigma_s * bump.sigma_s) + h * h / (bump.sigma_z * bump.sigma_z));
    if (e < 30.0)
      d += bump.amplitude * std::exp(-e);
  }
  return window * d;
}

} // namespace

Eigen::Vector3d
BodySurface::point(double t, double v) const
{
  const Section s = section(t);
  const double c = std::cos(v);
  const double sn = std::sin(v);
  const double d = relief(s.a, s.b, s.z, v);
  return Eigen::Vector3d(s.a * c + d * c, s.b * sn + d * sn, s.z);
}

Eigen::Matrix<double, 3, 2>
BodySurface::jacobian(double t, double v) const
{
  constexpr double h = 1e-6;
  Eigen::Matrix<double, 3, 2> j;
  // One-sided at the poles, where t must stay in [0, 1].
  const double t0 = std::max(0.0, t - h);
  const double t1 = std::min(1.0, t + h);
  j.col(0) = (point(t1, v) - point(t0, v)) / (t1 - t0);
  j.col(1) = (point(t, v + h) - point(t, v - h)) / (2.0 * h);
  return j;
}

Eigen::Vector3d
BodySurface::normal(double t, double v) const
{
  const Eigen::Matrix<double, 3, 2> j = jacobian(t, v);
  const Eigen::Vector3d n = j.col(1).cross(j.col(0));
  // At a pole the v derivative vanishes; the dome's normal there is vertical.
  if (n.norm() < 1e-3 * j.col(0).norm())
    return Eigen::Vector3d(0.0, 0.0, t < 0.5 ? -1.0 : 1.0);
  return n.normalized();
}

Eigen::Vector3d
BodySurface::pointAt(double z, double v) const
{
  const double zc = std::clamp(z, kBottom, kShoulder);
  const double t = (kSegmentLength[0] + (zc - kBottom) / (kShoulder - kBottom) * kSegmentLength[1]) / totalLength();
  return point(t, v);
}

std::vector<std::pair<std::string, Eigen::Vector3d>>
BodySurface::landmarks() const
{
  const double neck_t = 1.0 - (kSegmentLength[5] + 0.5 * kSegmentLength[4]) / totalLength();
  return {{"navel", pointAt(kNavelHeight, kFront)},
          {"abdomen", pointAt(405.0, kFront)},
          {"chest", pointAt(505.0, kFront - 78.0 / 150.0)},
          {"back", pointAt(380.0, kBack)},
          {"side", pointAt(330.0, 0.0)},
          {"hip", pointAt(165.0, kBack + 62.0 / 140.0)},
          {"neck", point(neck_t, kFront)}};
}

pcl::PointCloud<pcl::PointNormal>
makeBody(const BodyParameters& parameters)
{
  const BodySurface body;
  const std::size_t wanted = parameters.points;
  pcl::PointCloud<pcl::PointNormal> cloud;
  if (wanted == 0)
    return cloud;

  // Area of each cell of a parameter grid, for area-weighted candidates.
  const int nt = 1024;
  const int nv = 1024;
  const double dt = 1.0 / nt;
  const double dv = 2.0 * kPi / nv;
  std::vector<double> cumulative(static_cast<std::size_t>(nt) * nv);
  const int threads = resolveThreads(parameters.threads);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int i = 0; i < nt; ++i)
    for (int k = 0; k < nv; ++k) {
      const Eigen::Matrix<double, 3, 2> j = body.jacobian((i + 0.5) * dt, (k + 0.5) * dv);
      cumulative[static_cast<std::size_t>(i) * nv + static_cast<std::size_t>(k)] =
          j.col(0).cross(j.col(1)).norm() * dt * dv;
    }
  for (std::size_t c = 1; c < cumulative.size(); ++c)
    cumulative[c] += cumulative[c - 1];
  const double area = cumulative.back();

  // Target spacing: the hexagonal lattice of `wanted` points on this area.
  const double spacing = std::sqrt(2.0 * area / (std::sqrt(3.0) * double(wanted)));
  const double min_distance = 0.7 * spacing;

  // Dart throwing: accept a candidate when no accepted point is within min_distance.
  std::vector<Eigen::Vector2d> param;
  std::vector<Eigen::Vector3d> pos;
  param.reserve(wanted);
  pos.reserve(wanted);
  {
    detail::SpatialHash hash(min_distance, wanted);
    SplitMix64 random(parameters.seed);
    const double r2 = min_distance * min_distance;
    const std::size_t max_candidates = 12 * wanted;
    for (std::size_t c = 0; c < max_candidates && pos.size() < wanted; ++c) {
      const double pick = random.uniform() * area;
      const std::size_t cell = static_cast<std::size_t>(
          std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
      const std::size_t ci = std::min(cell, cumulative.size() - 1);
      const double t = (double(ci / nv) + random.uniform()) * dt;
      const double v = (double(ci % nv) + random.uniform()) * dv;
      const Eigen::Vector3d p = body.point(t, v);
      bool free = true;
      hash.forNear(p, [&](int id) {
        if ((pos[static_cast<std::size_t>(id)] - p).squaredNorm() < r2) {
          free = false;
          return false;
        }
        return true;
      });
      if (free) {
        hash.insert(static_cast<int>(pos.size()), p);
        param.emplace_back(t, v);
        pos.push_back(p);
      }
    }
  }

  // Sort the points along a coarse grid (z, then angle) so that neighbours are near
  // in memory during the relaxation.
  {
    std::vector<std::size_t> order(pos.size());
    for (std::size_t i = 0; i < order.size(); ++i)
      order[i] = i;
    std::vector<std::pair<long, double>> key(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i)
      key[i] = {static_cast<long>(std::floor(pos[i].z() / (4.0 * spacing))), std::atan2(pos[i].y(), pos[i].x())};
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    std::vector<Eigen::Vector2d> sorted_param(pos.size());
    std::vector<Eigen::Vector3d> sorted_pos(pos.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      sorted_param[i] = param[order[i]];
      sorted_pos[i] = pos[order[i]];
    }
    param.swap(sorted_param);
    pos.swap(sorted_pos);
  }

  // Tangential repulsion; every point moves in (t, v), so it stays
  // on the surface. Displacements are computed for all points, then applied, so the
  // result does not depend on the thread count.
  // A soft kernel reaching 2.5 spacings: its pressure closes the gaps that dart
  // throwing leaves, which a kernel within the first ring of neighbours cannot (that
  // leaves a jammed glass whose gaps crass rightly takes for small holes).
  const double reach = 2.5 * spacing;
  const double step_size = 0.75;
  const int n = static_cast<int>(pos.size());
  std::vector<Eigen::Vector2d> step(pos.size());
  for (int iteration = 0; iteration < parameters.relaxation_iterations; ++iteration) {
    detail::SpatialHash hash(reach, pos.size());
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

  cloud.resize(pos.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int i = 0; i < n; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    pcl::PointNormal& p = cloud[u];
    p.getVector3fMap() = pos[u].cast<float>();
    p.getNormalVector3fMap() = body.normal(param[u].x(), param[u].y()).cast<float>();
    p.curvature = 0.0f;
  }
  return cloud;
}

} // namespace crass
