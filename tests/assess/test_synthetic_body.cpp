#include <crass/assess/synthetic.h>
#include <crass/assess/synthetic_body.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>

using namespace crass;

namespace {

const pcl::PointCloud<pcl::PointNormal>&
smallBody()
{
  static const pcl::PointCloud<pcl::PointNormal> body = [] {
    BodyParameters p;
    p.points = 40000;
    p.relaxation_iterations = 16;
    p.seed = 3;
    return makeBody(p);
  }();
  return body;
}

} // namespace

TEST_CASE("BodySurface: a closed torso with a navel dent and outward normals", "[synthetic_body]")
{
  const BodySurface body;
  // The poles close the surface.
  CHECK(body.point(0.0, 1.0).head<2>().norm() < 1e-9);
  CHECK(body.point(1.0, 1.0).head<2>().norm() < 1e-9);
  CHECK(body.point(0.0, 0.3).z() == Approx(0.0).margin(1e-9));
  CHECK(body.point(1.0, 0.3).z() == Approx(BodySurface::kHeight));
  // Periodic in v.
  CHECK((body.point(0.4, 0.0) - body.point(0.4, 2.0 * EIGEN_PI)).norm() < 1e-9);
  // The navel is a dent about 9 mm deep in the front.
  const Eigen::Vector3d navel = body.pointAt(BodySurface::kNavelHeight, 0.5 * EIGEN_PI);
  const Eigen::Vector3d beside = body.pointAt(BodySurface::kNavelHeight, 0.5 * EIGEN_PI + 0.2);
  CHECK(navel.y() > 80.0);
  CHECK(beside.head<2>().norm() - navel.head<2>().norm() > 7.0);
  // Normals: unit, outward on the torso wall, orthogonal to the derivatives.
  for (double t : {0.05, 0.3, 0.5, 0.7, 0.8, 0.9, 0.97})
    for (double v : {0.0, 1.0, 1.5707963, 3.0, 4.7, 5.5}) {
      const Eigen::Vector3d n = body.normal(t, v);
      const Eigen::Matrix<double, 3, 2> j = body.jacobian(t, v);
      CHECK(n.norm() == Approx(1.0));
      CHECK(std::abs(n.dot(j.col(0).normalized())) < 1e-6);
      CHECK(std::abs(n.dot(j.col(1).normalized())) < 1e-6);
      const Eigen::Vector3d p = body.point(t, v);
      CHECK(n.dot(Eigen::Vector3d(p.x(), p.y(), p.z() - 350.0)) > 0.0);
    }
  CHECK(body.landmarks().size() == 7);
}

TEST_CASE("makeBody: the wanted count, near-uniform spacing, exact normals", "[synthetic_body]")
{
  const auto& cloud = smallBody();
  REQUIRE(cloud.size() == 40000);
  const SpacingStatistics s = spacingStatistics(cloud);
  INFO("spacing min " << s.min << " median " << s.median << " mean " << s.mean << " max " << s.max << " std/mean "
                      << s.variation);
  CHECK(s.variation < 0.15);
  CHECK(s.min > 0.6 * s.mean);
  CHECK(s.max < 1.6 * s.mean);

  // Normals agree with the local PCA planes of the points.
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(cloud.makeShared());
  std::vector<double> agree;
  pcl::Indices nn;
  std::vector<float> d2;
  for (std::size_t i = 0; i < cloud.size(); i += 97) {
    tree.nearestKSearch(cloud[i], 7, nn, d2);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (pcl::index_t j : nn)
      mean += cloud[static_cast<std::size_t>(j)].getVector3fMap().cast<double>();
    mean /= double(nn.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (pcl::index_t j : nn) {
      const Eigen::Vector3d d = cloud[static_cast<std::size_t>(j)].getVector3fMap().cast<double>() - mean;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    CHECK(cloud[i].getNormalVector3fMap().norm() == Approx(1.0).epsilon(1e-5));
    agree.push_back(std::abs(eig.eigenvectors().col(0).dot(cloud[i].getNormalVector3fMap().cast<double>())));
  }
  std::sort(agree.begin(), agree.end());
  CHECK(agree[agree.size() / 2] > 0.995);
}

TEST_CASE("makeBody is deterministic for a seed", "[synthetic_body]")
{
  BodyParameters p;
  p.points = 5000;
  p.relaxation_iterations = 2;
  p.threads = 1;
  const auto a = makeBody(p);
  p.threads = 2;
  const auto b = makeBody(p);
  p.seed = 2;
  const auto c = makeBody(p);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.points.data(), b.points.data(), a.size() * sizeof(pcl::PointNormal)) == 0);
  CHECK((a[100].getVector3fMap() - c[100].getVector3fMap()).norm() > 0.0f);
}

TEST_CASE("addNormalNoise moves points along their normals only", "[synthetic]")
{
  const auto clean = makeSphere(20000, 50.0);
  auto noisy = clean;
  addNormalNoise(noisy, 0.2, 9);
  double sum2 = 0.0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const Eigen::Vector3d d = (noisy[i].getVector3fMap() - clean[i].getVector3fMap()).cast<double>();
    const Eigen::Vector3d n = clean[i].getNormalVector3fMap().cast<double>();
    REQUIRE((d - d.dot(n) * n).norm() < 1e-4);
    REQUIRE(noisy[i].getNormalVector3fMap() == clean[i].getNormalVector3fMap());
    sum2 += d.squaredNorm();
  }
  CHECK(std::sqrt(sum2 / double(clean.size())) == Approx(0.2).epsilon(0.03));
  auto again = clean;
  addNormalNoise(again, 0.2, 9);
  CHECK(std::memcmp(again.points.data(), noisy.points.data(), again.size() * sizeof(pcl::PointNormal)) == 0);
  auto none = clean;
  addNormalNoise(none, 0.0, 9);
  CHECK(std::memcmp(none.points.data(), clean.points.data(), clean.size() * sizeof(pcl::PointNormal)) == 0);
}
