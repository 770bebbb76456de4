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
#include <crass/io/ply_writer.h>
#include <crass/pipeline/runner.h>

#include <pcl/features/boundary.h>
#include <pcl/features/normal_3d_omp.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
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
               "[--seed S] [--shape sphere|body] [--no-baseline] [--scaling] [--markdown FILE]\n"
               "Defaults: 1250000 points before cutting (about 1M after), 250 cavities of radius\n"
               "3-30 AMD, 3 runs, 2 threads. --scaling adds whole `crass fill` runs at 250k-2M points\n"
               "and 50-1000 cavities; --markdown also writes the tables to FILE.\n");
  return error ? 2 : 0;
}

/// The whole `crass fill` with the built-in configuration (load, AMD, normals if
/// needed, boundary selection, extraction, fits, sampling, save), median of `runs`.
struct WholeRun {
  double median_s = 0.0;
  crass::ScanSummary last;
};

WholeRun
wholeFill(const crass::tools::Scene& scene, unsigned threads, int runs, const std::filesystem::path& dir)
{
  const std::string scan = (dir / "bench_scan.ply").string();
  crass::writePly(scan, *scene.cut);
  crass::PipelineConfig config = crass::parseConfig(crass::defaultConfigText(), "built-in default");
  config.outputs.cloud = (dir / "bench_filled.ply").string();
  config.outputs.report = (dir / "bench_report.json").string();
  crass::RunOptions options;
  options.threads = threads;
  WholeRun out;
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    t.push_back(seconds([&] { out.last = crass::runScan(config, scan, options); }));
    if (!out.last.ok) {
      std::fprintf(stderr, "crass-bench: %s\n", out.last.error.c_str());
      std::exit(1);
    }
  }
  out.median_s = median(t);
  return out;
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
  bool scaling = false;
  std::string markdown;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "-h" || arg == "--help")
      return usage(nullptr);
    if (arg == "--no-baseline") {
      baseline = false;
      continue;
    }
    if (arg == "--scaling") {
      scaling = true;
      continue;
    }
    if (arg == "--markdown" && k + 1 < argc) {
      markdown = argv[++k];
      continue;
    }
    if (arg == "--shape" && k + 1 < argc) {
      options.shape = argv[++k];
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
  char tmp_pattern[] = "/tmp/crass_bench_XXXXXX";
  const std::filesystem::path dir = ::mkdtemp(tmp_pattern);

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
      extraction.setNumberOfThreads(threads);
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
    times["6 CavityFilling (library, all)"].push_back(seconds([&] {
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
      times["8 PCL normals + boundary (baseline)"].push_back(seconds([&] {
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
  const WholeRun whole = wholeFill(scene, threads, runs, dir);
  times["7 crass fill (load ... save)"].push_back(whole.median_s);
  const double peak = peakMemoryMiB(); // before the scaling runs grow the process

  std::ostringstream md;
  char line[256];
  md << "| stage | median s | min s | max s | points/s |\n|---|---|---|---|---|\n";
  for (const auto& [stage, v] : times) {
    const double m = median(v);
    std::snprintf(line, sizeof line, "| %s | %.3f | %.3f | %.3f | %.3g |\n", stage.c_str(), m,
                  *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()),
                  double(cloud->size()) / m);
    md << line;
  }
  std::snprintf(line, sizeof line,
                "\npoints %zu, cavities cut %zu, found %zu, filled %zu, points added %zu\n", cloud->size(),
                scene.cavities.size(), found, filled, added);
  md << line;
  std::snprintf(line, sizeof line, "threads %u, runs %d (row 7: median of %d), peak memory %.0f MiB\n", threads,
                runs, runs, peak);
  md << line;
  if (baseline) {
    const double base = median(times["8 PCL normals + boundary (baseline)"]);
    std::snprintf(line, sizeof line,
                  "ratio CavityFilling / PCL baseline: %.2f; whole crass fill / PCL baseline: %.2f\n",
                  median(times["6 CavityFilling (library, all)"]) / base, whole.median_s / base);
    md << line;
  }

  if (scaling) {
    md << "\n| points | cavities cut | filled | crass fill s | us per point | ms per cavity |\n"
          "|---|---|---|---|---|---|\n";
    const auto row = [&](std::size_t points, std::size_t count) {
      crass::tools::SceneOptions o = options;
      o.points = points;
      o.cavities = count;
      if (count > 400) // 1000 cavities of up to 30 AMD do not fit on the surface
        o.max_radius = 12.0;
      const crass::tools::Scene sc = crass::tools::makeScene(o);
      const WholeRun w = wholeFill(sc, threads, runs, dir);
      std::snprintf(line, sizeof line, "| %zu | %zu | %zu | %.3f | %.3f | %.2f |\n", sc.cut->size(),
                    sc.cavities.size(), w.last.filled, w.median_s, 1e6 * w.median_s / double(sc.cut->size()),
                    w.last.filled ? 1e3 * w.median_s / double(w.last.filled) : 0.0);
      md << line;
      std::fprintf(stderr, "scaling: %zu points, %zu cavities done\n", sc.cut->size(), sc.cavities.size());
    };
    for (std::size_t points : {312500u, 625000u, 1250000u, 2500000u})
      row(points, options.cavities);
    for (std::size_t count : {50u, 1000u})
      row(options.points, count);
  }
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);

  std::fputs(md.str().c_str(), stdout);
  if (!markdown.empty())
    std::ofstream(markdown) << md.str();
  return 0;
}
