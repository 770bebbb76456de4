// The sampling modes of crass::makeBody: each keeps its points on the analytic surface
// with exact normals, and its nearest-neighbour statistics match its contract.

#include <crass/assess/synthetic.h>
#include <crass/assess/synthetic_body.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Dense>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <sstream>

using namespace crass;

namespace {

constexpr std::size_t kPoints = 20000;

pcl::PointCloud<pcl::PointNormal>
sampledBody(BodySampling sampling, std::size_t points = kPoints, unsigned threads = 0, std::uint64_t seed = 1)
{
  BodyParameters p;
  p.points = points;
  p.sampling = sampling;
  p.seed = seed;
  p.threads = threads;
  return makeBody(p);
}

// One cloud per mode at the default parameters, made once for all the tests below.
const pcl::PointCloud<pcl::PointNormal>&
body(BodySampling sampling)
{
  static std::map<BodySampling, pcl::PointCloud<pcl::PointNormal>> made;
  auto found = made.find(sampling);
  if (found == made.end())
    found = made.emplace(sampling, sampledBody(sampling)).first;
  return found->second;
}

double
quantile(std::vector<double> values, double q)
{
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(q * double(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

// Nearest-neighbour statistics in AMD (the mean nearest-neighbour distance).
struct Neighbours {
  double amd = 0.0;
  double p01 = 0.0, p50 = 0.0, p99 = 0.0;
  double variation = 0.0; // std / mean of the nearest-neighbour distance
  // Median distance to the nearest neighbour off the nearest one's direction (more than
  // 60 degrees from it in the tangent plane) over the median nearest distance: about
  // 1.1 on isotropic samplings, the line gap over the point gap on scan lines.
  double anisotropy = 0.0;
  // The 95 % quantile over the 5 % one of the mean nearest distance in cubes of 15 AMD
  // (about 200 points each): about 1 for a uniform density.
  double regional_spread = 0.0;
  // The nearest distance over the local spacing (the mean distance to the 6 nearest):
  // blue noise keeps it tight whatever the density.
  double relative_p01 = 0.0, relative_variation = 0.0;
};

double
variationOf(const std::vector<double>& values)
{
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
  double sum2 = 0.0;
  for (double v : values)
    sum2 += (v - mean) * (v - mean);
  return std::sqrt(sum2 / double(values.size())) / mean;
}

Neighbours
neighbours(const pcl::PointCloud<pcl::PointNormal>& cloud)
{
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(cloud.makeShared());
  std::vector<double> nearest, across, local, relative;
  pcl::Indices nn;
  std::vector<float> d2;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    tree.nearestKSearch(cloud[i], 13, nn, d2);
    const Eigen::Vector3d p = cloud[i].getVector3fMap().cast<double>();
    const Eigen::Vector3d n = cloud[i].getNormalVector3fMap().cast<double>();
    const auto tangent = [&](std::size_t k) {
      const Eigen::Vector3d d = cloud[static_cast<std::size_t>(nn[k])].getVector3fMap().cast<double>() - p;
      return Eigen::Vector3d(d - d.dot(n) * n);
    };
    nearest.push_back(std::sqrt(double(d2[1])));
    const Eigen::Vector3d first = tangent(1).normalized();
    for (std::size_t k = 2; k < nn.size(); ++k)
      if (std::abs(tangent(k).normalized().dot(first)) < 0.5) {
        across.push_back(std::sqrt(double(d2[k])));
        break;
      }
    double sum = 0.0;
    for (std::size_t k = 1; k <= 6; ++k)
      sum += std::sqrt(double(d2[k]));
    local.push_back(sum / 6.0);
    relative.push_back(nearest.back() / local.back());
  }
  Neighbours s;
  s.amd = std::accumulate(nearest.begin(), nearest.end(), 0.0) / double(nearest.size());
  s.p01 = quantile(nearest, 0.01) / s.amd;
  s.p50 = quantile(nearest, 0.5) / s.amd;
  s.p99 = quantile(nearest, 0.99) / s.amd;
  s.variation = variationOf(nearest);
  s.anisotropy = quantile(across, 0.5) / quantile(nearest, 0.5);
  std::map<std::array<long, 3>, std::pair<double, int>> cubes;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f c = cloud[i].getVector3fMap() / float(15.0 * s.amd);
    auto& cube =
        cubes[{std::lround(std::floor(c.x())), std::lround(std::floor(c.y())), std::lround(std::floor(c.z()))}];
    cube.first += nearest[i];
    ++cube.second;
  }
  std::vector<double> regional;
  for (const auto& [key, cube] : cubes)
    if (cube.second >= 50)
      regional.push_back(cube.first / cube.second);
  s.regional_spread = quantile(regional, 0.95) / quantile(regional, 0.05);
  s.relative_p01 = quantile(relative, 0.01);
  s.relative_variation = variationOf(relative);
  return s;
}

std::string
describe(const Neighbours& s)
{
  std::ostringstream out;
  out << "AMD " << s.amd << ", nearest 1/50/99 % " << s.p01 << " " << s.p50 << " " << s.p99 << " AMD, std/mean "
      << s.variation << ", anisotropy " << s.anisotropy << ", regional spread " << s.regional_spread
      << ", nearest/local 1 % " << s.relative_p01 << " std/mean " << s.relative_variation;
  return out.str();
}

// Projects points onto the analytic surface: the nearest node of a parameter grid,
// then Gauss-Newton in (t, v).
class SurfaceProjection {
public:
  SurfaceProjection()
  {
    grid_.reset(new pcl::PointCloud<pcl::PointXYZ>);
    for (int i = 0; i <= kSteps; ++i)
      for (int k = 0; k < kSteps; ++k) {
        const Eigen::Vector2d q(double(i) / kSteps, k * 2.0 * EIGEN_PI / kSteps);
        const Eigen::Vector3d p = body_.point(q.x(), q.y());
        grid_->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
        param_.push_back(q);
      }
    tree_.setInputCloud(grid_);
  }

  struct Foot {
    double distance;
    Eigen::Vector3d normal;
  };

  Foot
  project(const Eigen::Vector3d& p) const
  {
    pcl::Indices nn;
    std::vector<float> d2;
    tree_.nearestKSearch(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())), 1, nn, d2);
    Eigen::Vector2d q = param_[static_cast<std::size_t>(nn[0])];
    for (int iteration = 0; iteration < 30; ++iteration) {
      const Eigen::Matrix<double, 3, 2> j = body_.jacobian(q.x(), q.y());
      const Eigen::Matrix2d g = j.transpose() * j + 1e-9 * Eigen::Matrix2d::Identity();
      const Eigen::Vector2d step = g.ldlt().solve(j.transpose() * (p - body_.point(q.x(), q.y())));
      q += step;
      q.x() = std::clamp(q.x(), 0.0, 1.0);
      if (step.norm() < 1e-13)
        break;
    }
    return {(p - body_.point(q.x(), q.y())).norm(), body_.normal(q.x(), q.y())};
  }

private:
  static constexpr int kSteps = 512;
  BodySurface body_;
  pcl::PointCloud<pcl::PointXYZ>::Ptr grid_;
  std::vector<Eigen::Vector2d> param_;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
};

const SurfaceProjection&
projection()
{
  static const SurfaceProjection instance;
  return instance;
}

// The largest distance to the analytic surface (mm) and the smallest agreement of a
// normal with the surface's, over every 7th point away from the poles (where the
// projection's (t, v) degenerate).
struct OnSurface {
  double distance = 0.0;
  double agreement = 1.0;
  double rms = 0.0;
};

OnSurface
onSurface(const pcl::PointCloud<pcl::PointNormal>& cloud)
{
  OnSurface r;
  double sum2 = 0.0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < cloud.size(); i += 7) {
    const Eigen::Vector3d p = cloud[i].getVector3fMap().cast<double>();
    if (p.head<2>().norm() < 5.0)
      continue;
    const SurfaceProjection::Foot foot = projection().project(p);
    r.distance = std::max(r.distance, foot.distance);
    r.agreement = std::min(r.agreement, foot.normal.dot(cloud[i].getNormalVector3fMap().cast<double>()));
    sum2 += foot.distance * foot.distance;
    ++checked;
  }
  r.rms = std::sqrt(sum2 / double(checked));
  return r;
}

bool
identical(const pcl::PointCloud<pcl::PointNormal>& a, const pcl::PointCloud<pcl::PointNormal>& b)
{
  return a.size() == b.size() &&
         std::memcmp(a.points.data(), b.points.data(), a.size() * sizeof(pcl::PointNormal)) == 0;
}

// A mode's promise on the nearest-neighbour distance (in AMD) as closed ranges.
struct Range {
  double low, high;
};

struct Contract {
  Range variation; // std / mean
  Range p01, p99;  // quantiles
  Range anisotropy;
};

void
checkWithin(double value, Range range, const char* what)
{
  INFO(what << " " << value << " in [" << range.low << ", " << range.high << "]");
  CHECK(value >= range.low);
  CHECK(value <= range.high);
}

// What every mode promises: the wanted count, every point on the analytic surface with
// the surface's unit outward normal, the same cloud for a seed whatever the threads;
// and what this one promises about its spacing. Returns the statistics for more checks.
Neighbours
checkContract(BodySampling mode, const Contract& contract)
{
  const auto& cloud = body(mode);
  REQUIRE(cloud.size() == kPoints);
  const OnSurface r = onSurface(cloud);
  // Float storage rounds a coordinate of up to 750 mm by up to 3e-5 mm.
  CHECK(r.distance < 2e-4);
  CHECK(r.agreement > 1.0 - 1e-5);
  double outward = 0.0;
  double worst_unit = 0.0;
  for (const auto& p : cloud) {
    worst_unit = std::max(worst_unit, std::abs(double(p.getNormalVector3fMap().norm()) - 1.0));
    outward += p.getNormalVector3fMap().cast<double>().dot(p.getVector3fMap().cast<double>() -
                                                           Eigen::Vector3d(0.0, 0.0, 350.0));
  }
  CHECK(worst_unit < 1e-5);
  CHECK(outward > 0.0);

  const auto one = sampledBody(mode, 5000, 1);
  CHECK(one.size() == 5000);
  CHECK(identical(one, sampledBody(mode, 5000, 2)));
  CHECK(!identical(one, sampledBody(mode, 5000, 2, 8)));

  const Neighbours s = neighbours(cloud);
  INFO(toString(mode) << ": " << describe(s));
  checkWithin(s.variation, contract.variation, "std/mean");
  checkWithin(s.p01, contract.p01, "1 % quantile");
  checkWithin(s.p99, contract.p99, "99 % quantile");
  checkWithin(s.anisotropy, contract.anisotropy, "anisotropy");
  return s;
}

BodyParameters
parametersFor(BodySampling sampling)
{
  BodyParameters p;
  p.points = kPoints;
  p.sampling = sampling;
  return p;
}

constexpr Range kIsotropic{1.0, 1.4};

const std::vector<BodySampling> kModes{BodySampling::Relaxed, BodySampling::Poisson, BodySampling::Random,
                                       BodySampling::Scanlines, BodySampling::Adaptive};

} // namespace

TEST_CASE("BodySampling names", "[body_sampling]")
{
  for (BodySampling s : kModes)
    CHECK(bodySamplingFromString(toString(s)) == s);
  CHECK(std::string(toString(BodyParameters().sampling)) == "relaxed");
  CHECK_THROWS_AS(bodySamplingFromString("grid"), std::invalid_argument);
}

TEST_CASE("The surface check sees noise along the normals", "[body_sampling]")
{
  auto cloud = body(BodySampling::Random);
  const double amd = neighbours(cloud).amd;
  addNormalNoise(cloud, 0.25 * amd, 3);
  const OnSurface r = onSurface(cloud);
  CHECK(r.rms == Approx(0.25 * amd).epsilon(0.1));
  CHECK(r.agreement > 0.999); // the normals stay those of the true surface
}

TEST_CASE("Relaxed sampling is today's: near-hexagonal, the same points as before", "[body_sampling]")
{
  checkContract(BodySampling::Relaxed, {{0.0, 0.07}, {0.85, 1.0}, {1.0, 1.15}, kIsotropic});
  // Points of `crass synth body --points 20000` (seed 1) as written before the
  // sampling modes.
  const auto& cloud = body(BodySampling::Relaxed);
  const std::vector<std::pair<std::size_t, Eigen::Vector3f>> before{{0, {-122.044243f, -1.26159263f, 22.8977661f}},
                                                                    {7777, {88.0672913f, -84.5196915f, 255.121109f}},
                                                                    {19999,
                                                                     {-16.6463184f, -0.116510838f, 748.592896f}}};
  for (const auto& [i, point] : before) {
    INFO("point " << i);
    CHECK((cloud[i].getVector3fMap() - point).norm() < 1e-3f);
  }
}

TEST_CASE("Poisson sampling is the dart throwing alone", "[body_sampling]")
{
  // No two points closer than 0.7 target spacings, about 0.8 AMD.
  checkContract(BodySampling::Poisson, {{0.06, 0.14}, {0.78, 1.0}, {1.0, 1.6}, kIsotropic});
  BodyParameters p = parametersFor(BodySampling::Poisson);
  p.points = 5000;
  const auto poisson = makeBody(p);
  p.sampling = BodySampling::Relaxed;
  p.relaxation_iterations = 0;
  CHECK(identical(poisson, makeBody(p)));
}

TEST_CASE("Random sampling spreads nearest neighbours like a Poisson process", "[body_sampling]")
{
  // Rayleigh: std/mean 0.523, 1 % at 0.113 and 99 % at 2.42 of the mean. Its
  // anisotropy measure means little (the second direction's neighbour is far).
  checkContract(BodySampling::Random, {{0.48, 0.57}, {0.0, 0.2}, {2.0, 3.0}, {1.0, 10.0}});
}

TEST_CASE("Scan lines are farther apart than the points along them", "[body_sampling]")
{
  // Lines 2.5 point gaps apart; along a line the gaps are even but for the jitter.
  checkContract(BodySampling::Scanlines, {{0.0, 0.12}, {0.7, 1.0}, {1.0, 1.3}, {2.2, 3.0}});
  BodyParameters p = parametersFor(BodySampling::Scanlines);
  p.scanline_spacing = 4.0;
  const Neighbours wide = neighbours(makeBody(p));
  INFO(describe(wide));
  checkWithin(wide.anisotropy, {3.5, 4.6}, "anisotropy at 4");
}

TEST_CASE("Adaptive sampling varies its density smoothly and stays blue noise locally", "[body_sampling]")
{
  const Neighbours s = checkContract(BodySampling::Adaptive, {{0.14, 0.3}, {0.5, 0.85}, {1.3, 2.0}, kIsotropic});
  const Neighbours poisson = neighbours(body(BodySampling::Poisson));
  INFO("adaptive: " << describe(s));
  INFO("poisson: " << describe(poisson));
  // A density contrast of 4 makes the spacing vary by about 2.
  CHECK(s.regional_spread > 1.6);
  CHECK(poisson.regional_spread < 1.15);
  // Locally the nearest neighbour is as regular as in the uniform dart throwing.
  CHECK(s.relative_variation < 1.3 * poisson.relative_variation);
  CHECK(s.relative_p01 > 0.8 * poisson.relative_p01);

  BodyParameters p = parametersFor(BodySampling::Adaptive);
  p.density_contrast = 1.0;
  const Neighbours uniform = neighbours(makeBody(p));
  INFO("contrast 1: " << describe(uniform));
  CHECK(uniform.regional_spread < 1.15);
}

// Not run by ctest: the figures quoted in crass synth --help and the docs, measured on
// 1M points (test_assess "[.body_sampling_stats]").
TEST_CASE("Nearest-neighbour statistics of a 1M-point body", "[.body_sampling_stats]")
{
  for (BodySampling mode : kModes) {
    const auto start = std::chrono::steady_clock::now();
    const auto cloud = sampledBody(mode, 1000000, 0, 1);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    WARN(toString(mode) << ": " << cloud.size() << " points in " << seconds << " s; " << describe(neighbours(cloud)));
  }
}
