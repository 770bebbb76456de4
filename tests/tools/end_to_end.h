#pragma once

// The end-to-end quality tests of issue 9: cut seeded cavities out of a scan, fill it
// with `crass fill`'s built-in defaults, measure with `crass assess --json` and read
// the measures back, with which cut cavity a filled loop belongs to.
//
// To re-measure the bounds: CRASS_E2E_VERBOSE=1 prints each run's measures,
// CRASS_E2E_SEED=S replaces every test's seed, and CRASS_E2E_FILL_ARGS="--set ..."
// is added to every `crass fill` (to check that a broken fill fails the bounds).

#include "../support/shared_data.h"
#include "cli_fixture.h"

#include <crass/assess/artificial_cavities.h>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace crass::test {

inline bool
verbose()
{
  const char* v = std::getenv("CRASS_E2E_VERBOSE");
  return v && *v && std::string(v) != "0";
}

/// `seed`, or CRASS_E2E_SEED when set.
inline int
seedFor(int seed)
{
  const char* s = std::getenv("CRASS_E2E_SEED");
  return s && *s ? std::atoi(s) : seed;
}

/// CRASS_E2E_FILL_ARGS, to add to every `crass fill` of these tests.
inline std::string
extraFillArgs()
{
  const char* s = std::getenv("CRASS_E2E_FILL_ARGS");
  return s ? std::string(" ") + s : std::string();
}

inline Eigen::Vector3d
vec3(const YAML::Node& n)
{
  return Eigen::Vector3d(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
}

/// The cavities of a `crass cut --cavities` list, as the library describes them.
inline std::vector<ArtificialCavity>
readCavities(const std::string& path, double& amd)
{
  const YAML::Node root = YAML::LoadFile(path);
  amd = root["amd"].as<double>();
  std::vector<ArtificialCavity> out;
  for (const YAML::Node& n : root["cavities"]) {
    ArtificialCavity c;
    c.id = n["id"].as<int>();
    c.shape = cavityShapeFromString(n["shape"].as<std::string>());
    c.centre = vec3(n["centre"]);
    c.normal = vec3(n["normal"]);
    c.axis = vec3(n["axis"]);
    c.radius = n["radii"][0].as<double>();
    c.radius2 = n["radii"][1].as<double>();
    if (n["harmonics"])
      c.harmonics = n["harmonics"].as<std::vector<double>>();
    if (n["phases"])
      c.phases = n["phases"].as<std::vector<double>>();
    c.points = n["points"].as<std::size_t>();
    out.push_back(c);
  }
  return out;
}

/// Runs `crass cut SCAN -o cut.ply --truth truth.ply --cavities cavities.json --random
/// K --radius RADII --seed S` in the sandbox.
inline void
cutRandom(const Sandbox& box, const std::string& scan, int count, const std::string& radii, int seed)
{
  const auto r = box.crass("cut '" + scan + "' -o cut.ply --truth truth.ply --cavities cavities.json --random " +
                           std::to_string(count) + " --radius " + radii + " --seed " + std::to_string(seed) +
                           " --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
}

/// Cuts the cavities `crass cut` chose (cavities.json) again, following the sheet
/// over links of `link_amd` AMD, and overwrites cut.ply and truth.ply. Returns the
/// points removed by crass cut and by this cut.
///
/// Why: `crass cut` links neighbours closer than 1.5 AMD. On scan lines 2.5 AMD apart,
/// on random sampling (nearest neighbours up to 2.4 AMD) and on irregular meshes that
/// graph falls apart, and its "cavity" is one segment of one scan line or a few points,
/// not a hole. crass-quality cuts over 2.5 AMD links for the same reason.
inline std::pair<std::size_t, std::size_t>
recutOnSheet(const Sandbox& box, const std::string& scan, double link_amd)
{
  double amd = 0.0;
  std::vector<ArtificialCavity> cavities = readCavities(box.path("cavities.json"), amd);
  std::size_t before = 0;
  for (const ArtificialCavity& c : cavities)
    before += c.points;
  const LoadedCloud loaded = loadCloud(box.path(scan));
  REQUIRE(loaded.has_normals);
  pcl::PointCloud<pcl::PointNormal> cloud;
  cloud.resize(loaded.cloud->size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    cloud[i].getVector3fMap() = (*loaded.cloud)[i].getVector3fMap();
    cloud[i].getNormalVector3fMap() = (*loaded.cloud)[i].getNormalVector3fMap();
  }
  CavityCutParameters parameters;
  parameters.link_distance = link_amd * amd;
  const ArtificialCut cut = cutArtificialCavities(cloud, cavities, parameters);
  pcl::PointCloud<pcl::PointXYZRGBNormal> kept, removed;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cut.point_cavity[i] < 0)
      kept.push_back((*loaded.cloud)[i]);
  for (const auto& p : cut.removed) {
    pcl::PointXYZRGBNormal q;
    q.getVector3fMap() = p.getVector3fMap();
    q.getNormalVector3fMap() = p.getNormalVector3fMap();
    removed.push_back(q);
  }
  SaveOptions options;
  options.colour = false;
  saveCloud(box.path("cut.ply"), kept, options);
  options.cavity = &cut.removed_cavity;
  saveCloud(box.path("truth.ply"), removed, options);
  return {before, cut.removed.size()};
}

/// Writes `from` without its normals to `to` (so that crass fill estimates them).
inline void
stripNormals(const Sandbox& box, const std::string& from, const std::string& to)
{
  const LoadedCloud loaded = loadCloud(box.path(from));
  SaveOptions options;
  options.normals = false;
  options.colour = false;
  saveCloud(box.path(to), *loaded.cloud, options);
}

/// Writes filled_near_cut.ply: filled.ply without the new points (cavity label >= 0)
/// farther than 2 AMD from every point of truth.ply.
inline void
nearCutFill(const Sandbox& box, double amd)
{
  const LoadedCloud filled = loadCloud(box.path("filled.ply"));
  const LoadedCloud truth = loadCloud(box.path("truth.ply"));
  REQUIRE(filled.cavity.size() == filled.cloud->size());
  pcl::PointCloud<pcl::PointXYZRGBNormal> out;
  std::vector<int> labels;
  const float reach2 = float(4.0 * amd * amd);
  for (std::size_t i = 0; i < filled.cloud->size(); ++i) {
    const auto& p = (*filled.cloud)[i];
    bool keep = filled.cavity[i] < 0;
    for (std::size_t k = 0; !keep && k < truth.cloud->size(); ++k)
      keep = (p.getVector3fMap() - (*truth.cloud)[k].getVector3fMap()).squaredNorm() <= reach2;
    if (keep) {
      out.push_back(p);
      labels.push_back(filled.cavity[i]);
    }
  }
  SaveOptions options;
  options.colour = false;
  options.cavity = &labels;
  saveCloud(box.path("filled_near_cut.ply"), out, options);
}

/// What one cut-fill-assess run measured (shares in 0-1).
struct FillMeasures {
  double amd = 0.0;
  double coverage = 0.0;
  double spill = 0.0;
  double off_surface = 0.0;
  int past_rim = 0;
  std::size_t new_points = 0;
  /// Cavities cut that removed at least 12 points (fewer make no hole: crass-quality
  /// drops them too), and how many of them a filled loop is centred on.
  std::size_t cut = 0;
  std::size_t cut_filled = 0;
  /// Filled loops centred on no cut cavity.
  std::size_t false_fills = 0;
  std::size_t loops = 0;
  /// With `near_cut`: the off-surface share of the new points within 2 AMD of a
  /// removed original (the fills of the cut cavities, without those of real holes,
  /// sampling gaps or false fills, for which the cut has no true surface).
  double off_surface_near_cut = 0.0;
  std::size_t new_points_near_cut = 0;
  /// The smallest coverage of a cut cavity that got filled (assess's per-cavity rows).
  double min_filled_coverage = 1.0;
  /// One line with all of the above, and the per-cavity coverages.
  std::string summary;
};

/// `crass fill INPUT -o filled.ply` with the built-in defaults (plus
/// CRASS_E2E_FILL_ARGS), then `crass assess --cut cut.ply --truth truth.ply --cavities cavities.json
/// --filled filled.ply --json assess.json`. A filled loop belongs to a cut cavity when
/// its centroid lies within the cavity's outline reach + 3 AMD of its centre.
inline FillMeasures
fillAndAssess(const Sandbox& box, const std::string& input, const std::string& label, bool near_cut = false)
{
  auto r = box.crass("fill '" + input + "' -o filled.ply --quiet" + extraFillArgs());
  {
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  r = box.crass("assess --cut cut.ply --truth truth.ply --cavities cavities.json --filled filled.ply "
                "--json assess.json --quiet");
  {
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  const YAML::Node a = YAML::LoadFile(box.path("assess.json"));
  const YAML::Node report = YAML::LoadFile(box.path("filled_report.json"));
  double cut_amd = 0.0;
  const std::vector<ArtificialCavity> cavities = readCavities(box.path("cavities.json"), cut_amd);

  FillMeasures m;
  m.amd = a["amd"].as<double>();
  m.coverage = a["coverage"]["value"].as<double>();
  m.spill = a["spill"]["value"].as<double>();
  m.off_surface = a["off_surface"]["value"].as<double>();
  m.past_rim = a["past_rim"]["count"].as<int>();
  m.new_points = a["new_points"].as<std::size_t>();
  m.loops = report["cavities"].size();
  std::map<int, bool> filled;
  for (const ArtificialCavity& c : cavities)
    filled[c.id] = false;
  for (const YAML::Node& loop : report["cavities"]) {
    if (loop["status"].as<std::string>() != "filled")
      continue;
    const Eigen::Vector3d centroid = vec3(loop["centroid"]);
    bool on_cut = false;
    for (std::size_t k = 0; k < cavities.size(); ++k)
      if ((centroid - cavities[k].centre).norm() < cavities[k].reach() + 3.0 * m.amd) {
        filled[cavities[k].id] = true;
        on_cut = true;
      }
    if (!on_cut)
      ++m.false_fills;
  }

  std::ostringstream s;
  s.precision(3);
  std::ostringstream per;
  per.precision(3);
  REQUIRE(a["cavities"].size() == cavities.size());
  for (const YAML::Node& c : a["cavities"]) {
    const double coverage = c["coverage"]["value"].as<double>();
    const int id = c["id"].as<int>();
    const std::size_t removed = c["coverage"]["removed"].as<std::size_t>();
    if (removed >= 12) {
      ++m.cut;
      m.cut_filled += filled[id] ? 1 : 0;
    }
    if (filled[id])
      m.min_filled_coverage = std::min(m.min_filled_coverage, coverage);
    per << " " << id << ": " << coverage << ", " << removed << ", " << (filled[id] ? "yes" : "no") << ";";
  }
  s << label << ": AMD " << m.amd << ", cut " << m.cut << " (of " << cavities.size() << "), filled " << m.cut_filled
    << ", false fills " << m.false_fills << ", loops " << m.loops << ", new points " << m.new_points << ", coverage "
    << m.coverage << ", spill " << m.spill << ", off-surface " << m.off_surface << ", past rims " << m.past_rim
    << "; per cavity (id: coverage, points cut, filled)" << per.str();
  if (near_cut) {
    nearCutFill(box, m.amd);
    r = box.crass("assess --cut cut.ply --truth truth.ply --cavities cavities.json --filled filled_near_cut.ply "
                  "--json assess_near_cut.json --quiet");
    INFO(r.output);
    REQUIRE(r.status == 0);
    const YAML::Node near = YAML::LoadFile(box.path("assess_near_cut.json"));
    m.off_surface_near_cut = near["off_surface"]["value"].as<double>();
    m.new_points_near_cut = near["new_points"].as<std::size_t>();
    s << " near the cut: " << m.new_points_near_cut << " new points, off-surface " << m.off_surface_near_cut;
  }
  m.summary = s.str();
  if (verbose())
    std::printf("%s\n", m.summary.c_str());
  return m;
}

} // namespace crass::test
