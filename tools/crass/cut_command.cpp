#include "assess_io.h"
#include "cli.h"
#include "commands.h"

#include <crass/assess/artificial_cavities.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/io/cloud_io.h>

#include <cstdio>
#include <sstream>

namespace crass::cli {

namespace {

/// "x,y,z:r", "x,y,z:r1,r2" (an ellipse) or either with ":disc", ":ellipse", ":blob".
ArtificialCavity
parseAt(const pcl::PointCloud<pcl::PointNormal>& cloud, const std::string& spec, double amd, std::uint64_t seed)
{
  std::vector<std::string> parts;
  std::stringstream in(spec);
  for (std::string part; std::getline(in, part, ':');)
    parts.push_back(part);
  if (parts.size() < 2 || parts.size() > 3)
    throw UsageError("--at needs x,y,z:r[,r2][:disc|ellipse|blob], got '" + spec + "'");
  const auto split = [&](const std::string& text) {
    std::vector<std::string> v;
    std::stringstream s(text);
    for (std::string x; std::getline(s, x, ',');)
      v.push_back(x);
    return v;
  };
  const std::vector<std::string> xyz = split(parts[0]);
  const std::vector<std::string> radii = split(parts[1]);
  if (xyz.size() != 3 || radii.empty() || radii.size() > 2)
    throw UsageError("--at needs x,y,z:r[,r2][:disc|ellipse|blob], got '" + spec + "'");
  const Eigen::Vector3d at(parseNumber(xyz[0], "--at"), parseNumber(xyz[1], "--at"), parseNumber(xyz[2], "--at"));
  const double r = parseLength(radii[0], amd, "--at radius");
  const double r2 = radii.size() > 1 ? parseLength(radii[1], amd, "--at radius") : r;
  CavityShape shape = radii.size() > 1 ? CavityShape::Ellipse : CavityShape::Disc;
  if (parts.size() == 3) {
    try {
      shape = cavityShapeFromString(parts[2]);
    }
    catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--at: ") + e.what());
    }
  }
  if (!(r > 0.0) || !(r2 > 0.0))
    throw UsageError("--at needs positive radii, got '" + spec + "'");
  return cavityAt(cloud, at, shape, r, r2, seed);
}

} // namespace

int
cutCommand(const std::vector<std::string>& args)
{
  const Arguments a(
      args, {"-o", "--truth", "--cavities", "--at", "--random", "--radius", "--seed", "--shape", "--gap", "--link"},
      {"--quiet", "-q", "--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    std::printf("usage: crass cut IN -o CUT --truth TRUTH.ply --cavities CAVITIES.json\n"
                "                 (--at x,y,z:r[,r2][:disc|ellipse|blob] ... |\n"
                "                  --random K --radius MIN:MAX [--shape disc|ellipse|blob|mixed] [--gap G])\n"
                "                 [--link L] [--seed S] [--quiet]\n\n"
                "Cuts artificial cavities out of a complete scan with normals (paper Sec. 4.1): around\n"
                "each centre, the outline (disc, ellipse of semi-axes r and r2, or an irregular blob\n"
                "of mean radius r) in the tangent plane, removing only the sheet of points connected\n"
                "to the centre and facing its normal, never the far side. Lengths are cloud units, or\n"
                "AMD with the suffix amd (5amd). Random cavities are centred on random points, their\n"
                "outlines at least --gap apart (default 12amd) and never overlapping; --shape mixed\n"
                "(default) cycles disc, ellipse, blob. --link: points closer than L are neighbours on\n"
                "the sheet (default 1.5amd). Irregular samplings need more, or the cut removes\n"
                "fragments only: about 2.5amd for random points or real mesh vertices, more than the\n"
                "line spacing for scan lines (3amd for lines 2.5 AMD apart).\n"
                "Writes CUT (the scan without the cavities, in input order), TRUTH (the removed points\n"
                "with x y z nx ny nz and the int field cavity = cavity id) and CAVITIES (id, shape,\n"
                "centre, normal, axis, radii, point count).\n");
    return kOk;
  }
  if (a.positional().size() != 1)
    throw UsageError("cut needs exactly one input file");
  for (const char* need : {"-o", "--truth", "--cavities"})
    if (!a.has(need))
      throw UsageError(std::string("cut needs ") + need);
  if (a.has("--at") == a.has("--random"))
    throw UsageError("cut needs either --at or --random");
  const std::string input = a.positional()[0];
  const std::string output = a.value("-o");
  const std::string truth_path = a.value("--truth");
  formatFromPath(output);
  formatFromPath(truth_path);
  if (output == input || truth_path == input)
    throw UsageError("the outputs must not overwrite the input");

  const LoadedCloud loaded = loadCloud(input);
  if (!loaded.has_normals)
    throw UsageError(input + " has no normals; cut needs them to follow the surface (crass synth writes them)");
  const pcl::PointCloud<pcl::PointNormal> cloud = convertCloud<pcl::PointNormal>(*loaded.cloud);
  const pcl::Indices finite = finiteIndices(cloud);
  const auto shared = cloud.makeShared();
  const double amd = finite.size() >= 2 ? estimateAmd(cloud, finite, *makeSearch<pcl::PointNormal>(shared, finite))
                                        : 0.0;
  if (!(amd > 0.0))
    throw UsageError(input + ": cannot estimate the average minimum distance");
  const std::uint64_t seed = parseSize(a.value("--seed", "1"), "--seed");

  std::vector<ArtificialCavity> cavities;
  if (a.has("--at")) {
    int id = 0;
    for (const std::string& spec : a.values("--at")) {
      ArtificialCavity c = parseAt(cloud, spec, amd, seed + static_cast<std::uint64_t>(id));
      c.id = id++;
      for (const ArtificialCavity& other : cavities)
        if ((other.centre - c.centre).norm() < other.reach() + c.reach())
          throw UsageError("--at " + spec + " overlaps cavity " + std::to_string(other.id));
      cavities.push_back(c);
    }
  }
  else {
    RandomCavityOptions o;
    o.count = parseSize(a.value("--random"), "--random");
    const std::string range = a.value("--radius");
    const auto colon = range.find(':');
    if (range.empty())
      throw UsageError("--random needs --radius MIN:MAX");
    o.min_radius = parseLength(range.substr(0, colon), amd, "--radius");
    o.max_radius = colon == std::string::npos ? o.min_radius : parseLength(range.substr(colon + 1), amd, "--radius");
    if (!(o.min_radius > 0.0) || o.max_radius < o.min_radius)
      throw UsageError("--radius needs 0 < MIN <= MAX");
    o.gap = parseLength(a.value("--gap", "12amd"), amd, "--gap");
    o.seed = seed;
    const std::string shape = a.value("--shape", "mixed");
    if (shape != "mixed") {
      try {
        o.shapes = {cavityShapeFromString(shape)};
      }
      catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--shape: ") + e.what());
      }
    }
    cavities = randomArtificialCavities(cloud, o);
    if (cavities.size() < o.count)
      std::fprintf(stderr, "crass cut: room for %zu of %zu cavities only\n", cavities.size(), o.count);
  }

  CavityCutParameters cut_parameters;
  if (a.has("--link")) {
    cut_parameters.link_distance = parseLength(a.value("--link"), amd, "--link");
    if (!(cut_parameters.link_distance > 0.0))
      throw UsageError("--link needs a positive length, got '" + a.value("--link") + "'");
  }
  const ArtificialCut cut = cutArtificialCavities(cloud, cavities, cut_parameters);
  // The kept points keep everything the input had (colour too).
  pcl::PointCloud<pcl::PointXYZRGBNormal> kept;
  kept.reserve(cut.kept.size());
  for (std::size_t i = 0; i < loaded.cloud->size(); ++i)
    if (cut.point_cavity[i] < 0)
      kept.push_back((*loaded.cloud)[i]);
  SaveOptions kept_options;
  kept_options.colour = loaded.has_colour;
  saveCloud(output, kept, kept_options);
  SaveOptions truth_options;
  truth_options.cavity = &cut.removed_cavity;
  saveCloud(truth_path, convertCloud<pcl::PointXYZRGBNormal>(cut.removed), truth_options);
  writeCavityList(a.value("--cavities"), cut.cavities, input, amd);

  if (!(a.has("--quiet") || a.has("-q"))) {
    std::printf("%s: %zu points, AMD %.4g; %zu cavities, %zu points removed, %zu kept\n", input.c_str(), cloud.size(),
                amd, cut.cavities.size(), cut.removed.size(), cut.kept.size());
    for (const ArtificialCavity& c : cut.cavities)
      std::printf("  cavity %d: %-7s at %.2f,%.2f,%.2f radii %.3g,%.3g: %zu points\n", c.id, toString(c.shape),
                  c.centre.x(), c.centre.y(), c.centre.z(), c.radius, c.radius2, c.points);
  }
  for (const ArtificialCavity& c : cut.cavities)
    if (c.points == 0)
      std::fprintf(stderr, "crass cut: cavity %d removed no point (its centre is taken by another)\n", c.id);
  return kOk;
}

} // namespace crass::cli
