#include "body_sampling.h"

#include <crass/assess/synthetic_body.h>
#include <crass/filters/threads.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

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

constexpr double kBottom = 70.0;    // bottom dome: heights 0-70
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
  case 4: return {kNeckRadius, kNeckRadius, kNeckBase + s * (kNeckTop - kNeckBase)};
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

const char*
toString(BodySampling sampling)
{
  switch (sampling) {
  case BodySampling::Relaxed: return "relaxed";
  case BodySampling::Poisson: return "poisson";
  case BodySampling::Random: return "random";
  case BodySampling::Scanlines: return "scanlines";
  case BodySampling::Adaptive: return "adaptive";
  }
  return "relaxed";
}

BodySampling
bodySamplingFromString(const std::string& name)
{
  for (BodySampling s : {BodySampling::Relaxed, BodySampling::Poisson, BodySampling::Random, BodySampling::Scanlines,
                         BodySampling::Adaptive})
    if (name == toString(s))
      return s;
  throw std::invalid_argument("unknown body sampling '" + name + "' (relaxed, poisson, random, scanlines or adaptive)");
}

pcl::PointCloud<pcl::PointNormal>
makeBody(const BodyParameters& parameters)
{
  const BodySurface body;
  const std::size_t wanted = parameters.points;
  pcl::PointCloud<pcl::PointNormal> cloud;
  if (wanted == 0)
    return cloud;
  const int threads = resolveThreads(parameters.threads);

  detail::BodySamples samples;
  switch (parameters.sampling) {
  case BodySampling::Relaxed:
  case BodySampling::Poisson: {
    const detail::ParameterTable table(body, threads);
    const double spacing = detail::hexSpacing(table.area(), double(wanted));
    const double min_distance = 0.7 * spacing;
    samples = detail::throwDarts(body, table, wanted, parameters.seed, min_distance,
                                 [min_distance](const Eigen::Vector3d&) { return min_distance; });
    detail::sortForLocality(samples, spacing);
    if (parameters.sampling == BodySampling::Relaxed)
      detail::relax(body, samples, spacing, parameters.relaxation_iterations, threads);
    break;
  }
  case BodySampling::Random: {
    const detail::ParameterTable table(body, threads);
    samples = detail::drawIndependent(body, table, wanted, parameters.seed);
    detail::sortForLocality(samples, detail::hexSpacing(table.area(), double(wanted)));
    break;
  }
  case BodySampling::Scanlines:
    samples = detail::traceScanlines(body, detail::ParameterTable(body, threads).area(), wanted,
                                     parameters.scanline_spacing, parameters.seed, threads);
    break;
  case BodySampling::Adaptive:
    samples = detail::throwAdaptiveDarts(body, wanted, parameters.density_contrast, parameters.seed, threads);
    break;
  }

  const int n = static_cast<int>(samples.pos.size());
  cloud.resize(samples.pos.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int i = 0; i < n; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    pcl::PointNormal& p = cloud[u];
    p.getVector3fMap() = samples.pos[u].cast<float>();
    p.getNormalVector3fMap() = body.normal(samples.param[u].x(), samples.param[u].y()).cast<float>();
    p.curvature = 0.0f;
  }
  return cloud;
}

} // namespace crass
