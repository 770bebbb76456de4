// crass-demo: generates a sphere scan with disc cavities, fills them with
// CavityFilling at its AMD defaults, prints the per-cavity report and writes the
// filled cloud as binary PLY with a per-point `cavity` label (atomically).

#include "demo_scene.h"

#include <crass/filters/cavity_filling.h>

#include <crass/io/atomic_file.h>
#include <crass/io/ply_writer.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

int
usage(const char* error)
{
  if (error)
    std::fprintf(stderr, "crass-demo: %s\n", error);
  std::fprintf(error ? stderr : stdout,
               "usage: crass-demo [-o OUT.ply] [--scan SCAN.ply] [--shape sphere|body] [--points N]\n"
               "                  [--cavities K] [--seed S] [--threads T]\n"
               "Generates a sphere of N points (default 200000) at unit spacing with K disc\n"
               "cavities (default 12), fills them and writes OUT (default crass_demo_filled.ply);\n"
               "--scan also writes the generated scan before filling (an input for `crass fill`).\n");
  return error ? 2 : 0;
}

bool
parseCount(const char* text, unsigned long long& value)
{
  char* end = nullptr;
  value = std::strtoull(text, &end, 10);
  return end && *end == '\0' && text[0] != '-';
}

} // namespace

int
main(int argc, char** argv)
{
  crass::tools::SceneOptions options;
  std::string output = "crass_demo_filled.ply";
  std::string scan_path;
  unsigned long long threads = 0;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "-h" || arg == "--help")
      return usage(nullptr);
    if (k + 1 >= argc)
      return usage(("missing value after " + arg).c_str());
    const char* value = argv[++k];
    unsigned long long n = 0;
    if (arg == "-o")
      output = value;
    else if (arg == "--scan")
      scan_path = value;
    else if (arg == "--shape")
      options.shape = value;
    else if (!parseCount(value, n))
      return usage(("not a non-negative integer for " + arg + ": " + value).c_str());
    else if (arg == "--points")
      options.points = n;
    else if (arg == "--cavities")
      options.cavities = n;
    else if (arg == "--seed")
      options.seed = n;
    else if (arg == "--threads")
      threads = n;
    else
      return usage(("unknown option " + arg).c_str());
  }
  if (options.points < 1000)
    return usage("--points must be at least 1000");

  const auto t0 = std::chrono::steady_clock::now();
  crass::tools::Scene scene;
  try {
    scene = crass::tools::makeScene(options);
  }
  catch (const std::exception& e) {
    return usage(e.what());
  }
  std::printf("scene: %s of %zu points, %zu cavities cut, %zu points removed\n", options.shape.c_str(),
              scene.cut->size(), scene.cavities.size(), scene.removed.size());

  if (!scan_path.empty()) {
    try {
      crass::writePly(scan_path, *scene.cut);
    }
    catch (const crass::IoError& error) {
      std::fprintf(stderr, "crass-demo: %s\n", error.what());
      return 1;
    }
    std::printf("wrote the scan to %s\n", scan_path.c_str());
  }

  crass::CavityFilling<pcl::PointNormal> fill;
  fill.setInputCloud(scene.cut);
  fill.setNumberOfThreads(static_cast<unsigned>(threads));
  pcl::PointCloud<pcl::PointNormal> filled;
  const auto t1 = std::chrono::steady_clock::now();
  fill.filter(filled);
  const auto t2 = std::chrono::steady_clock::now();

  std::printf("AMD %.4f\n\n%4s %8s %6s %9s %6s %9s %7s  %s\n", fill.getResolvedAmd(), "id", "boundary", "closed",
              "diam/AMD", "degree", "rms/AMD", "added", "status");
  std::size_t filled_count = 0;
  for (const auto& r : fill.getReport()) {
    filled_count += r.status == crass::CavityStatus::Filled;
    std::printf("%4d %8zu %6s %9.1f %3d,%-2d %9.4f %7zu  %s%s%s\n", r.id, r.boundary_points, r.closed ? "yes" : "no",
                r.diameter / fill.getResolvedAmd(), r.degree_u, r.degree_v, r.rms_residual_amd, r.points_added,
                crass::toString(r.status), r.detail.empty() ? "" : ": ", r.detail.c_str());
  }
  std::printf("\n%zu of %zu cavities filled, %zu points added, fill took %.2f s (scene %.2f s)\n", filled_count,
              fill.getReport().size(), fill.getAddedIndices().size(), std::chrono::duration<double>(t2 - t1).count(),
              std::chrono::duration<double>(t1 - t0).count());

  try {
    crass::writePly(output, filled, &fill.getCavityLabels());
  }
  catch (const crass::IoError& error) {
    std::fprintf(stderr, "crass-demo: %s\n", error.what());
    return 1;
  }
  std::printf("wrote %s (%zu points)\n", output.c_str(), filled.size());
  return filled_count > 0 ? 0 : 1;
}
