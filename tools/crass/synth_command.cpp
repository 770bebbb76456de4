#include "assess_io.h"
#include "cli.h"
#include "commands.h"

#include <crass/assess/synthetic.h>
#include <crass/assess/synthetic_body.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/io/cloud_io.h>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace crass::cli {

int
synthCommand(const std::vector<std::string>& args)
{
  const Arguments a(args, {"-o", "--points", "--noise", "--seed", "--radius", "--relax", "--threads"},
                    {"--quiet", "-q", "--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    std::printf(
        "usage: crass synth sphere|body|plane -o OUT [--points N] [--noise SIGMA] [--seed S]\n"
        "                   [--radius R] [--relax ITERATIONS] [--threads T] [--quiet]\n\n"
        "Writes a synthetic scan with exact normals (the format follows OUT's extension):\n"
        "  sphere  the paper's test sphere: a Fibonacci lattice, radius 100 (--radius),\n"
        "          500000 points (AMD about 0.5)\n"
        "  body    a closed torso in millimetres with a navel-like dent, muscle-like bumps\n"
        "          and a neck, 1000000 points, AMD about 0.74 mm (about 0.5 m^2): area-weighted\n"
        "          dart throwing, then --relax repulsion steps (default 16)\n"
        "  plane   a hexagonal grid at spacing 1 in z = 0, normals +z, 200000 points\n"
        "--noise moves each point along its normal by a Gaussian of SIGMA AMD (normals\n"
        "stay exact); --seed seeds the body's sampling and the noise (default 1).\n");
    return kOk;
  }
  if (a.positional().size() != 1)
    throw UsageError("synth needs one shape: sphere, body or plane");
  if (!a.has("-o"))
    throw UsageError("synth needs -o OUT");
  const std::string shape = a.positional()[0];
  const std::string output = a.value("-o");
  const std::uint64_t seed = parseSize(a.value("--seed", "1"), "--seed");
  const double noise = parseNumber(a.value("--noise", "0"), "--noise");
  if (noise < 0.0)
    throw UsageError("--noise needs a standard deviation >= 0 (in AMD)");
  formatFromPath(output); // fail on a bad extension before the work

  const auto start = std::chrono::steady_clock::now();
  pcl::PointCloud<pcl::PointNormal> cloud;
  std::vector<std::pair<std::string, Eigen::Vector3d>> landmarks;
  if (shape == "sphere") {
    const std::size_t n = parseSize(a.value("--points", "500000"), "--points");
    const double radius = parseNumber(a.value("--radius", "100"), "--radius");
    if (n < 10 || !(radius > 0.0))
      throw UsageError("sphere needs --points >= 10 and a positive --radius");
    cloud = makeSphere(n, radius);
  }
  else if (shape == "body") {
    BodyParameters p;
    p.points = parseSize(a.value("--points", "1000000"), "--points");
    p.seed = seed;
    p.relaxation_iterations = static_cast<int>(parseSize(a.value("--relax", "16"), "--relax"));
    p.threads = a.count("--threads", 0);
    if (p.points < 100)
      throw UsageError("body needs --points >= 100");
    cloud = makeBody(p);
    landmarks = BodySurface().landmarks();
  }
  else if (shape == "plane") {
    const std::size_t n = parseSize(a.value("--points", "200000"), "--points");
    if (n < 10)
      throw UsageError("plane needs --points >= 10");
    // A square of hexagonal rows: n points cover sqrt(3)/2 each.
    const double side = std::sqrt(double(n) * std::sqrt(3.0) / 2.0);
    cloud = makeHexPlane(side, side, 1.0);
  }
  else
    throw UsageError("unknown shape '" + shape + "' (sphere, body or plane)");

  const auto shared = cloud.makeShared();
  const pcl::Indices all = finiteIndices(cloud);
  const double amd = estimateAmd(cloud, all, *makeSearch<pcl::PointNormal>(shared, all));
  const bool quiet = a.has("--quiet") || a.has("-q");
  const SpacingStatistics spacing = quiet ? SpacingStatistics() : spacingStatistics(cloud, 20000);
  if (noise > 0.0)
    addNormalNoise(cloud, noise * amd, seed ^ 0x6e6f697365ULL);
  SaveOptions options;
  options.normals = true;
  saveCloud(output, toRgbNormal(cloud), options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (!quiet) {
    const SpacingStatistics& s = spacing;
    std::printf("%s: %s, %zu points, AMD %.4g (before noise), noise %.3g AMD = %.4g, %.1f s\n", output.c_str(),
                shape.c_str(), cloud.size(), amd, noise, noise * amd, seconds);
    std::printf("spacing before noise (nearest neighbour, 20000 points): min %.4g  median %.4g  mean %.4g  max %.4g  "
                "std/mean %.3f\n",
                s.min, s.median, s.mean, s.max, s.variation);
    for (const auto& [name, p] : landmarks)
      std::printf("landmark %-8s %.2f,%.2f,%.2f\n", name.c_str(), p.x(), p.y(), p.z());
  }
  return kOk;
}

} // namespace crass::cli
