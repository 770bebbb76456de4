#include "fixtures.h"

#include <crass/filters/boundary_selection.h>
#include <crass/filters/cavity_filling.h>
#include <crass/filters/input_checks.h>
#include <crass/filters/min_distance_simplification.h>
#include <crass/filters/normal_estimation.h>
#include <crass/filters/plane_fit_smoothing.h>
#include <crass/filters/robust_boundary_selection.h>
#include <crass/filters/threads.h>

#include <pcl/search/kdtree.h>

#include <catch2/catch.hpp>

#include <limits>
#include <new>

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

Cloud::Ptr
plane()
{
  return crass::test::planeWithHoles(30.0, 30.0, {{Eigen::Vector2d(15.0, 15.0), 4.0}});
}

/// A search whose radius and k-NN queries throw, as an allocation failure would
/// inside a filter's parallel loop.
class ThrowingSearch : public pcl::search::KdTree<pcl::PointNormal> {
public:
  ThrowingSearch() : pcl::search::KdTree<pcl::PointNormal>(true) {}
  int
  radiusSearch(const pcl::PointNormal&, double, pcl::Indices&, std::vector<float>&, unsigned int = 0) const override
  {
    throw std::bad_alloc();
  }
  int
  nearestKSearch(const pcl::PointNormal&, int, pcl::Indices&, std::vector<float>&) const override
  {
    throw std::bad_alloc();
  }
};

} // namespace

TEST_CASE("indices past the end or negative are refused with an error, no out-of-bounds read",
          "[bad_input][input_checks]")
{
  const auto cloud = plane();
  for (const pcl::index_t bad : {static_cast<pcl::index_t>(cloud->size()), pcl::index_t(-1), pcl::index_t(1 << 30)}) {
    auto indices = std::make_shared<pcl::Indices>(pcl::Indices{0, 1, bad, 2});
    crass::RobustBoundarySelection<pcl::PointNormal> robust;
    robust.setInputCloud(cloud);
    robust.setIndices(indices);
    pcl::Indices out{7};
    std::string log = crass::test::captureStderr([&] { robust.filter(out); });
    CHECK(out.empty());
    CHECK_THAT(log, Catch::Contains("RobustBoundarySelection") && Catch::Contains("outside"));

    crass::BoundarySelection<pcl::PointNormal> paper;
    paper.setInputCloud(cloud);
    paper.setIndices(indices);
    log = crass::test::captureStderr([&] { paper.filter(out); });
    CHECK(out.empty());
    CHECK_THAT(log, Catch::Contains("outside"));

    crass::MinDistanceSimplification<pcl::PointNormal> thin;
    thin.setInputCloud(cloud);
    thin.setIndices(indices);
    log = crass::test::captureStderr([&] { thin.filter(out); });
    CHECK(out.empty());

    Cloud smoothed;
    crass::PlaneFitSmoothing<pcl::PointNormal> smoothing;
    smoothing.setInputCloud(cloud);
    smoothing.setIndices(indices);
    log = crass::test::captureStderr([&] { smoothing.filter(smoothed); });
    CHECK(smoothed.size() == cloud->size()); // unchanged

    crass::CavityFilling<pcl::PointNormal> fill;
    fill.setInputCloud(cloud);
    fill.setIndices(indices);
    Cloud filled;
    log = crass::test::captureStderr([&] { fill.filter(filled); });
    CHECK(filled.size() == cloud->size());
    CHECK(fill.getReport().empty());
    CHECK_THAT(log, Catch::Contains("CavityFilling"));
  }
}

TEST_CASE("setCavities and setBoundaryIndices with bad indices leave the cloud unchanged", "[bad_input][input_checks]")
{
  const auto cloud = plane();
  crass::Cavity cavity;
  cavity.boundary = {0, 1, 2, static_cast<pcl::index_t>(cloud->size() + 5)};
  cavity.polyline = {0, 1, 2};
  cavity.closed = true;
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(cloud);
  fill.setCavities({cavity});
  Cloud out;
  std::string log = crass::test::captureStderr([&] { fill.filter(out); });
  CHECK(out.size() == cloud->size());
  CHECK_THAT(log, Catch::Contains("cavity 0's boundary"));

  cavity.boundary = {0, 1, 2};
  cavity.polyline = {-3};
  fill.setCavities({cavity});
  log = crass::test::captureStderr([&] { fill.filter(out); });
  CHECK(out.size() == cloud->size());
  CHECK_THAT(log, Catch::Contains("polyline"));

  crass::CavityFilling<pcl::PointNormal> given;
  given.setInputCloud(cloud);
  given.setBoundaryIndices({0, -1});
  log = crass::test::captureStderr([&] { given.filter(out); });
  CHECK(out.size() == cloud->size());
  CHECK_THAT(log, Catch::Contains("boundary indices"));
}

TEST_CASE("coordinates whose squared distances overflow float are refused before the k-d tree",
          "[bad_input][input_checks]")
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 20; ++i) {
    pcl::PointNormal p;
    p.x = float(i % 5);
    p.y = float(i / 5);
    p.z = 0.0f;
    p.normal_x = p.normal_y = 0.0f;
    p.normal_z = 1.0f;
    cloud->push_back(p);
  }
  for (int i = 0; i < 3; ++i) {
    pcl::PointNormal far = cloud->front();
    far.y = -3e38f;
    far.x = float(i);
    cloud->push_back(far);
  }
  CHECK_THAT(crass::inputProblem(*cloud, crass::finiteIndices(*cloud)), Catch::Contains("point 20"));
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(cloud);
  Cloud out;
  const std::string log = crass::test::captureStderr([&] { fill.filter(out); });
  CHECK(out.size() == cloud->size());
  CHECK_THAT(log, Catch::Contains("overflow"));
  Cloud normals;
  crass::NormalEstimation<pcl::PointNormal> estimation;
  estimation.setInputCloud(cloud);
  crass::test::captureStderr([&] { estimation.filter(normals); });
  CHECK(normals.size() == cloud->size());
  // Just inside the limit is accepted.
  cloud->back().y = -1e17f;
  cloud->at(cloud->size() - 2).y = -1e17f;
  cloud->at(cloud->size() - 3).y = -1e17f;
  CHECK(crass::inputProblem(*cloud, crass::finiteIndices(*cloud)).empty());
}

TEST_CASE("a cloud with NaN or zero normals is refused with a clear error", "[bad_input][input_checks]")
{
  auto cloud = plane();
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    auto& p = (*cloud)[i];
    p.normal_x = p.normal_y = p.normal_z = i % 2 ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
  }
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(cloud);
  Cloud out;
  const std::string log = crass::test::captureStderr([&] { fill.filter(out); });
  CHECK(out.size() == cloud->size());
  CHECK(fill.getReport().empty());
  CHECK_THAT(log, Catch::Contains("NaN or zero normal") && Catch::Contains("estimate the normals"));
}

TEST_CASE("thread counts are capped", "[input_checks][threads]")
{
  CHECK(crass::maxThreads() >= 4);
#ifdef _OPENMP
  CHECK(crass::resolveThreads(100000) == static_cast<int>(crass::maxThreads()));
  CHECK(crass::resolveThreads(1) == 1);
#endif
  const auto cloud = plane();
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(cloud);
  fill.setNumberOfThreads(100000);
  Cloud out;
  crass::test::captureStderr([&] { fill.filter(out); });
  CHECK(out.size() > cloud->size());
}

TEST_CASE("an exception inside a parallel loop reaches the caller instead of aborting", "[input_checks][threads]")
{
  crass::ParallelErrors errors;
  std::vector<int> done(1000, 0);
#pragma omp parallel for num_threads(4)
  for (int i = 0; i < 1000; ++i)
    errors.run([&] {
      if (i == 321)
        throw std::runtime_error("321");
      done[static_cast<std::size_t>(i)] = 1;
    });
  CHECK_THROWS_WITH(errors.rethrow(), "321");

  const auto cloud = plane();
  auto search = std::make_shared<ThrowingSearch>();
  search->setInputCloud(cloud);
  crass::RobustBoundarySelection<pcl::PointNormal> selection;
  selection.setInputCloud(cloud);
  selection.setSearchMethod(search);
  selection.setNumberOfThreads(2);
  pcl::Indices out;
  CHECK_THROWS_AS(selection.filter(out), std::bad_alloc);
  crass::PlaneFitSmoothing<pcl::PointNormal> smoothing;
  smoothing.setInputCloud(cloud);
  smoothing.setSearchMethod(search);
  smoothing.setAmd(1.0);
  smoothing.setNumberOfThreads(2);
  Cloud smoothed;
  CHECK_THROWS_AS(smoothing.filter(smoothed), std::bad_alloc);
}

TEST_CASE("an absurd patch parameter gives no infinite sample to the k-d tree nor the output",
          "[bad_input][input_checks]")
{
  const auto cloud = plane();
  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(cloud);
  fill.setPatchOverride(
      [](const crass::Cavity&, const Eigen::Vector3d&, crass::PatchParameters& patch) { patch.uv_margin = 1e300; });
  Cloud out;
  crass::test::captureStderr([&] { fill.filter(out); });
  REQUIRE(out.size() >= cloud->size());
  for (const auto& p : out)
    CHECK(std::isfinite(p.x + p.y + p.z));
}
