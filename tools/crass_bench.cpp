// crass-bench: times each stage of the pipeline on a generated sphere scan with disc
// cavities (median of several runs) next to a PCL baseline, and prints a Markdown
// table. A benchmark, not a test: nothing here asserts a time.

#include "demo_scene.h"

#include <crass/filters/amd_estimation.h>
#include <crass/filters/boundary_selection.h>
#include <crass/filters/cavity_extraction.h>
#include <crass/filters/cavity_filling.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <pcl/features/boundary.h>
#include <pcl/features/normal_3d_omp.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double
seconds(const std::function<void()>& body)
{
  const auto t0 = Clock::now();
  body();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double
median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double
peakMemoryMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0; // Linux reports KiB
}

int
usage(const char* error)
{
  if (error)
    std::fprintf(stderr, "crass-bench: %s\n", error);
  std::fprintf(error ? stderr : stdout,
               "usage: crass-bench [--points N] [--cavities K] [--runs R] [--threads T] "
               "[--seed S] [--no-baseline]\n"
               "Defaults: 1250000 points before cutting (about 1M after), 250 cavities of radius 3-30 AMD, 3 runs, 2 threads.\n");
  return error ? 2 : 0;
}

} // namespace

int
main(int argc, char** argv)
{
  crass::tools::SceneOptions options;
  options.points = 1250000; // about 1M points remain once the cavities are cut
  options.cavities = 250;
  int runs = 3;
  unsigned threads = 2;
  bool baseline = true;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "-h" || arg == "--help")
      return usage(nullptr);
    if (arg == "--no-baseline") {
      baseline = false;
      continue;
    }
    if (k + 1 >= argc)
      return usage(("missing value after " + arg).c_str());
    char* end = nullptr;
    const unsigned long long n = std::strtoull(argv[++k], &end, 10);
    if (!end || *end != '\0')
      return usage(("not an integer for " + arg).c_str());
    if (arg == "--points")
      options.points = n;
    else if (arg == "--cavities")
      options.cavities = n;
    else if (arg == "--runs")
      runs = std::max(1, static_cast<int>(n));
    else if (arg == "--threads")
      threads = static_cast<unsigned>(n);
    else if (arg == "--seed")
      options.seed = n;
    else
      return usage(("unknown option " + arg).c_str());
  }

  const crass::tools::Scene scene = crass::tools::makeScene(options);
  const auto cloud = scene.cut;
  std::fprintf(stderr, "scene: %zu points, %zu cavities cut\n", cloud->size(), scene.cavities.size());

  std::map<std::string, std::vector<double>> times;
  std::size_t found = 0, filled = 0, added = 0;
  for (int run = 0; run < runs; ++run) {
    // The stages one by one, sharing one search structure as CavityFilling does.
    const pcl::Indices finite = crass::finiteIndices(*cloud);
    pcl::search::Search<pcl::PointNormal>::Ptr search;
    times["1 k-d tree"].push_back(seconds([&] { search = crass::makeSearch<pcl::PointNormal>(cloud, finite); }));
    double amd = 0.0;
    times["2 AMD"].push_back(seconds([&] { amd = crass::estimateAmd(*cloud, finite, *search); }));
    pcl::Indices boundary;
    times["3 boundary selection"].push_back(seconds([&] {
      crass::BoundarySelection<pcl::PointNormal> select;
      select.setInputCloud(cloud);
      select.setSearchMethod(search);
      select.setAmd(amd);
      select.setNumberOfThreads(threads);
      select.filter(boundary);
    }));
    std::vector<crass::Cavity> cavities;
    times["4 cavity extraction"].push_back(seconds([&] {
      crass::CavityExtraction<pcl::PointNormal> extraction;
      extraction.setInputCloud(cloud);
      extraction.setIndices(std::make_shared<const pcl::Indices>(boundary));
      extraction.setAmd(amd);
      extraction.extract(cavities);
    }));
    times["5 patch fit + sampling"].push_back(seconds([&] {
      crass::CavityFilling<pcl::PointNormal> fill;
      fill.setInputCloud(cloud);
      fill.setSearchMethod(search);
      fill.setAmd(amd);
      fill.setCavities(cavities);
      fill.setNumberOfThreads(threads);
      pcl::PointCloud<pcl::PointNormal> out;
      fill.filter(out);
    }));
    // The whole filter as a user calls it.
    times["6 CavityFilling (all)"].push_back(seconds([&] {
      crass::CavityFilling<pcl::PointNormal> fill;
      fill.setInputCloud(cloud);
      fill.setNumberOfThreads(threads);
      pcl::PointCloud<pcl::PointNormal> out;
      fill.filter(out);
      found = fill.getReport().size();
      filled = 0;
      for (const auto& r : fill.getReport())
        filled += r.status == crass::CavityStatus::Filled;
      added = fill.getAddedIndices().size();
    }));
    if (baseline)
      times["7 PCL normals + boundary (baseline)"].push_back(seconds([&] {
        pcl::NormalEstimationOMP<pcl::PointNormal, pcl::Normal> normals(static_cast<int>(threads));
        auto tree = std::make_shared<pcl::search::KdTree<pcl::PointNormal>>();
        normals.setInputCloud(cloud);
        normals.setSearchMethod(tree);
        normals.setKSearch(16);
        auto n = std::make_shared<pcl::PointCloud<pcl::Normal>>();
        normals.compute(*n);
        pcl::BoundaryEstimation<pcl::PointNormal, pcl::Normal, pcl::Boundary> boundaries;
        boundaries.setInputCloud(cloud);
        boundaries.setInputNormals(n);
        boundaries.setSearchMethod(tree);
        boundaries.setKSearch(16);
        pcl::PointCloud<pcl::Boundary> b;
        boundaries.compute(b);
      }));
    std::fprintf(stderr, "run %d of %d done\n", run + 1, runs);
  }

  std::printf("| stage | median s | min s | max s | points/s |\n|---|---|---|---|---|\n");
  for (const auto& [stage, v] : times) {
    const double m = median(v);
    std::printf("| %s | %.3f | %.3f | %.3f | %.3g |\n", stage.c_str(), m,
                *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()),
                double(cloud->size()) / m);
  }
  const double total = median(times["6 CavityFilling (all)"]);
  std::printf("\npoints %zu, cavities cut %zu, found %zu, filled %zu, points added %zu\n",
              cloud->size(), scene.cavities.size(), found, filled, added);
  std::printf("threads %u, runs %d, peak memory %.0f MiB, %.2f ms per filled cavity\n", threads,
              runs, peakMemoryMiB(), filled ? 1000.0 * total / double(filled) : 0.0);
  if (baseline)
    std::printf("ratio CavityFilling / PCL baseline: %.2f\n",
                total / median(times["7 PCL normals + boundary (baseline)"]));
  return 0;
}
