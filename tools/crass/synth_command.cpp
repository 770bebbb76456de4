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
#include <stdexcept>
#include <string>

namespace crass::cli {

int
synthCommand(const std::vector<std::string>& args)
{
  const Arguments a(args,
                    {"-o", "--points", "--noise", "--seed", "--radius", "--length", "--sampling", "--relax",
                     "--line-spacing", "--contrast", "--threads"},
                    {"--quiet", "-q", "--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    std::printf("usage: crass synth sphere|cylinder|body|plane -o OUT [--points N] [--noise SIGMA]\n"
                "                   [--seed S] [--radius R] [--length L] [--sampling MODE]\n"
                "                   [--relax ITERATIONS]\n"
                "                   [--line-spacing R] [--contrast C] [--threads T] [--quiet]\n\n"
                "Writes a synthetic scan with exact normals (the format follows OUT's extension):\n"
                "  sphere  the paper's test sphere: a Fibonacci lattice, radius 100 (--radius),\n"
                "          500000 points (AMD about 0.5)\n"
                "  cylinder  the side of a cylinder around the z axis, no caps (two open rims),\n"
                "          radius 50 (--radius), length 200 (--length), rings of a near-hexagonal\n"
                "          lattice, 300000 points (AMD about 0.45): an analytic curved surface that\n"
                "          is no height field over a plane at large angles\n"
                "  body    a closed torso in millimetres with a navel-like dent, muscle-like bumps\n"
                "          and a neck, 1000000 points on about 0.62 m^2, sampled by --sampling\n"
                "          (nearest-neighbour distances on 1M points: std/mean, 1-99 %% range):\n"
                "    relaxed    (default) dart throwing, then --relax repulsion steps (default\n"
                "               16): near-hexagonal like a structured-light scan. 4 %%, 0.91-1.09\n"
                "               AMD; AMD 0.755 mm\n"
                "    poisson    the dart throwing alone (Poisson-disk blue noise; = --relax 0).\n"
                "               9 %%, 0.90-1.29 AMD\n"
                "    random     independent uniform points (a Poisson process). 52 %%, 0.11-2.42 AMD\n"
                "    scanlines  closed scan lines around the body, --line-spacing R times farther\n"
                "               apart than the points along them (default 2.5; 0.5 to 20), with\n"
                "               a little jitter: a laser-line body scanner. Along a line 6 %%,\n"
                "               0.87-1.13 AMD; the next line R AMD away\n"
                "    adaptive   Poisson-disk at a spacing varying smoothly over the body, the\n"
                "               density --contrast C times higher at the chest and neck than at\n"
                "               the lower back and hips (default 4; 1 to 100): an adaptively\n"
                "               decimated mesh. 20 %%, 0.69-1.55 AMD (C = 16: 36 %%)\n"
                "  plane   a hexagonal grid at spacing 1 in z = 0, normals +z, 200000 points\n"
                "--noise moves each point along its normal by a Gaussian of SIGMA AMD (normals\n"
                "stay exact); --seed seeds the body's sampling and the noise (default 1). The\n"
                "output does not depend on --threads.\n");
    return kOk;
  }
  if (a.positional().size() != 1)
    throw UsageError("synth needs one shape: sphere, cylinder, body or plane");
  if (!a.has("-o"))
    throw UsageError("synth needs -o OUT");
  const std::string shape = a.positional()[0];
  const std::string output = a.value("-o");
  const std::uint64_t seed = parseSize(a.value("--seed", "1"), "--seed");
  const double noise = parseNumber(a.value("--noise", "0"), "--noise");
  if (noise < 0.0)
    throw UsageError("--noise needs a standard deviation >= 0 (in AMD)");
  formatFromPath(output); // fail on a bad extension before the work
  if (shape != "body")
    for (const char* option : {"--sampling", "--relax", "--line-spacing", "--contrast"})
      if (a.has(option))
        throw UsageError(std::string(option) + " goes with synth body");
  if (shape != "sphere" && shape != "cylinder" && a.has("--radius"))
    throw UsageError("--radius goes with synth sphere or cylinder");
  if (shape != "cylinder" && a.has("--length"))
    throw UsageError("--length goes with synth cylinder");

  const auto start = std::chrono::steady_clock::now();
  pcl::PointCloud<pcl::PointNormal> cloud;
  std::vector<std::pair<std::string, Eigen::Vector3d>> landmarks;
  std::string sampling_name;
  if (shape == "sphere") {
    const std::size_t n = parseSize(a.value("--points", "500000"), "--points");
    const double radius = parseNumber(a.value("--radius", "100"), "--radius");
    if (n < 10 || !(radius > 0.0))
      throw UsageError("sphere needs --points >= 10 and a positive --radius");
    cloud = makeSphere(n, radius);
  }
  else if (shape == "cylinder") {
    const std::size_t n = parseSize(a.value("--points", "300000"), "--points");
    const double radius = parseNumber(a.value("--radius", "50"), "--radius");
    const double length = parseNumber(a.value("--length", "200"), "--length");
    if (n < 10 || !(radius > 0.0) || !(length > 0.0))
      throw UsageError("cylinder needs --points >= 10 and a positive --radius and --length");
    cloud = makeCylinder(n, radius, length);
  }
  else if (shape == "body") {
    BodyParameters p;
    p.points = parseSize(a.value("--points", "1000000"), "--points");
    p.seed = seed;
    try {
      p.sampling = bodySamplingFromString(a.value("--sampling", "relaxed"));
    }
    catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--sampling: ") + e.what());
    }
    const auto only_with = [&](const char* option, BodySampling sampling) {
      if (a.has(option) && p.sampling != sampling)
        throw UsageError(std::string(option) + " goes with --sampling " + toString(sampling));
    };
    only_with("--relax", BodySampling::Relaxed);
    only_with("--line-spacing", BodySampling::Scanlines);
    only_with("--contrast", BodySampling::Adaptive);
    p.relaxation_iterations = static_cast<int>(parseSize(a.value("--relax", "16"), "--relax"));
    p.scanline_spacing = parseNumber(a.value("--line-spacing", "2.5"), "--line-spacing");
    p.density_contrast = parseNumber(a.value("--contrast", "4"), "--contrast");
    p.threads = a.count("--threads", 0);
    if (p.points < 100)
      throw UsageError("body needs --points >= 100");
    if (!(p.scanline_spacing >= 0.5 && p.scanline_spacing <= 20.0))
      throw UsageError("--line-spacing needs a ratio in [0.5, 20]");
    if (!(p.density_contrast >= 1.0 && p.density_contrast <= 100.0))
      throw UsageError("--contrast needs a density ratio in [1, 100]");
    cloud = makeBody(p);
    sampling_name = toString(p.sampling);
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
    throw UsageError("unknown shape '" + shape + "' (sphere, cylinder, body or plane)");

  const auto shared = cloud.makeShared();
  const pcl::Indices all = finiteIndices(cloud);
  const double amd = estimateAmd(cloud, all, *makeSearch<pcl::PointNormal>(shared, all));
  const bool quiet = a.has("--quiet") || a.has("-q");
  const SpacingStatistics spacing = quiet ? SpacingStatistics() : spacingStatistics(cloud, 20000);
  if (noise > 0.0)
    addNormalNoise(cloud, noise * amd, seed ^ 0x6e6f697365ULL);
  SaveOptions options;
  options.normals = true;
  saveCloud(output, convertCloud<pcl::PointXYZRGBNormal>(cloud), options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (!quiet) {
    const SpacingStatistics& s = spacing;
    std::printf("%s: %s, %zu points, AMD %.4g (before noise), noise %.3g AMD = %.4g, %.1f s\n", output.c_str(),
                shape.c_str(), cloud.size(), amd, noise, noise * amd, seconds);
    std::printf("spacing before noise (nearest neighbour over a sample of %zu points): min %.4g  median %.4g  mean "
                "%.4g  max %.4g  std/mean %.3f\n",
                s.points, s.min, s.median, s.mean, s.max, s.variation);
    if (!sampling_name.empty())
      std::printf("sampling %s\n", sampling_name.c_str());
    for (const auto& [name, p] : landmarks)
      std::printf("landmark %-8s %.2f,%.2f,%.2f\n", name.c_str(), p.x(), p.y(), p.z());
  }
  return kOk;
}

} // namespace crass::cli
