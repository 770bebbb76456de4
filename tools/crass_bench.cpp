// crass-bench: times each stage of the pipeline on a generated sphere or body scan with
// disc cavities (median of several runs) next to a PCL baseline, and prints a Markdown
// table: the robust default (selection, loops, fits) and the paper method side by
// side, optionally on a noisy scan without normals. A benchmark, not a test: nothing
// here asserts a time.

#include "demo_scene.h"

#include <crass/assess/synthetic.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/boundary_selection.h>
#include <crass/filters/cavity_extraction.h>
#include <crass/filters/cavity_filling.h>
#include <crass/filters/loop_extraction.h>
#include <crass/filters/normal_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/robust_boundary_selection.h>
#include <crass/filters/search_factory.h>
#include <crass/io/ply_writer.h>
#include <crass/pipeline/runner.h>

#include <pcl/common/io.h>
#include <pcl/features/boundary.h>
#include <pcl/features/normal_3d_omp.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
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

/// User + system CPU time of the whole process so far, all threads.
double
cpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto s = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return s(usage.ru_utime) + s(usage.ru_stime);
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
               "[--seed S] [--shape sphere|body] [--noise SIGMA] [--no-normals] [--no-paper]\n"
               "       [--no-baseline] [--scaling] [--markdown FILE]\n"
               "Defaults: 1250000 points before cutting (about 1M after), 250 cavities of radius\n"
               "3-30 AMD, 3 runs, 2 threads. --noise moves every point along its normal by a\n"
               "Gaussian of SIGMA AMD (as `crass synth --noise`); --no-normals drops the normals, so\n"
               "the stages start with NormalEstimation and `crass fill` reads a file without them;\n"
               "--no-paper skips the rows of the paper method (`method: paper`). --scaling adds\n"
               "whole `crass fill` runs at 250k-2M points and 50-1000 cavities; --markdown also\n"
               "writes the tables to FILE.\n");
  return error ? 2 : 0;
}

/// The whole `crass fill` with the built-in configuration (load, AMD, normals if
/// needed, boundary selection, extraction, fits, sampling, save), median of `runs`.
struct WholeRun {
  double median_s = 0.0;
  crass::ScanSummary last;
};

/// Writes `cut` as the binary PLY `crass fill` reads: with normals, or x y z only (then
/// `crass fill` estimates and orients them).
std::string
writeScan(const pcl::PointCloud<pcl::PointNormal>& cut, const std::filesystem::path& dir, bool normals)
{
  const std::string scan = (dir / (normals ? "bench_scan.ply" : "bench_scan_xyz.ply")).string();
  if (normals)
    crass::writePly(scan, cut);
  else {
    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::copyPointCloud(cut, xyz);
    crass::writePly(scan, xyz);
  }
  return scan;
}

/// The built-in configuration with `sets` applied, writing into `dir`.
crass::PipelineConfig
benchConfig(const std::filesystem::path& dir, const std::vector<std::string>& sets = {})
{
  crass::PipelineConfig config = crass::parseConfig(crass::defaultConfigText(), "built-in default", sets);
  config.outputs.cloud = (dir / "bench_filled.ply").string();
  config.outputs.report = (dir / "bench_report.json").string();
  return config;
}

/// One `crass fill` run; exits on failure.
crass::ScanSummary
fillOnce(const crass::PipelineConfig& config, const std::string& scan, unsigned threads)
{
  crass::RunOptions options;
  options.threads = threads;
  crass::ScanSummary summary = crass::runScan(config, scan, options);
  if (!summary.ok) {
    std::fprintf(stderr, "crass-bench: %s\n", summary.error.c_str());
    std::exit(1);
  }
  return summary;
}

WholeRun
wholeFill(const pcl::PointCloud<pcl::PointNormal>& cut, unsigned threads, int runs, const std::filesystem::path& dir)
{
  const std::string scan = writeScan(cut, dir, true);
  const crass::PipelineConfig config = benchConfig(dir);
  WholeRun out;
  std::vector<double> t;
  for (int r = 0; r < runs; ++r)
    t.push_back(seconds([&] { out.last = fillOnce(config, scan, threads); }));
  out.median_s = median(t);
  return out;
}

/// The settings every stage row shares: the input, the AMD, the thread count, and
/// the shared search for the stages that take one (extraction searches its own points).
template <typename Stage>
Stage&
setUp(Stage& stage,
      const pcl::PointCloud<pcl::PointNormal>::ConstPtr& cloud,
      double amd,
      unsigned threads,
      const pcl::search::Search<pcl::PointNormal>::Ptr& search = nullptr)
{
  stage.setInputCloud(cloud);
  if (search)
    stage.setSearchMethod(search);
  stage.setAmd(amd);
  stage.setNumberOfThreads(threads);
  return stage;
}

/// What a CavityFilling run found, filled and added.
struct FillCounts {
  std::size_t found = 0, filled = 0, added = 0;
};

/// CavityFilling with `method` on `cloud`: on the given cavities with the shared
/// search and AMD (the patch fit + sampling rows), or, without them, the whole filter
/// as a user calls it (its own search, AMD, selection and extraction).
FillCounts
runFilling(const pcl::PointCloud<pcl::PointNormal>::ConstPtr& cloud,
           crass::BoundaryMethod method,
           unsigned threads,
           const std::vector<crass::Cavity>* cavities = nullptr,
           const pcl::search::Search<pcl::PointNormal>::Ptr& search = nullptr,
           double amd = 0.0)
{
  crass::CavityFilling<pcl::PointNormal> fill;
  auto p = fill.getParameters();
  p.method = method;
  fill.setParameters(p);
  fill.setInputCloud(cloud);
  if (cavities) {
    fill.setSearchMethod(search);
    fill.setAmd(amd);
    fill.setCavities(*cavities);
  }
  fill.setNumberOfThreads(threads);
  pcl::PointCloud<pcl::PointNormal> out;
  fill.filter(out);
  FillCounts counts;
  counts.found = fill.getReport().size();
  for (const auto& r : fill.getReport())
    counts.filled += r.status == crass::CavityStatus::Filled;
  counts.added = fill.getAddedIndices().size();
  return counts;
}

/// The `--set`s of the paper method in both stages that have one.
const std::vector<std::string> paper_sets = {"boundary_selection.method=paper", "fill.method=paper"};

/// The command line.
struct BenchOptions {
  crass::tools::SceneOptions scene;
  int runs = 3;
  unsigned threads = 2;
  bool baseline = true;
  bool scaling = false;
  bool normals = true;
  bool paper = true;
  double noise = 0.0;
  std::string markdown;
};

/// Reads the command line into `o`; returns the exit status when the program should
/// stop (help, or a usage error), -1 otherwise.
int
parseArguments(int argc, char** argv, BenchOptions& o)
{
  o.scene.points = 1250000; // about 1M points remain once the cavities are cut
  o.scene.cavities = 250;
  const std::map<std::string, bool*> flags = {
      {"--no-baseline", &o.baseline}, {"--no-normals", &o.normals}, {"--no-paper", &o.paper}};
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "-h" || arg == "--help")
      return usage(nullptr);
    if (flags.count(arg)) {
      *flags.at(arg) = false;
      continue;
    }
    if (arg == "--scaling") {
      o.scaling = true;
      continue;
    }
    if (arg == "--markdown" && k + 1 < argc) {
      o.markdown = argv[++k];
      continue;
    }
    if (arg == "--shape" && k + 1 < argc) {
      o.scene.shape = argv[++k];
      continue;
    }
    if (k + 1 >= argc)
      return usage(("missing value after " + arg).c_str());
    char* end = nullptr;
    if (arg == "--noise") {
      o.noise = std::strtod(argv[++k], &end);
      if (!end || *end != '\0' || !(o.noise >= 0.0))
        return usage("--noise needs a number >= 0 (in AMD)");
      continue;
    }
    const unsigned long long n = std::strtoull(argv[++k], &end, 10);
    if (!end || *end != '\0')
      return usage(("not an integer for " + arg).c_str());
    if (arg == "--points")
      o.scene.points = n;
    else if (arg == "--cavities")
      o.scene.cavities = n;
    else if (arg == "--runs")
      o.runs = std::max(1, static_cast<int>(n));
    else if (arg == "--threads")
      o.threads = static_cast<unsigned>(n);
    else if (arg == "--seed")
      o.scene.seed = n;
    else
      return usage(("unknown option " + arg).c_str());
  }
  return -1;
}

/// As `crass synth --noise`: every point moved along its exact normal by a Gaussian of
/// `noise` AMD of the cloud.
void
addNoise(crass::tools::Scene& scene, double noise, std::uint64_t seed)
{
  const pcl::Indices all = crass::finiteIndices(*scene.cut);
  const double amd = crass::estimateAmd(*scene.cut, all, *crass::makeSearch<pcl::PointNormal>(scene.cut, all));
  crass::addNormalNoise(*scene.cut, noise * amd, seed ^ 0x6e6f697365ULL);
}

/// Wall and CPU (user + system, all threads) seconds of each row, one entry per run.
/// Every row, the whole `crass fill` runs included, is timed once per run, so a change
/// of load on a shared machine hits all rows of a run alike.
struct Timings {
  std::map<std::string, std::vector<double>> wall, cpu;

  void
  timed(const std::string& row, const std::function<void()>& body)
  {
    const double c0 = cpuSeconds();
    wall[row].push_back(seconds(body));
    cpu[row].push_back(cpuSeconds() - c0);
  }
};

/// What the last run found, for the notes under the table.
struct BenchCounts {
  crass::ScanSummary whole, whole_paper;
  FillCounts robust, paper;
  std::size_t boundary_points = 0, stage_loops = 0, stage_filled = 0, paper_boundary = 0;
};

/// What every run reads: the stages' input, the options, the scan file and the two
/// configurations of the whole `crass fill`.
struct BenchSetup {
  std::shared_ptr<pcl::PointCloud<pcl::PointNormal>> cloud;
  const BenchOptions& o;
  std::string scan;
  crass::PipelineConfig robust_config, paper_config;
};

using SearchPtr = pcl::search::Search<pcl::PointNormal>::Ptr;

/// The robust default's stages one by one on the shared search, then the whole filter
/// as a user calls it (selection and loops inside).
void
robustRows(const BenchSetup& b, const SearchPtr& search, double amd, Timings& t, BenchCounts& counts)
{
  const auto& cloud = b.cloud;
  const unsigned threads = b.o.threads;
  pcl::Indices boundary;
  std::shared_ptr<const crass::RimMaps> maps;
  t.timed("4 robust boundary selection", [&] {
    crass::RobustBoundarySelection<pcl::PointNormal> select;
    setUp(select, cloud, amd, threads, search).filter(boundary);
    maps = select.getMaps();
  });
  counts.boundary_points = boundary.size();
  std::vector<crass::Cavity> loops;
  t.timed("5 loop extraction", [&] {
    crass::LoopExtraction<pcl::PointNormal> extraction;
    setUp(extraction, cloud, amd, threads).setIndices(std::make_shared<const pcl::Indices>(boundary));
    extraction.setRimMaps(maps);
    extraction.extract(loops);
  });
  counts.stage_loops = loops.size();
  t.timed("6 patch fit + sampling", [&] {
    counts.stage_filled = runFilling(cloud, crass::BoundaryMethod::Robust, threads, &loops, search, amd).filled;
  });
  t.timed("7 CavityFilling (library, all)",
          [&] { counts.robust = runFilling(cloud, crass::BoundaryMethod::Robust, threads); });
}

/// The paper method's stages one by one, then its whole filter.
void
paperRows(const BenchSetup& b, const SearchPtr& search, double amd, Timings& t, BenchCounts& counts)
{
  const auto& cloud = b.cloud;
  const unsigned threads = b.o.threads;
  pcl::Indices paper_points;
  t.timed("p3 paper: boundary selection", [&] {
    crass::BoundarySelection<pcl::PointNormal> select;
    setUp(select, cloud, amd, threads, search).filter(paper_points);
  });
  counts.paper_boundary = paper_points.size();
  std::vector<crass::Cavity> cavities;
  t.timed("p4 paper: cavity extraction", [&] {
    crass::CavityExtraction<pcl::PointNormal> extraction;
    setUp(extraction, cloud, amd, threads).setIndices(std::make_shared<const pcl::Indices>(paper_points));
    extraction.extract(cavities);
  });
  t.timed("p5 paper: patch fit + sampling",
          [&] { runFilling(cloud, crass::BoundaryMethod::Paper, threads, &cavities, search, amd); });
  t.timed("p7 paper: CavityFilling (library, all)",
          [&] { counts.paper = runFilling(cloud, crass::BoundaryMethod::Paper, threads); });
}

/// PCL's normals and boundary estimation with 16 neighbours: the baseline.
void
baselineRow(const BenchSetup& b, Timings& t)
{
  t.timed("9 PCL normals + boundary (baseline)", [&] {
    pcl::NormalEstimationOMP<pcl::PointNormal, pcl::Normal> normals(static_cast<int>(b.o.threads));
    auto tree = std::make_shared<pcl::search::KdTree<pcl::PointNormal>>();
    normals.setInputCloud(b.cloud);
    normals.setSearchMethod(tree);
    normals.setKSearch(16);
    auto n = std::make_shared<pcl::PointCloud<pcl::Normal>>();
    normals.compute(*n);
    pcl::BoundaryEstimation<pcl::PointNormal, pcl::Normal, pcl::Boundary> boundaries;
    boundaries.setInputCloud(b.cloud);
    boundaries.setInputNormals(n);
    boundaries.setSearchMethod(tree);
    boundaries.setKSearch(16);
    pcl::PointCloud<pcl::Boundary> boundary;
    boundaries.compute(boundary);
  });
}

/// One run of every row. Without normals, the input's normals are unset (NaN) first and
/// NormalEstimation fills them in place before the other stages run.
void
benchRun(const BenchSetup& b, Timings& t, BenchCounts& counts)
{
  const auto& cloud = b.cloud;
  if (!b.o.normals) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (auto& p : *cloud) {
      p.normal_x = p.normal_y = p.normal_z = nan;
      p.curvature = 0.0f;
    }
  }
  // The stages one by one, sharing one search structure as CavityFilling and
  // `crass fill` do.
  const pcl::Indices finite = crass::finiteIndices(*cloud);
  SearchPtr search;
  t.timed("1 k-d tree", [&] { search = crass::makeSearch<pcl::PointNormal>(cloud, finite); });
  double amd = 0.0;
  t.timed("2 AMD", [&] { amd = crass::estimateAmd(*cloud, finite, *search); });
  if (!b.o.normals)
    t.timed("3 normals (NormalEstimation: PCA + MST orientation)", [&] {
      crass::NormalEstimation<pcl::PointNormal> ne; // the defaults of the normals stage
      pcl::PointCloud<pcl::PointNormal> with_normals;
      setUp(ne, cloud, amd, b.o.threads, search).filter(with_normals);
      *cloud = with_normals; // same points, in place: the search stays valid
    });
  robustRows(b, search, amd, t, counts);
  if (b.o.paper)
    paperRows(b, search, amd, t, counts);
  if (b.o.baseline)
    baselineRow(b, t);
  t.timed("8 crass fill (load ... save)", [&] { counts.whole = fillOnce(b.robust_config, b.scan, b.o.threads); });
  if (b.o.paper)
    t.timed("p8 paper: crass fill (load ... save)",
            [&] { counts.whole_paper = fillOnce(b.paper_config, b.scan, b.o.threads); });
}

/// The table of every row: median, min and max seconds, points per second, median CPU.
std::string
stageTable(const Timings& t, std::size_t points)
{
  std::string md = "| stage | median s | min s | max s | points/s | median cpu s |\n|---|---|---|---|---|---|\n";
  char line[512];
  for (const auto& [stage, v] : t.wall) {
    const double m = median(v);
    std::snprintf(line, sizeof line, "| %s | %.3f | %.3f | %.3f | %.3g | %.3f |\n", stage.c_str(), m,
                  *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()), double(points) / m,
                  median(t.cpu.at(stage)));
    md += line;
  }
  return md;
}

/// The notes under the table: the scene, what each method found, the machine, and the
/// ratios to the PCL baseline.
std::string
benchNotes(const BenchOptions& o, std::size_t points, std::size_t cut, const BenchCounts& c, Timings& t, double peak)
{
  std::string md;
  char line[512];
  std::snprintf(line, sizeof line,
                "\npoints %zu, noise %.2f AMD, normals %s, cavities cut %zu;\n"
                "robust: boundary points %zu, loops %zu (filled %zu of them in row 6), library found %zu, "
                "filled %zu, points added %zu; crass fill found %zu, filled %zu, added %zu\n",
                points, o.noise, o.normals ? "from the scene" : "estimated", cut, c.boundary_points, c.stage_loops,
                c.stage_filled, c.robust.found, c.robust.filled, c.robust.added, c.whole.cavities, c.whole.filled,
                c.whole.added);
  md += line;
  if (o.paper) {
    std::snprintf(line, sizeof line,
                  "paper: boundary points %zu, library found %zu, filled %zu, points added %zu; crass fill "
                  "found %zu, filled %zu, added %zu\n",
                  c.paper_boundary, c.paper.found, c.paper.filled, c.paper.added, c.whole_paper.cavities,
                  c.whole_paper.filled, c.whole_paper.added);
    md += line;
  }
  std::snprintf(line, sizeof line, "threads %u, runs %d (every row: median of %d), peak memory %.0f MiB\n", o.threads,
                o.runs, o.runs, peak);
  md += line;
  if (!o.baseline)
    return md;
  const double base = median(t.wall["9 PCL normals + boundary (baseline)"]);
  std::snprintf(line, sizeof line, "ratio to the PCL baseline: CavityFilling %.2f, whole crass fill %.2f",
                median(t.wall["7 CavityFilling (library, all)"]) / base,
                median(t.wall["8 crass fill (load ... save)"]) / base);
  md += line;
  if (o.paper) {
    std::snprintf(line, sizeof line, "; paper method: CavityFilling %.2f, whole crass fill %.2f",
                  median(t.wall["p7 paper: CavityFilling (library, all)"]) / base,
                  median(t.wall["p8 paper: crass fill (load ... save)"]) / base);
    md += line;
  }
  return md + "\n";
}

/// Whole `crass fill` runs at 250k-2M points and at 50 and 1000 cavities.
std::string
scalingTable(const BenchOptions& o, const std::filesystem::path& dir)
{
  std::string md = "\n| points | cavities cut | filled | crass fill s | us per point | ms per cavity |\n"
                   "|---|---|---|---|---|---|\n";
  char line[512];
  const auto row = [&](std::size_t points, std::size_t count) {
    crass::tools::SceneOptions so = o.scene;
    so.points = points;
    so.cavities = count;
    if (count > 400) // 1000 cavities of up to 30 AMD do not fit on the surface
      so.max_radius = 12.0;
    const crass::tools::Scene sc = crass::tools::makeScene(so);
    const WholeRun w = wholeFill(*sc.cut, o.threads, o.runs, dir);
    std::snprintf(line, sizeof line, "| %zu | %zu | %zu | %.3f | %.3f | %.2f |\n", sc.cut->size(), sc.cavities.size(),
                  w.last.filled, w.median_s, 1e6 * w.median_s / double(sc.cut->size()),
                  w.last.filled ? 1e3 * w.median_s / double(w.last.filled) : 0.0);
    md += line;
    std::fprintf(stderr, "scaling: %zu points, %zu cavities done\n", sc.cut->size(), sc.cavities.size());
  };
  for (std::size_t points : {312500u, 625000u, 1250000u, 2500000u})
    row(points, o.scene.cavities);
  for (std::size_t count : {50u, 1000u})
    row(o.scene.points, count);
  return md;
}

} // namespace

int
main(int argc, char** argv)
{
  BenchOptions o;
  const int stop = parseArguments(argc, argv, o);
  if (stop >= 0)
    return stop;

  crass::tools::Scene scene = crass::tools::makeScene(o.scene);
  if (o.noise > 0.0)
    addNoise(scene, o.noise, o.scene.seed);
  const auto cloud = std::make_shared<pcl::PointCloud<pcl::PointNormal>>(*scene.cut);
  std::fprintf(stderr, "scene: %zu points, %zu cavities cut, noise %.2f AMD, normals %s\n", cloud->size(),
               scene.cavities.size(), o.noise, o.normals ? "from the scene" : "estimated");
  char tmp_pattern[] = "/tmp/crass_bench_XXXXXX";
  const std::filesystem::path dir = ::mkdtemp(tmp_pattern);

  const BenchSetup setup{cloud, o, writeScan(*scene.cut, dir, o.normals), benchConfig(dir),
                         benchConfig(dir, paper_sets)};
  Timings timings;
  BenchCounts counts;
  for (int run = 0; run < o.runs; ++run) {
    benchRun(setup, timings, counts);
    std::fprintf(stderr, "run %d of %d done\n", run + 1, o.runs);
  }
  const double peak = peakMemoryMiB(); // before the scaling runs grow the process

  std::string md = stageTable(timings, cloud->size()) +
                   benchNotes(o, cloud->size(), scene.cavities.size(), counts, timings, peak);
  if (o.scaling)
    md += scalingTable(o, dir);
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);

  std::fputs(md.c_str(), stdout);
  if (!o.markdown.empty())
    std::ofstream(o.markdown) << md;
  return 0;
}
