#include "fixtures.h"

#include <crass/core/random.h>
#include <crass/filters/normal_estimation.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;
using Orientation = crass::NormalOrientation;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// The cloud with its normals and curvature set to NaN, as a scan without normals
/// arrives; the true normals are returned in `truth`.
Cloud::Ptr
withoutNormals(const Cloud& cloud, std::vector<Eigen::Vector3f>* truth = nullptr)
{
  auto out = std::make_shared<Cloud>(cloud);
  if (truth)
    truth->clear();
  for (auto& p : *out) {
    if (truth)
      truth->push_back(p.getNormalVector3fMap());
    p.normal_x = p.normal_y = p.normal_z = p.curvature = kNaN;
  }
  return out;
}

/// A torus around the z axis (radii R about the axis, r of the tube), area-uniform
/// random points, exact outward normals.
Cloud
makeTorus(std::size_t points, double big_r, double small_r, std::uint64_t seed)
{
  crass::SplitMix64 random(seed);
  Cloud cloud;
  while (cloud.size() < points) {
    const double u = 2.0 * EIGEN_PI * random.uniform();
    const double v = 2.0 * EIGEN_PI * random.uniform();
    // The area element grows with the distance from the axis.
    if (random.uniform() * (big_r + small_r) > big_r + small_r * std::cos(v))
      continue;
    const Eigen::Vector3d n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    const Eigen::Vector3d c(big_r * std::cos(u), big_r * std::sin(u), 0.0);
    const Eigen::Vector3d p = c + small_r * n;
    pcl::PointNormal q;
    q.getVector3fMap() = p.cast<float>();
    q.getNormalVector3fMap() = n.cast<float>();
    q.curvature = 0.0f;
    cloud.push_back(q);
  }
  return cloud;
}

Cloud
estimate(const Cloud::Ptr& cloud, const crass::NormalEstimationParameters& parameters = {}, unsigned int threads = 2)
{
  crass::NormalEstimation<pcl::PointNormal> ne;
  ne.setInputCloud(cloud);
  ne.setParameters(parameters);
  ne.setNumberOfThreads(threads);
  Cloud out;
  ne.filter(out);
  return out;
}

/// Share of points whose estimated normal lies within `degrees` of the true one, and
/// the number pointing against it (dot < 0).
struct Agreement {
  double within = 0.0;
  std::size_t against = 0;
};

Agreement
agreement(const Cloud& out, const std::vector<Eigen::Vector3f>& truth, double degrees)
{
  const double cos_max = std::cos(degrees / 180.0 * EIGEN_PI);
  Agreement a;
  std::size_t within = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Eigen::Vector3f n = out[i].getNormalVector3fMap();
    const float c = n.dot(truth[i]);
    within += c >= cos_max;
    a.against += c < 0.0f;
  }
  a.within = double(within) / double(out.size());
  return a;
}

bool
sameBits(const Cloud& a, const Cloud& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(pcl::PointNormal)) == 0;
}

} // namespace

TEST_CASE("normals of a sphere are accurate and point outward", "[normal_estimation]")
{
  std::vector<Eigen::Vector3f> truth;
  const auto cloud = withoutNormals(crass::makeSphere(40000, 50.0), &truth);
  const Cloud input = *cloud;
  crass::NormalEstimation<pcl::PointNormal> ne;
  ne.setInputCloud(cloud);
  Cloud out;
  ne.filter(out);
  REQUIRE(out.size() == cloud->size());
  CHECK(ne.getResolvedAmd() > 0.0);
  CHECK(ne.getComponentCount() == 1);
  const Agreement a = agreement(out, truth, 5.0);
  INFO("within 5 degrees: " << a.within);
  CHECK(a.within >= 0.99);
  CHECK(a.against == 0);
  std::size_t bad_curvature = 0, moved = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    bad_curvature += !(out[i].curvature >= 0.0f && out[i].curvature < 0.05f);
    moved += std::memcmp(out[i].data, input[i].data, sizeof(out[i].data)) != 0;
    REQUIRE(ne.getComponentLabels()[i] == 0);
  }
  CHECK(bad_curvature == 0);
  CHECK(moved == 0);              // xyz bit-identical
  CHECK(sameBits(*cloud, input)); // the input untouched
}

TEST_CASE("normals of a torus all point outward", "[normal_estimation]")
{
  std::vector<Eigen::Vector3f> truth;
  const auto cloud = withoutNormals(makeTorus(40000, 3.0, 1.0, 17), &truth);
  const Cloud out = estimate(cloud);
  const Agreement a = agreement(out, truth, 10.0);
  INFO("within 10 degrees: " << a.within);
  CHECK(a.against == 0);
  CHECK(a.within >= 0.99);

  // Per point, away from the centroid, is wrong on the inner side of the hole: that
  // is why orientation propagates.
  crass::NormalEstimationParameters naive;
  naive.orient = false;
  CHECK(agreement(estimate(cloud, naive), truth, 10.0).against > 1000);
}

TEST_CASE("a noisy plane seen from above gets normals pointing up", "[normal_estimation]")
{
  auto cloud = crass::makeHexPlane(80.0, 60.0, 1.0).makeShared();
  crass::SplitMix64 random(3);
  for (auto& p : *cloud)
    p.z = static_cast<float>(0.15 * (2.0 * random.uniform() - 1.0));
  cloud = withoutNormals(*cloud);
  crass::NormalEstimationParameters parameters;
  parameters.orientation = Orientation::Viewpoint;
  parameters.viewpoint = Eigen::Vector3d(40.0, 30.0, 100.0);
  for (bool orient : {true, false}) {
    parameters.orient = orient;
    const Cloud out = estimate(cloud, parameters);
    std::size_t down = 0, tilted = 0;
    for (const auto& p : out) {
      down += !(p.normal_z > 0.0f);
      tilted += !(p.normal_z > 0.9f);
    }
    INFO("orient " << orient);
    CHECK(down == 0);
    CHECK(double(tilted) < 0.01 * double(out.size()));
  }

  // Seen from below, the other way.
  parameters.orient = true;
  parameters.viewpoint = Eigen::Vector3d(40.0, 30.0, -100.0);
  std::size_t up = 0;
  for (const auto& p : estimate(cloud, parameters))
    up += !(p.normal_z < 0.0f);
  CHECK(up == 0);
}

TEST_CASE("two disconnected spheres are each oriented outward", "[normal_estimation]")
{
  Cloud both = crass::makeSphere(20000, 10.0);
  Cloud second = crass::makeSphere(15000, 6.0);
  for (auto& p : second)
    p.x += 30.0f;
  both += second;
  std::vector<Eigen::Vector3f> truth;
  const auto cloud = withoutNormals(both, &truth);
  crass::NormalEstimation<pcl::PointNormal> ne;
  ne.setInputCloud(cloud);
  Cloud out;
  ne.filter(out);
  CHECK(ne.getComponentCount() == 2);
  CHECK(ne.getComponentLabels().front() == 0);
  CHECK(ne.getComponentLabels().back() == 1);
  const Agreement a = agreement(out, truth, 5.0);
  CHECK(a.against == 0);
  CHECK(a.within >= 0.99);
}

TEST_CASE("normal estimation does not depend on the thread count", "[normal_estimation]")
{
  const auto cloud = withoutNormals(makeTorus(30000, 3.0, 1.0, 5));
  const Cloud one = estimate(cloud, {}, 1);
  const Cloud two = estimate(cloud, {}, 2);
  CHECK(sameBits(one, two));
  crass::NormalEstimationParameters keep;
  keep.orientation = Orientation::Keep;
  CHECK(sameBits(estimate(cloud, keep, 1), estimate(cloud, keep, 2)));
}

TEST_CASE("Keep follows the input's signs and spreads them", "[normal_estimation]")
{
  // Inward normals on every fifth point, none elsewhere: all come out inward.
  std::vector<Eigen::Vector3f> truth;
  auto cloud = withoutNormals(crass::makeSphere(30000, 20.0), &truth);
  for (std::size_t i = 0; i < cloud->size(); i += 5)
    (*cloud)[i].getNormalVector3fMap() = -truth[i];
  crass::NormalEstimationParameters keep;
  keep.orientation = Orientation::Keep;
  const Cloud out = estimate(cloud, keep);
  for (auto& t : truth)
    t = -t;
  const Agreement a = agreement(out, truth, 5.0);
  CHECK(a.against == 0);
  CHECK(a.within >= 0.99);

  // Without orientation only the points with an input normal are sure to agree.
  keep.orient = false;
  const Cloud plain = estimate(cloud, keep);
  for (std::size_t i = 0; i < cloud->size(); i += 5)
    REQUIRE(plain[i].getNormalVector3fMap().dot(truth[i]) > 0.0f);

  // With no input normal at all, Keep falls back to Outward.
  keep.orient = true;
  const Agreement fallback = agreement(estimate(withoutNormals(*cloud), keep), truth, 5.0);
  CHECK(fallback.against == cloud->size());
}

TEST_CASE("non-finite points survive normal estimation", "[normal_estimation]")
{
  std::vector<Eigen::Vector3f> truth;
  auto cloud = withoutNormals(crass::makeSphere(20000, 30.0), &truth);
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < cloud->size(); i += 97)
    (*cloud)[i].x = (i % 2 == 0) ? kNaN : inf;
  const Cloud input = *cloud;
  const Cloud out = estimate(cloud);
  REQUIRE(out.size() == input.size());
  std::size_t against = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    REQUIRE(std::memcmp(out[i].data, input[i].data, sizeof(out[i].data)) == 0);
    if (i % 97 == 0) {
      CHECK(!std::isfinite(out[i].x));
      CHECK(std::isnan(out[i].normal_x));
      CHECK(std::isnan(out[i].curvature));
    }
    else
      against += !(out[i].getNormalVector3fMap().dot(truth[i]) > 0.0f);
  }
  CHECK(against == 0);
}

TEST_CASE("sparse points fall back to their nearest neighbours", "[normal_estimation]")
{
  // A plane and, above it, a small square of four points with only three neighbours
  // each within the radius: they use their min_neighbours nearest, which reach the
  // plane, and so join its component.
  auto cloud = withoutNormals(crass::makeHexPlane(30.0, 30.0, 1.0));
  for (int i = 0; i < 4; ++i) {
    pcl::PointNormal p = cloud->front();
    p.x = 15.0f + 0.4f * float(i % 2);
    p.y = 15.0f + 0.4f * float(i / 2);
    p.z = 4.0f;
    cloud->push_back(p);
  }
  crass::NormalEstimation<pcl::PointNormal> ne;
  ne.setInputCloud(cloud);
  crass::NormalEstimationParameters parameters;
  parameters.orientation = Orientation::Viewpoint;
  parameters.viewpoint = Eigen::Vector3d(15.0, 15.0, 50.0);
  ne.setParameters(parameters);
  Cloud out;
  ne.filter(out);
  REQUIRE(out.size() == cloud->size());
  CHECK(ne.getComponentCount() == 1);
  for (std::size_t i = out.size() - 4; i < out.size(); ++i) {
    CHECK(std::isfinite(out[i].normal_x));
    CHECK(out[i].getNormalVector3fMap().norm() == Approx(1.0f).margin(1e-5));
    CHECK(out[i].curvature >= 0.0f);
    CHECK(out[i].curvature <= 1.0f / 3.0f + 1e-6f);
  }
  std::size_t up = 0;
  for (std::size_t i = 0; i + 4 < out.size(); ++i)
    up += out[i].normal_z > 0.99f;
  CHECK(up == out.size() - 4);
}

TEST_CASE("the orientation graph bridges gaps wider than the radius", "[normal_estimation]")
{
  // A hexagonal plane (AMD 1, so the radius is 2.5) with an annulus removed around a
  // grid point: its seven-point patch is 2.6 from the rest, beyond the radius but not
  // beyond its 8 nearest neighbours. Keep with input normals on the outer part only:
  // the patch must be reached by propagation.
  const auto grid = crass::makeHexPlane(40.0, 40.0, 1.0);
  Eigen::Vector2f centre(20.0f, 20.0f);
  float best = 1e30f;
  for (const auto& p : grid)
    if ((Eigen::Vector2f(p.x, p.y) - Eigen::Vector2f(20.0f, 20.0f)).norm() < best) {
      best = (Eigen::Vector2f(p.x, p.y) - Eigen::Vector2f(20.0f, 20.0f)).norm();
      centre = Eigen::Vector2f(p.x, p.y);
    }
  auto cloud = std::make_shared<Cloud>();
  std::vector<bool> patch;
  for (auto p : grid) {
    const float d = (Eigen::Vector2f(p.x, p.y) - centre).norm();
    if (d > 1.05f && d < 3.6f)
      continue;
    patch.push_back(d <= 1.05f);
    if (patch.back())
      p.normal_x = p.normal_y = p.normal_z = kNaN;
    cloud->push_back(p);
  }
  REQUIRE(std::count(patch.begin(), patch.end(), true) == 7);
  crass::NormalEstimation<pcl::PointNormal> ne;
  ne.setInputCloud(cloud);
  ne.setAmd(1.0);
  crass::NormalEstimationParameters keep;
  keep.orientation = Orientation::Keep;
  ne.setParameters(keep);
  Cloud out;
  ne.filter(out);
  CHECK(ne.getComponentCount() == 1);
  for (std::size_t i = 0; i < out.size(); ++i)
    REQUIRE(out[i].normal_z > 0.99f);
}

TEST_CASE("only the queried points get normals", "[normal_estimation]")
{
  std::vector<Eigen::Vector3f> truth;
  const auto cloud = withoutNormals(crass::makeSphere(20000, 30.0), &truth);
  auto half = std::make_shared<pcl::Indices>();
  for (pcl::index_t i = 0; i < static_cast<pcl::index_t>(cloud->size()); i += 2)
    half->push_back(i);
  crass::NormalEstimation<pcl::PointNormal> ne;
  ne.setInputCloud(cloud);
  ne.setIndices(half);
  Cloud out;
  ne.filter(out);
  REQUIRE(out.size() == cloud->size());
  std::size_t untouched = 0, outward = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (i % 2 == 1)
      untouched += std::memcmp(&out[i], &(*cloud)[i], sizeof(pcl::PointNormal)) == 0;
    else
      outward += out[i].getNormalVector3fMap().dot(truth[i]) > 0.0f;
  }
  CHECK(untouched == cloud->size() / 2);
  CHECK(outward == half->size());
}

TEST_CASE("normal estimation keeps the colour of PointXYZRGBNormal", "[normal_estimation]")
{
  using ColourCloud = pcl::PointCloud<pcl::PointXYZRGBNormal>;
  auto cloud = std::make_shared<ColourCloud>();
  for (const auto& p : crass::makeSphere(5000, 10.0)) {
    pcl::PointXYZRGBNormal q;
    q.getVector3fMap() = p.getVector3fMap();
    q.normal_x = q.normal_y = q.normal_z = kNaN;
    q.r = 200;
    q.g = 10;
    q.b = 30;
    cloud->push_back(q);
  }
  crass::NormalEstimation<pcl::PointXYZRGBNormal> ne;
  ne.setInputCloud(cloud);
  ColourCloud out;
  ne.filter(out);
  REQUIRE(out.size() == cloud->size());
  std::size_t good = 0;
  for (const auto& q : out)
    good += q.r == 200 && q.g == 10 && q.b == 30 && q.getNormalVector3fMap().dot(q.getVector3fMap()) > 0.0f;
  CHECK(good == out.size());
}

TEST_CASE("normal estimation on bad input reports and leaves the cloud as it was", "[normal_estimation]")
{
  crass::NormalEstimation<pcl::PointNormal> ne;
  Cloud out;
  ne.setInputCloud(std::make_shared<Cloud>());
  out.push_back(pcl::PointNormal());
  const std::string empty = crass::test::captureStderr([&] { ne.filter(out); });
  CHECK(empty.find("NormalEstimation") != std::string::npos);
  CHECK(out.empty());

  // Two finite points and a NaN one: not enough for a plane.
  auto few = std::make_shared<Cloud>();
  pcl::PointNormal p;
  p.x = p.y = p.z = 0.0f;
  p.normal_x = p.normal_y = p.normal_z = kNaN;
  few->push_back(p);
  p.x = 1.0f;
  few->push_back(p);
  p.x = kNaN;
  few->push_back(p);
  ne.setInputCloud(few);
  const std::string message = crass::test::captureStderr([&] { ne.filter(out); });
  CHECK(message.find("NormalEstimation") != std::string::npos);
  CHECK(sameBits(out, *few));

  // All points on one spot: no AMD.
  auto same = std::make_shared<Cloud>();
  p.x = 1.0f;
  for (int i = 0; i < 20; ++i)
    same->push_back(p);
  ne.setInputCloud(same);
  const std::string duplicated = crass::test::captureStderr([&] { ne.filter(out); });
  CHECK(duplicated.find("NormalEstimation") != std::string::npos);
  CHECK(sameBits(out, *same));

  // ... but with a radius in cloud units they are only degenerate: NaN normals.
  auto parameters = ne.getParameters();
  parameters.radius = crass::Length::cloud(1.0);
  ne.setParameters(parameters);
  crass::test::captureStderr([&] { ne.filter(out); });
  REQUIRE(out.size() == same->size());
  for (const auto& q : out)
    CHECK(std::isnan(q.normal_x));
}
