// crass-quality: the quality benchmark of issues 9 and 10. On every scan of the shared
// data folder, on synthetic bodies in several samplings and on an analytic sphere and
// cylinder, cuts seeded cavities, fills them with `crass fill`'s built-in defaults (the
// same runner) and with Screened Poisson (PCL's pcl::Poisson on crops around each
// cavity), assesses both the same way and writes one row per scan and method to a
// Markdown file; real holes (mesh boundary loops, range grids) are measured against the
// scan's own mesh. A benchmark, not a test: nothing here asserts a quality.

#include "crass_quality_cuts.h"
#include "crass_quality_match.h"
#include "crass_quality_oracle.h"
#include "crass_quality_pictures.h"
#include "crass_quality_places.h"
#include "crass_quality_poisson.h"

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/assessment.h>
#include <crass/assess/assessment_mesh.h>
#include <crass/assess/synthetic.h>
#include <crass/assess/synthetic_body.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/io/atomic_file.h>
#include <crass/io/cloud_io.h>
#include <crass/io/mesh_io.h>
#include <crass/io/point_conversion.h>
#include <crass/pipeline/config.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/runner.h>

#include <pcl/common/io.h>
#include <pcl/common/point_tests.h>

#include <Eigen/Geometry>

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using crass::ArtificialCavity;
using Cloud = pcl::PointCloud<pcl::PointNormal>;

namespace {

using crass::quality::addPlacedCavities;
using crass::quality::estimateAmdOf;
using crass::quality::foldPlaces;
using crass::quality::shellQuote;

using Clock = std::chrono::steady_clock;

struct Options {
  std::string data_dir;
  std::string output = "docs/quality.md";
  std::string crass = CRASS_BINARY_PATH;
  std::size_t body_points = 200000;
  std::size_t big_points = 1000000;
  std::size_t body_cavities = 30;
  std::size_t big_cavities = 100;
  std::size_t scan_cavities = 8;
  /// The scans with faces also sampled densely (`body_points` points on their faces),
  /// as a body scanner would see that shape.
  std::vector<std::string> dense{"smplx_neutral_body"};
  unsigned threads = 2;
  bool smoke = false;
  bool keep = false;
  /// Print every cut cavity's row (coverage, spill, off-surface) to stderr.
  bool details = false;
  /// The Screened Poisson baseline: one run per depth (none: no baseline), on the
  /// mesh's vertices instead of its triangles sampled at the scan's spacing.
  std::vector<int> poisson_depths{10};
  bool poisson_vertices = false;
  bool analytic = true;
  /// Overrides of the default configuration (`--set KEY=VALUE`, as `crass fill --set`),
  /// for trying a parameter on every scan.
  std::vector<std::string> sets;
  /// Only the rows whose label contains one of these (empty: all).
  std::vector<std::string> only;
  /// Where each scan's hardest filled cavity is drawn (empty: no pictures), and by which
  /// viewer.
  std::string pictures;
  std::string viewer;
  std::string command;
};

/// Whether the row `label` is one of those asked for with --only.
bool
wanted(const Options& o, const std::string& label)
{
  if (o.only.empty())
    return true;
  for (const std::string& part : o.only)
    if (label.find(part) != std::string::npos)
      return true;
  return false;
}

/// One fill of one scan's cuts, measured (crass's, or a baseline's).
struct MethodRow {
  std::string method;
  std::size_t new_points = 0;
  std::size_t cavities = 0, cavities_with_points = 0;
  double coverage = 0.0;
  double shape_cavity_median = 0.0;
  crass::Statistics shape;
  double paper_mean = 0.0;
  double density = 0.0;
  double jump_median = 0.0;
  double seconds = 0.0;
};

/// One row of the cut table.
struct CutRow {
  std::string scan, how;
  std::size_t points = 0;
  double amd = 0.0;
  bool ok = false;
  std::string note;
  crass::quality::MatchResult match;
  double coverage = 0.0, spill = 0.0, off_surface = 0.0;
  /// The oracle's coverage (fresh samples of the true surface; NaN without them).
  double oracle_coverage = std::numeric_limits<double>::quiet_NaN();
  std::size_t new_points = 0, past_rim = 0;
  /// The scan is a closed surface: no open rim, no past-rim count.
  bool closed = false;
  /// The filled loops on no cut rim: false fills and gap fills.
  crass::quality::FillSplit split;
  double fill_seconds = 0.0;
  /// What the shape error is measured against, and crass's and the baselines' fills.
  std::string shape_reference;
  std::vector<MethodRow> methods;
  /// The picture of the hardest filled cavity (file name in Options::pictures) and
  /// what it shows, or why there is none.
  std::string picture, picture_caption;
};

/// One row of the real-holes table.
struct MeshRow {
  std::string scan, faces;
  bool ok = false;
  std::string note;
  crass::MeshAssessment m;
  double fill_seconds = 0.0;
};

std::string
sharedDataDir(const std::string& given)
{
  if (!given.empty())
    return given;
  if (const char* env = std::getenv("CRASS_SHARED_DATA"))
    return env;
  return CRASS_SHARED_DATA_DIR;
}

double
since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The cloud with white colour, and without its normals unless `normals`.
crass::PipelineCloud
toPipeline(const Cloud& cloud, bool normals)
{
  crass::PipelineCloud out = crass::convertCloud<crass::PipelinePoint>(cloud);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  if (!normals)
    for (crass::PipelinePoint& p : out)
      p.normal_x = p.normal_y = p.normal_z = nan;
  return out;
}

/// The built-in default configuration, as `crass fill` uses it without -c.
crass::PipelineConfig
defaultConfig(const std::vector<std::string>& sets)
{
  return crass::parseConfig(crass::defaultConfigText(), "built-in default", sets);
}

/// The scan with normals: the file's, or estimated by the default configuration's
/// normals stage (as `crass fill` does), non-finite points dropped.
Cloud
scanWithNormals(const std::string& path, bool& had_normals, const Options& o)
{
  crass::PipelineConfig config = defaultConfig(o.sets);
  std::vector<crass::StageConfig> normals;
  for (const crass::StageConfig& s : config.stages)
    if (s.stage() == "normals")
      normals.push_back(s);
  if (normals.empty())
    throw std::runtime_error("the default configuration has no normals stage");
  config.stages = normals;
  crass::RunOptions options;
  options.threads = o.threads;
  crass::LoadInfo info;
  const crass::RunState state = crass::runStages(config, path, options, info);
  had_normals = info.file_normals;
  return crass::convertCloud<pcl::PointNormal>(*state.cloud);
}

/// The bounding box of the cloud's finite points.
Eigen::AlignedBox3d
boundsOf(const Cloud& cloud)
{
  Eigen::AlignedBox3d box;
  for (const auto& p : cloud)
    if (pcl::isFinite(p))
      box.extend(crass::positionOf(p));
  return box;
}

double
diagonal(const Cloud& cloud)
{
  return boundsOf(cloud).diagonal().norm();
}

/// A scan file's mesh: its faces, or its range grid as triangles.
struct ScanMesh {
  Cloud vertices;
  std::vector<crass::MeshTriangle> triangles;
  std::string faces;
};

ScanMesh
loadScanMesh(const std::string& path)
{
  ScanMesh m;
  const crass::LoadedMesh mesh = crass::loadMesh(path);
  pcl::copyPointCloud(*mesh.vertices.cloud, m.vertices);
  m.triangles = mesh.triangles;
  m.faces = std::to_string(mesh.triangles.size()) + " faces";
  if (!mesh.grid.empty()) {
    const auto grid = crass::rangeGridTriangles(mesh.grid, mesh.grid_columns, mesh.grid_rows, m.vertices);
    m.triangles.insert(m.triangles.end(), grid.begin(), grid.end());
    m.faces = "range grid " + std::to_string(mesh.grid_columns) + "x" + std::to_string(mesh.grid_rows);
  }
  return m;
}

/// The vertices on the mesh's open edges.
std::vector<Eigen::Vector3d>
meshRim(const ScanMesh& mesh)
{
  std::vector<Eigen::Vector3d> rim;
  for (const crass::MeshBoundaryLoop& loop : crass::meshBoundaryLoops(mesh.triangles, mesh.vertices.size()))
    for (std::uint32_t v : loop.vertices)
      rim.push_back(crass::positionOf(mesh.vertices[v]));
  return rim;
}

/// Assesses a baseline's fill of the cut: the kept points, then `points` labelled with
/// the ids of the cavities they fill (`cavity`), measured as crass's fill is (`in`
/// with only the filled cloud and its labels replaced).
crass::Assessment
assessAdded(const crass::AssessmentInput& in,
            const crass::AssessmentParameters& parameters,
            const Cloud& kept,
            const Cloud& points,
            const std::vector<int>& cavity)
{
  Cloud filled = kept;
  filled += points;
  std::vector<int> labels(kept.size(), -1);
  labels.insert(labels.end(), cavity.begin(), cavity.end());
  crass::AssessmentInput with = in;
  with.filled = &filled;
  with.filled_labels = &labels;
  return crass::assessFill(with, parameters);
}

/// The measures of one fill that the method table shows.
MethodRow
methodRow(const std::string& method, const crass::Assessment& a, double seconds)
{
  MethodRow m;
  m.method = method;
  m.new_points = a.points.size();
  m.cavities = a.cavities.size();
  m.cavities_with_points = a.shape_cavities;
  m.coverage = a.overall.coverage;
  m.shape_cavity_median = a.shape_error_cavity_median;
  m.shape = a.overall.shape_error;
  m.paper_mean = a.overall.paper_error.mean;
  m.density = a.overall.sampling_density;
  m.jump_median = a.overall.normal_jump.median;
  m.seconds = seconds;
  return m;
}

/// Per cavity, on stderr: what --details shows.
void
printCavities(const std::string& name, const std::string& method, const crass::Assessment& a)
{
  for (const crass::CavityAssessment& c : a.cavities)
    std::fprintf(stderr,
                 "%s %s cavity %d %s at (%.4g, %.4g, %.4g): removed %zu new %zu cover %.1f %% spill %.1f %% off %.1f "
                 "%% shape mean %.3f p95 %.3f density %.2f jump %.1f deg\n",
                 name.c_str(), method.c_str(), c.id, c.shape.c_str(), c.frame.origin.x(), c.frame.origin.y(),
                 c.frame.origin.z(), c.removed, c.new_points, 100.0 * c.coverage, 100.0 * c.spill_share,
                 100.0 * c.off_surface_share, c.shape_error.mean, c.shape_error.p95, c.sampling_density,
                 c.normal_jump.median);
}

/// Per cut cavity, on stderr: the loops on its rim and how much of it one loop
/// follows (what --details shows of the matching).
void
printMatches(const std::string& name,
             const std::vector<int>& ids,
             const crass::quality::MatchResult& m,
             const std::vector<crass::Cavity>& reported)
{
  for (std::size_t k = 0; k < m.loops_of.size() && k < ids.size(); ++k) {
    std::string loops;
    for (int l : m.loops_of[k])
      loops += (loops.empty() ? "" : ", ") + std::to_string(reported[std::size_t(l)].id);
    std::fprintf(stderr, "%s match cavity %d: %zu loops on its rim (%s)%s%s\n", name.c_str(), ids[k],
                 m.loops_of[k].size(), loops.empty() ? "none" : loops.c_str(),
                 std::isfinite(m.rim_reached[k])
                     ? (", the loop follows " + std::to_string(int(std::lround(100.0 * m.rim_reached[k]))) +
                        " % of its rim points")
                           .c_str()
                     : "",
                 m.found[k] ? ", found" : "");
  }
}

/// The true surface of a scan, when better known than its removed points.
struct TrueSurface {
  crass::AnalyticSurface analytic;
  crass::SurfaceMesh mesh;
  /// Fresh samples of the same surface at the scan's sampling (the oracle), or null.
  const Cloud* fresh = nullptr;
  /// A third-party scan: its hardest cavity is named, not drawn (a picture of it would
  /// be a copy of its data, which the project does not ship).
  bool third_party = false;
  /// A closed surface (the synthetic body, the sphere) has no open rim to fill past.
  bool closed = false;
};

/// Cuts, fills with the defaults and with the Poisson baseline, assesses and matches
/// one scan.
CutRow
runCut(const std::string& name,
       const std::string& how,
       const Cloud& complete,
       double amd,
       bool write_normals,
       std::vector<ArtificialCavity> cavities,
       const std::string& work,
       const Options& options,
       const TrueSurface& surface = TrueSurface())
{
  CutRow row;
  row.scan = name;
  row.how = how;
  row.points = complete.size();
  // Links of 2.5 AMD: on irregular sampling the first ring of neighbours lies near
  // 1.8 AMD, and the default 1.5 AMD graph falls apart there; longer across scan lines.
  crass::CavityCutParameters cut_parameters;
  cut_parameters.link_distance = crass::quality::cutLinkDistance(complete, amd);
  if (cut_parameters.link_distance > 2.5 * amd * (1.0 + 1e-9)) {
    char link[64];
    std::snprintf(link, sizeof link, "; cut over links of %.1f AMD", cut_parameters.link_distance / amd);
    row.how += link;
  }
  // Cavities that removed (almost) nothing are no holes: cut again without them.
  crass::ArtificialCut cut = crass::cutArtificialCavities(complete, cavities, cut_parameters);
  const std::vector<int> thin = crass::quality::thinPartCavities(cut, amd);
  std::vector<ArtificialCavity> real;
  for (const ArtificialCavity& c : cut.cavities)
    if (c.points >= 12 && std::find(thin.begin(), thin.end(), c.id) == thin.end())
      real.push_back(c);
  if (!thin.empty())
    row.how += "; " + std::to_string(thin.size()) + " across parts thinner than 2 AMD dropped";
  if (real.size() != cut.cavities.size())
    cut = crass::cutArtificialCavities(complete, real, cut_parameters);
  const std::string cut_path = work + "/" + name + "_cut.ply";
  crass::SaveOptions save;
  save.normals = write_normals;
  crass::saveCloud(cut_path, toPipeline(cut.kept, write_normals), save);
  const std::string truth_path = work + "/" + name + "_truth.ply";
  if (options.keep || !options.pictures.empty()) { // the removed points, for `crass assess --truth`
    crass::SaveOptions truth;
    truth.normals = true;
    truth.cavity = &cut.removed_cavity;
    crass::saveCloud(truth_path, toPipeline(cut.removed, true), truth);
  }

  crass::RunOptions run;
  run.threads = options.threads;
  crass::LoadInfo info;
  const auto t0 = Clock::now();
  const crass::RunState state = crass::runStages(defaultConfig(options.sets), cut_path, run, info);
  row.fill_seconds = since(t0);
  row.amd = state.amd;
  const Cloud filled = crass::convertCloud<pcl::PointNormal>(*state.cloud);

  crass::AssessmentInput in;
  in.cut = &cut.kept;
  in.filled = &filled;
  in.filled_labels = &state.labels;
  in.truth = &cut.removed;
  in.truth_cavity = &cut.removed_cavity;
  in.cavities = &cut.cavities;
  in.surface = surface.mesh;
  crass::AssessmentParameters p;
  p.amd = state.amd;
  p.threads = options.threads;
  p.analytic = surface.analytic;
  const crass::Assessment a = crass::assessFill(in, p);
  row.coverage = a.overall.coverage;
  row.spill = a.overall.spill_share;
  row.off_surface = a.overall.off_surface_share;
  if (surface.mesh.triangles) {
    // The cut table's off-surface share stays against the PCA plane, as before the
    // mesh was the true surface (so that it compares across runs); the method table
    // measures against the mesh.
    crass::AssessmentInput plain = in;
    plain.surface = crass::SurfaceMesh();
    row.off_surface = crass::assessFill(plain, p).overall.off_surface_share;
  }
  row.new_points = a.points.size();
  row.shape_reference = a.shape_reference;
  row.methods.push_back(methodRow("crass", a, row.fill_seconds));
  if (options.details)
    printCavities(name, "crass", a);

  // The oracle: the same cavities cut out of fresh samples of the true surface, whose
  // removed points are then the fill (normals turned like the scan's).
  if (surface.fresh) {
    Cloud turned = *surface.fresh;
    const auto scan_shared = complete.makeShared();
    const auto search = crass::makeSearch<pcl::PointNormal>(scan_shared, crass::finiteIndices(complete));
    pcl::Indices nn;
    std::vector<float> d2;
    for (pcl::PointNormal& q : turned)
      if (search->nearestKSearch(q, 1, nn, d2) == 1 &&
          q.getNormalVector3fMap().dot(complete[crass::ix(nn[0])].getNormalVector3fMap()) < 0.0f)
        q.getNormalVector3fMap() = -q.getNormalVector3fMap();
    const crass::ArtificialCut fresh = crass::cutArtificialCavities(turned, cut.cavities, cut_parameters);
    const crass::Assessment oa = assessAdded(in, p, cut.kept, fresh.removed, fresh.removed_cavity);
    row.oracle_coverage = oa.overall.coverage;
    row.methods.push_back(methodRow("oracle (fresh samples)", oa, 0.0));
    if (options.details)
      printCavities(name, "oracle", oa);
  }

  // The baseline sees the cut as the fill did: the same points, the same normals
  // (estimated by the fill where the file has none; the filled cloud starts with them).
  Cloud seen;
  for (std::size_t i = 0; i < filled.size() && i < cut.kept.size(); ++i)
    seen.push_back(filled[i]);
  for (int depth : options.poisson_depths) {
    crass::quality::PoissonParameters pp;
    pp.depth = depth;
    pp.vertices = options.poisson_vertices;
    pp.scan_extent = boundsOf(complete).sizes().maxCoeff();
    const crass::quality::PoissonFill fill = crass::quality::poissonFill(seen, cut.cavities, state.amd, pp);
    const crass::Assessment pa = assessAdded(in, p, cut.kept, fill.points, fill.cavity);
    std::string method = "Poisson d" + std::to_string(depth) + (options.poisson_vertices ? " vertices" : "");
    if (fill.reconstructed)
      method += " (crops at " + std::to_string(fill.crop_depth_min) +
                (fill.crop_depth_max > fill.crop_depth_min ? "-" + std::to_string(fill.crop_depth_max) : "") + ")";
    row.methods.push_back(methodRow(method, pa, fill.seconds));
    if (options.details)
      printCavities(name, method, pa);
  }

  std::vector<int> ids;
  for (const ArtificialCavity& c : cut.cavities)
    ids.push_back(c.id);
  const std::vector<crass::Cavity> no_loops;
  const Cloud scan = state.selection ? crass::convertCloud<pcl::PointNormal>(*state.selection->cloud) : cut.kept;
  const std::vector<crass::Cavity>& loops = state.selection ? state.selection->loops : no_loops;
  row.match = crass::quality::matchLoops(cut.kept, cut.removed, cut.removed_cavity, ids, scan, loops,
                                         state.cavity_reports, state.amd);
  const crass::quality::NewPointPlaces places = crass::quality::placeNewPoints(
      filled, state.labels, a.points, surface.mesh, surface.closed, state.amd, options.threads);
  row.past_rim = places.past_rim;
  row.closed = places.closed;
  row.split = crass::quality::splitFalseFills(row.match, places);
  if (options.details)
    printMatches(name, ids, row.match, loops);
  row.ok = true;
  if (!options.pictures.empty()) {
    const crass::quality::PictureTools tools{options.crass, options.viewer, options.pictures, options.threads};
    const crass::quality::Picture picture = crass::quality::drawHardest(name, cut_path, truth_path, work, a, ids,
                                                                        row.match, loops, tools, !surface.third_party);
    row.picture = picture.file;
    row.picture_caption = picture.caption;
  }
  if (!options.keep)
    fs::remove(cut_path);
  return row;
}

/// Fills an uncut scan with the defaults and measures it against its own mesh.
MeshRow
runMesh(const std::string& name, const std::string& path, const ScanMesh& mesh, const Options& options)
{
  MeshRow row;
  row.scan = name;
  row.faces = mesh.faces;
  for (const auto& p : mesh.vertices)
    if (!pcl::isFinite(p)) {
      row.note = "non-finite vertices";
      return row;
    }
  crass::RunOptions run;
  run.threads = options.threads;
  crass::LoadInfo info;
  const auto t0 = Clock::now();
  const crass::RunState state = crass::runStages(defaultConfig(options.sets), path, run, info);
  row.fill_seconds = since(t0);
  const Cloud filled = crass::convertCloud<pcl::PointNormal>(*state.cloud);
  crass::MeshAssessmentInput in;
  in.vertices = &mesh.vertices;
  in.triangles = &mesh.triangles;
  in.filled = &filled;
  in.filled_labels = &state.labels;
  crass::MeshAssessmentParameters p;
  p.amd = state.amd;
  p.threads = options.threads;
  row.m = crass::assessMeshFill(in, p);
  row.ok = true;
  return row;
}

/// Whether this crass has `synth body --sampling` (the branch synth-sampling).
bool
synthHasSampling(const Options& options)
{
  const std::string cmd = shellQuote(options.crass) + " synth --help 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe)
    return false;
  std::string text;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
    text.append(buffer, n);
  pclose(pipe);
  return text.find("--sampling") != std::string::npos;
}

struct BodyRow {
  std::string label;
  std::string synth; // arguments after `crass synth body -o FILE`
  std::size_t points;
  std::size_t cavities;
  bool strip_normals;
};

std::vector<BodyRow>
bodyRows(const Options& o)
{
  const std::string n = std::to_string(o.body_points);
  if (o.smoke)
    return {{"body-smoke", "--points " + n + " --relax 4", o.body_points, o.body_cavities, false}};
  std::vector<BodyRow> rows;
  if (synthHasSampling(o)) {
    for (const char* s : {"relaxed", "poisson", "random", "scanlines", "adaptive"})
      rows.push_back(
          {std::string("body-") + s, "--points " + n + " --sampling " + s, o.body_points, o.body_cavities, false});
    rows.push_back({"body-poisson-noise", "--points " + n + " --sampling poisson --noise 0.25", o.body_points,
                    o.body_cavities, false});
  }
  else {
    rows.push_back({"body-relaxed", "--points " + n + " --relax 16", o.body_points, o.body_cavities, false});
    rows.push_back({"body-darts", "--points " + n + " --relax 0", o.body_points, o.body_cavities, false});
    rows.push_back(
        {"body-darts-noise", "--points " + n + " --relax 0 --noise 0.25", o.body_points, o.body_cavities, false});
  }
  rows.push_back({"body-relaxed-noise-nonormals", "--points " + n + " --relax 16 --noise 0.25", o.body_points,
                  o.body_cavities, true});
  if (o.big_points > 0)
    rows.push_back({"body-relaxed-" + std::to_string(o.big_points / 1000) + "k",
                    "--points " + std::to_string(o.big_points) + " --relax 16", o.big_points, o.big_cavities, false});
  return rows;
}

/// A synthetic scan whose true surface is analytic.
struct AnalyticRow {
  std::string label, how;
  Cloud cloud;
  /// `--analytic` spec of the surface; where 30 AMD cavities go; its open rims.
  std::string surface;
  std::vector<Eigen::Vector3d> places, rim;
  /// The same surface sampled afresh: the cloud turned about its symmetry.
  Cloud fresh;
};

std::vector<AnalyticRow>
analyticRows(const Options& o)
{
  std::vector<AnalyticRow> rows;
  const std::string k = std::to_string(o.scan_cavities);
  AnalyticRow sphere;
  sphere.label = "sphere";
  sphere.how = "synth sphere (R 100, 500000 points); " + k + " random + 2 of 30 AMD at the poles";
  sphere.cloud = crass::makeSphere(500000, 100.0);
  sphere.surface = "sphere:0,0,0,100";
  sphere.places = {{0.0, 0.0, 100.0}, {0.0, 0.0, -100.0}};
  sphere.fresh = crass::quality::turnedAbout(sphere.cloud, Eigen::Vector3d::Zero(),
                                             Eigen::Vector3d(1.0, 2.0, 3.0).normalized(), 0.7, 0.0);
  rows.push_back(sphere);
  AnalyticRow cylinder;
  cylinder.label = "cylinder";
  cylinder.how = "synth cylinder (R 50, length 200, 300000 points); " + k + " random + 2 of 30 AMD on the side";
  const double length = 200.0;
  cylinder.cloud = crass::makeCylinder(300000, 50.0, length);
  cylinder.surface = "cylinder:0,0,0,0,0,1,50";
  cylinder.places = {{50.0, 0.0, 0.0}, {-50.0, 0.0, 40.0}};
  // The two open rims: the first and last rings.
  for (const pcl::PointNormal& q : cylinder.cloud)
    if (std::abs(q.z) > 0.5 * length - 1.0)
      cylinder.rim.push_back(crass::positionOf(q));
  cylinder.fresh = crass::quality::turnedAbout(cylinder.cloud, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.3,
                                               0.2);
  rows.push_back(cylinder);
  return rows;
}

std::vector<ArtificialCavity>
randomCavities(const Cloud& cloud, double amd, std::size_t count, double max_radius, std::uint64_t seed)
{
  crass::RandomCavityOptions r;
  r.count = count;
  r.min_radius = 3.0 * amd;
  r.max_radius = std::max(r.min_radius, max_radius);
  r.gap = 12.0 * amd;
  r.seed = seed;
  return crass::randomArtificialCavities(cloud, r);
}

/// Seeded cuts of a scan: `random` random cavities (3 AMD to min(30 AMD, 6 % of the
/// bounding-box diagonal)), then up to `limit` of 8 AMD (or that bound) at `places`,
/// each where it keeps 12 AMD from the others; how many of each were placed.
struct PlacedCuts {
  std::vector<ArtificialCavity> cavities;
  std::size_t random = 0;
  std::size_t placed = 0;
};

PlacedCuts
placeCuts(const Cloud& scan,
          double amd,
          std::size_t random,
          const std::vector<Eigen::Vector3d>& places,
          std::uint64_t seed,
          std::size_t limit = std::numeric_limits<std::size_t>::max())
{
  PlacedCuts out;
  const double upper = std::min(30.0 * amd, 0.06 * diagonal(scan));
  out.cavities = randomCavities(scan, amd, random, upper, 7);
  out.random = out.cavities.size();
  addPlacedCavities(scan, places, std::min(8.0 * amd, upper), 12.0 * amd, seed, out.cavities, limit);
  out.placed = out.cavities.size() - out.random;
  return out;
}

/// The true surface of a third-party scan: its faces, where it has some, and fresh
/// samples of them round the cavities for the oracle (into `fresh`, which must outlive
/// the result; `smooth`: the vertex normals interpolated, as the scan was sampled).
TrueSurface
facesOf(const ScanMesh& mesh, const std::vector<ArtificialCavity>& cavities, double amd, bool smooth, Cloud& fresh)
{
  TrueSurface truth;
  truth.third_party = true;
  if (mesh.triangles.empty())
    return truth;
  truth.mesh.vertices = &mesh.vertices;
  truth.mesh.triangles = &mesh.triangles;
  fresh = crass::quality::sampleMeshLike(mesh.vertices, mesh.triangles, cavities, amd, 23, smooth);
  truth.fresh = &fresh;
  return truth;
}

/// A scan with faces sampled on its faces at a body scanner's density (`body_points`
/// points, Poisson-disk, normals from the vertex normals), cut like a synthetic body
/// (random cavities) plus cavities in its most concave places, where a scanner's view
/// is occluded, and filled and assessed against the faces.
CutRow
runDense(const std::string& name, const ScanMesh& mesh, const std::string& work, const Options& o)
{
  const std::string label = name + "-" + std::to_string(o.body_points / 1000) + "k";
  const Cloud scan = crass::quality::sampleMesh(mesh.vertices, mesh.triangles, o.body_points, 29);
  const double amd = estimateAmdOf(scan);
  const std::size_t concave = 5;
  PlacedCuts cuts = placeCuts(scan, amd, o.body_cavities, crass::quality::concavePlaces(scan, 16.0 * amd, concave, 31),
                              37, concave);
  crass::quality::keepAwayFrom(meshRim(mesh), amd, cuts.cavities);
  Cloud fresh;
  const TrueSurface truth = facesOf(mesh, cuts.cavities, amd, true, fresh);
  const std::string how = "its faces sampled at " + std::to_string(scan.size()) +
                          " points (Poisson-disk, vertex normals interpolated); placed " + std::to_string(cuts.random) +
                          " random + " + std::to_string(cuts.placed) + " in concave places";
  return runCut(label, how, scan, amd, true, cuts.cavities, work, o, truth);
}

/// `v` printed with `format`, "-" when it is not finite.
std::string
fixed(double v, const char* format)
{
  if (!std::isfinite(v))
    return "-";
  char t[32];
  std::snprintf(t, sizeof t, format, v);
  return t;
}

std::string
percent(double v)
{
  return fixed(100.0 * v, "%.1f %%");
}

std::string
cutTable(const std::vector<CutRow>& rows)
{
  std::ostringstream s;
  s << "| scan | cavities (how) | points | AMD | loops (closed) | cut | found as one closed loop | filled | false "
       "fills | gap fills | coverage | oracle's coverage | spill | off-surface | past open rims | fill time |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  char amd[32], t[32];
  for (const CutRow& r : rows) {
    if (!r.ok) {
      s << "| " << r.scan << " | " << r.how << " | | | | | | | | | | | | | | skipped: " << r.note << " |\n";
      continue;
    }
    std::snprintf(amd, sizeof amd, "%.3g", r.amd);
    std::snprintf(t, sizeof t, "%.1f s", r.fill_seconds);
    s << "| " << r.scan << " | " << r.how << " | " << r.points << " | " << amd << " | " << r.match.loops << " ("
      << r.match.closed << ") | " << r.match.cut << " | " << r.match.found_count << " | " << r.match.filled_count
      << " | " << r.split.false_fills << " | " << r.split.gap_fills << " | " << percent(r.coverage) << " | "
      << (std::isfinite(r.oracle_coverage) ? percent(r.oracle_coverage) : std::string("-")) << " | " << percent(r.spill)
      << " | " << percent(r.off_surface) << " | " << (r.closed ? std::string("- (closed)") : std::to_string(r.past_rim))
      << " | " << t << " |\n";
  }
  return s.str();
}

std::string
methodTable(const std::vector<CutRow>& rows)
{
  std::ostringstream s;
  s << "| scan | shape error against | method | cavities with new points | coverage | shape error: per-cavity "
       "median | mean | median | p95 | paper metric (mean) | density | normal jump at the rim (median) | new points | "
       "time |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CutRow& r : rows) {
    if (!r.ok)
      continue;
    for (const MethodRow& m : r.methods) {
      s << "| " << r.scan << " | " << r.shape_reference << " | " << m.method << " | " << m.cavities_with_points << " / "
        << m.cavities << " | " << percent(m.coverage) << " | " << fixed(m.shape_cavity_median, "%.3f") << " | "
        << fixed(m.shape.mean, "%.3f") << " | " << fixed(m.shape.median, "%.3f") << " | " << fixed(m.shape.p95, "%.3f")
        << " | " << fixed(m.paper_mean, "%.3f") << " | " << fixed(m.density, "%.2f") << " | "
        << fixed(m.jump_median, "%.1f\u00b0") << " | " << m.new_points << " | " << fixed(m.seconds, "%.1f s") << " |\n";
    }
  }
  return s.str();
}

std::string
meshTable(const std::vector<MeshRow>& rows)
{
  std::ostringstream s;
  s << "| scan | faces | loops | holes filled | hole coverage (largest holes) | points added | on faces (sampling "
       "gaps) | false-fill points | past open rims | fill time |\n"
       "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MeshRow& r : rows) {
    if (!r.ok) {
      s << "| " << r.scan << " | " << r.faces << " | | | | | | | | skipped: " << r.note << " |\n";
      continue;
    }
    const crass::MeshAssessment& m = r.m;
    std::string loops = std::to_string(m.loops.size());
    bool outer = false;
    for (const auto& l : m.loops)
      outer = outer || l.kind == "outer rim";
    loops += outer ? " (outer rim + " + std::to_string(m.holes) + " holes)" : " holes";
    std::string cover;
    std::size_t shown = 0;
    for (const auto& l : m.loops)
      if (l.kind == "hole" && shown < 6) {
        char c[24];
        std::snprintf(c, sizeof c, "%s%.0f", shown ? ", " : "", 100.0 * l.coverage);
        cover += c;
        ++shown;
      }
    cover += shown ? " %" : "-";
    if (m.holes > shown)
      cover += " (+" + std::to_string(m.holes - shown) + " smaller)";
    char added[64], t[32];
    std::snprintf(added, sizeof added, "%zu (%.2f %%)", m.new_points, 100.0 * m.added_share);
    std::snprintf(t, sizeof t, "%.1f s", r.fill_seconds);
    s << "| " << r.scan << " | " << r.faces << " | " << loops << " | " << m.holes_filled << " / " << m.holes << " | "
      << cover << " | " << added << " | " << m.on_faces << " | " << m.false_fill << " | " << m.past_rim << " | " << t
      << " |\n";
  }
  return s.str();
}

std::string
machine()
{
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  utsname u{};
  uname(&u);
  return cpu + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores online, " + u.sysname + " " + u.release;
}

const char* kDefinitions = R"(## Definitions

- **Analytic scans**: `sphere`, the paper's test sphere (R 100, 500,000 points, Fibonacci
  lattice, as `crass synth sphere`), and `cylinder`, the side of a cylinder (R 50,
  length 200, 300,000 points, as `crass synth cylinder`); random cavities as below plus
  two of radius 30 AMD at named places, kept 4 AMD from the cylinder's open ends.
- **Cavities cut**: seeded cavities of `crass cut`'s library code (`randomArtificialCavities`,
  shapes cycling disc, ellipse, blob; mean radius 3 AMD to min(30 AMD, 6 % of the scan's
  bounding-box diagonal); outlines at least 12 AMD apart), plus cavities of radius 8 AMD
  (or the upper bound if smaller) at named places: the body's landmarks (navel, abdomen, chest, back, side, hip,
  neck), and on the real scans the points of strongest fold (largest angle between a
  point's normal and its neighbours' within 6 AMD, over 3000 seeded points; of the 12
  strongest, strongest first, each that keeps the gap: the row says how many were placed,
  the cut column how many of them were cut). On a
  scan sampled densely on its faces (`--dense`: the SMPL-X body at 200,000 points,
  Poisson-disk on the triangles, the vertex normals interpolated), 30 random cavities
  and 5 in its most concave places (how far out along the normal the centroid of the
  neighbours within 16 AMD on the same side lies: the armpits, the crotch, the back
  of the knees, where a scanner's view is occluded). Cavities
  that would overlap, that come within 4 AMD of an open rim of the scan's mesh, that
  remove fewer than 12 points, or that are cut across a part thinner than 2 AMD (more
  than a quarter of their removed points have a kept point within 2 AMD facing away
  and more than 0.5 AMD behind them: one side of a hand of the 10,000-point SMPL-X
  body, whose other side stands where a fill would go, so no hole shows at that
  spacing) are dropped. The cut follows the sheet over links of
  2.5 AMD (irregular sampling breaks a 1.5 AMD neighbour graph), or of 1.25 times the
  median distance to the 8th nearest neighbour where that is longer (scan lines 2.5
  AMD apart: a shorter link cuts one stretch of one line, a gap no scanner leaves). Seeds are fixed: the same binary gives the
  same table (times aside).
- **Fill**: `crass::runStages` with the built-in default configuration, exactly what
  `crass fill CUT -o OUT` runs (normals estimated when the cut file has none: the
  scans without normals are cut with estimated normals, then written without them).
- **Loops (closed)**: every cavity the fill reported, and how many it called closed.
- **Found as one closed loop**: a reported loop *lies on* a cut cavity's rim when at
  least half of its boundary points have their nearest removed original within 3 AMD
  and in that cavity. A cut cavity is found when exactly one loop lies on its rim,
  that loop is closed, and it comes within 3 AMD of at least 70 % of the cavity's rim
  points (the kept points within 2 AMD of its removed originals).
- **Filled**: cut cavities with a loop on their rim that the fill filled.
- **False fills** and **gap fills**: filled loops that lie on no cut cavity's rim. A
  gap fill is one whose new points (all but 10 %) lie on the true surface: on a scan
  with faces, inside one of the complete scan's own holes (`crass assess --mesh`: the
  bunny's base) or within 1 AMD of one of its faces (a gap of the vertex sampling, a
  decimated mesh's large triangle); elsewhere not off-surface (as defined below: the
  analytic surface, else the PCA plane of the nearest removed originals, or of the
  complete scan for spill) and not past an open rim (a random sampling's own gaps, 3-4
  AMD wide). The issues allow both; every other filled loop on no cut rim, and one
  that added no point, is a false fill.
- **Coverage**: removed originals with a new point within 1 AMD (`crass assess`).
- **Oracle** (`oracle (fresh samples)`, and the cut table's oracle's coverage): the same
  cavities cut out of fresh samples of the true surface, sampled as the scan was, whose
  removed points are then the fill: the synthetic bodies drawn again with seed 2, the
  sphere and the cylinder turned about their axes, the scans with faces sampled on their
  triangles near the cavities (a Poisson-disk sampling by dart throwing at the spacing
  that gives the scan's AMD; the BPS scan has no faces and no oracle). Its coverage,
  density and paper metric are the floor a fill's are read against: a random sampling
  leaves a third of its own points without a neighbour within 1 AMD.
- **Spill**: share of new points farther than 2 AMD from every removed original.
- **Off-surface**: share of new points farther than 1 AMD from the true surface, here
  the PCA plane of the 10 nearest removed originals (of the complete scan for spill),
  on the scans with a mesh too (the shape error below uses the mesh), the analytic
  surface on the sphere and the cylinder.
- **Shape error** (issue 10; `crass assess`, key `shape_error`): each new point's distance to
  the true surface, in AMD: on the sphere and the cylinder the analytic surface, exact
  (|‖p − c‖ − R|, and the same of the distance to the axis); on the scans with faces the
  complete scan's mesh (distance to the nearest triangle incident to its 8 nearest
  vertices); elsewhere the PCA plane of the 10 nearest removed originals (for spill, of
  the complete scan). Per-cavity median: the median over the cut cavities with new
  points of each one's mean; mean, median and p95 (95th percentile): over all new
  points, spill included. Low coverage flatters them (a fill near the rim only scores
  well): read them with the coverage.
- **Paper metric**: the mean of the paper's relative error (Sec. 4.1) over the new
  points: the original found in the point's tangent frame with the sqrt(5) xy privilege
  (`paper_error`). It has a sampling floor of about 0.3-0.4 AMD (docs/accuracy.md).
- **Density** (`sampling_density`): new points within 2 AMD of a removed original per
  removed original with a new point within 1 AMD. The removed originals are the scan's
  own sampling of the hole and the covered ones the part the fill reached, so a fill at
  the scan's own sampling scores 1.0 whatever its coverage; a denser fill, or points
  piled up at the seam, more.
- **Normal jump at the rim** (`normal_jump`): the kept rim of a cavity is the cut points
  within 2 AMD of one of its removed originals; for each new point within 2 AMD of a
  rim point, the angle between its normal and the nearest rim point's (the cut file's
  normal, else the one the fill estimated, else a PCA normal), unoriented (0-90°); the
  median over all such points.
- **Screened Poisson baseline** (`Poisson dN`): PCL's `pcl::Poisson` (Kazhdan's
  reconstruction with screening; point weight 4, 1 sample per node, PCL's defaults;
  one thread: with two, its output depends on the thread count and it spends most of
  its time waiting at OpenMP barriers) on each cut cavity separately, from the kept
  points within the cavity's reach (its outline's largest distance from the centre) +
  10 AMD of its centre, with the normals the fill saw. Depth N (`--poisson-depths`) is
  meant as for a reconstruction of the whole scan: finest cells of 1.1 x the scan's
  largest bounding-box side / 2^N; each crop runs at the depth that gives cells no
  larger in its own cube (shown in brackets), so cropping saves time, not resolution
  (and since the octree adapts to the samples, a depth finer than the sampling changes
  little: compare d10 and d11 with `--poisson-depths 10,11`). The
  closed surface it returns is cut to the hole: the part within reach + 2 AMD of the
  cavity's axis and max(3 AMD, reach / 2) of its tangent plane (as `assess --mesh` finds
  a hole's points). Its triangles are sampled on a fine barycentric grid and thinned in
  triangle order so that no two samples, and no sample and kept point, lie closer than
  0.8 AMD (the kept points seed the thinning; at 0.8 AMD greedy thinning matches the
  density of a hexagonal lattice of step 1 AMD): a fill at about the scan's own
  sampling that meets the rim like a fill should, normals from the triangles. These points are
  assessed exactly as crass's (`--poisson-vertices`: the mesh's vertices instead,
  unthinned, farther than 0.8 AMD from every kept point). The baseline knows where the
  cut cavities are (crass must find them): its coverage is an upper bound of what
  a Poisson fill of detected holes would reach. Time: crops, reconstructions and
  sampling, against crass's whole fill of the scan.
- **Past open rims**: new points farther than 2 AMD from every point of the complete
  scan (cut + removed) whose offset to the nearest one lies more in the local PCA plane
  (10 nearest) than along its normal: the surface was extended sideways where nothing
  was scanned (a partial scan's rim). On a scan with faces only new points in none of
  the complete scan's own holes, farther than 2 AMD from its faces and beside the
  nearest face rather than over it count (as `crass assess --mesh` counts them), so
  fills of its real holes and of its sampling gaps, and bulges over a face, do not; a
  closed surface (the synthetic bodies, the sphere, a mesh without
  open edges such as Igea's or Nefertiti's) has no open rim, and the column says so.
- **Real holes** (`crass assess --mesh`): the uncut scan is filled and measured against
  its own faces or range grid (triangulated, edges up to 4 times the median grid step).
  Its boundary loops are holes, except the outer rim (the longest loop, when it holds
  half the open edges and spans a quarter of the bounding-box diagonal). A new point
  is in a hole when it projects inside the loop in the loop's PCA plane (1 AMD margin)
  within max(3 AMD, half the loop's diameter) of that plane. Hole coverage: interior
  samples (0.5 AMD grid in the plane) with such a point within 1 AMD. On faces: new
  points in no hole but within 1 AMD of a triangle (they fill a gap of the vertex
  sampling, such as a large triangle of a decimated mesh, on the surface). False-fill
  points: all the others; past open rims: those of them farther than 2 AMD from the
  faces and beside the nearest face (offset more along its plane than along its
  normal; none on a mesh without open edges).
)";

int
run(const Options& o)
{
  const std::string work = (fs::temp_directory_path() / ("crass-quality-" + std::to_string(getpid()))).string();
  fs::create_directories(work);
  const auto started = Clock::now();
  std::vector<CutRow> cut_rows;
  std::vector<MeshRow> mesh_rows;
  std::vector<std::string> notes;

  for (const BodyRow& b : bodyRows(o)) {
    if (!wanted(o, b.label))
      continue;
    std::fprintf(stderr, "crass-quality: %s (crass synth body %s)\n", b.label.c_str(), b.synth.c_str());
    const std::string body_path = work + "/" + b.label + ".ply";
    const std::string cmd = shellQuote(o.crass) + " synth body -o " + shellQuote(body_path) + " " + b.synth +
                            " --seed 1 --threads " + std::to_string(o.threads) + " --quiet";
    CutRow row;
    row.scan = b.label;
    row.how = "synth body " + b.synth;
    if (std::system(cmd.c_str()) != 0) {
      row.note = "`" + cmd + "` failed";
      cut_rows.push_back(row);
      continue;
    }
    Cloud body;
    pcl::copyPointCloud(*crass::loadCloud(body_path).cloud, body);
    fs::remove(body_path);
    // The oracle's fresh samples: the same body and sampling, another seed.
    TrueSurface truth;
    truth.closed = true;
    Cloud fresh;
    const std::string fresh_cmd = shellQuote(o.crass) + " synth body -o " + shellQuote(body_path) + " " + b.synth +
                                  " --seed 2 --threads " + std::to_string(o.threads) + " --quiet";
    if (std::system(fresh_cmd.c_str()) == 0) {
      pcl::copyPointCloud(*crass::loadCloud(body_path).cloud, fresh);
      fs::remove(body_path);
      truth.fresh = &fresh;
    }
    const double amd = estimateAmdOf(body);
    std::vector<ArtificialCavity> cavities = randomCavities(body, amd, b.cavities, 30.0 * amd, 7);
    std::vector<Eigen::Vector3d> places;
    for (const auto& [name, p] : crass::BodySurface().landmarks())
      places.push_back(p);
    if (!o.smoke)
      addPlacedCavities(body, places, 8.0 * amd, 12.0 * amd, 11, cavities);
    const std::string how = "synth body " + b.synth + (b.strip_normals ? ", normals removed" : "") + "; " +
                            std::to_string(b.cavities) + " random" + (o.smoke ? "" : " + landmarks");
    row = runCut(b.label, how, body, amd, !b.strip_normals, cavities, work, o, truth);
    cut_rows.push_back(row);
  }

  if (!o.smoke && o.analytic)
    for (const AnalyticRow& r : analyticRows(o)) {
      if (!wanted(o, r.label))
        continue;
      std::fprintf(stderr, "crass-quality: %s\n", r.label.c_str());
      const double amd = estimateAmdOf(r.cloud);
      std::vector<ArtificialCavity> cavities = randomCavities(r.cloud, amd, o.scan_cavities, 30.0 * amd, 7);
      addPlacedCavities(r.cloud, r.places, 30.0 * amd, 12.0 * amd, 19, cavities);
      crass::quality::keepAwayFrom(r.rim, amd, cavities);
      TrueSurface truth;
      truth.analytic = crass::parseAnalyticSurface(r.surface);
      truth.fresh = &r.fresh;
      truth.closed = r.rim.empty();
      cut_rows.push_back(runCut(r.label, r.how, r.cloud, amd, true, cavities, work, o, truth));
    }

  if (!o.smoke) {
    const std::string dir = sharedDataDir(o.data_dir);
    std::vector<fs::path> files;
    if (fs::is_directory(dir))
      for (const auto& e : fs::directory_iterator(dir)) {
        const std::string ext = e.path().extension().string();
        if (ext == ".ply" || ext == ".obj" || ext == ".pcd" || ext == ".xyz")
          files.push_back(e.path());
      }
    std::sort(files.begin(), files.end());
    if (files.empty())
      notes.push_back("No real scans: " + dir +
                      " is missing or empty (set CRASS_SHARED_DATA or --data); their "
                      "rows are skipped.");
    for (const fs::path& f : files) {
      const std::string name = f.stem().string();
      if (!wanted(o, name))
        continue;
      std::fprintf(stderr, "crass-quality: %s\n", name.c_str());
      try {
        bool had_normals = false;
        const Cloud scan = scanWithNormals(f.string(), had_normals, o);
        const double amd = estimateAmdOf(scan);
        PlacedCuts cuts = placeCuts(scan, amd, o.scan_cavities, foldPlaces(scan, amd, 3, 13), 17);
        ScanMesh mesh;
        if (f.extension() == ".ply" || f.extension() == ".obj")
          mesh = loadScanMesh(f.string());
        crass::quality::keepAwayFrom(meshRim(mesh), amd, cuts.cavities);
        const std::string how = "placed " + std::to_string(cuts.random) + " random + " + std::to_string(cuts.placed) +
                                " at folds" + (had_normals ? "" : ", normals estimated");
        // Scans with faces: the shape error against the faces themselves.
        Cloud fresh;
        const TrueSurface truth = facesOf(mesh, cuts.cavities, amd, false, fresh);
        cut_rows.push_back(runCut(name, how, scan, amd, had_normals, cuts.cavities, work, o, truth));
        if (!mesh.triangles.empty())
          mesh_rows.push_back(runMesh(name, f.string(), mesh, o));
        const bool dense = std::find(o.dense.begin(), o.dense.end(), name) != o.dense.end();
        if (dense && !mesh.triangles.empty() && o.body_points > 0) {
          std::fprintf(stderr, "crass-quality: %s, sampled densely\n", name.c_str());
          cut_rows.push_back(runDense(name, mesh, work, o));
        }
      }
      catch (const std::exception& e) {
        CutRow row;
        row.scan = name;
        row.note = e.what();
        cut_rows.push_back(row);
      }
    }
  }
  if (!o.keep)
    fs::remove_all(work);

  const double total = since(started);
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::ostringstream md;
  md << "# Quality benchmark (issues 9 and 10)\n\n"
     << "Generated by `" << o.command << "` on " << date << ", " << machine() << "; " << o.threads << " threads, total "
     << std::lround(total) << " s. Every fill uses `crass fill`'s built-in defaults, no "
     << "tuning. Regenerate with `cmake --build build --target crass-quality crass && ./build/tools/crass-quality`.\n\n"
     << "## Cut cavities\n\n"
     << cutTable(cut_rows) << "\n"
     << "## Shape error, density and rim: crass against Screened Poisson on the same cuts\n\n"
     << "Each scan's cuts of the table above, filled by crass's defaults and by the Screened Poisson baseline "
     << "(definitions below), every fill assessed the same way.\n\n"
     << methodTable(cut_rows) << "\n";
  if (!o.pictures.empty()) {
    md << "## The hardest cavities\n\n"
       << "Per scan, the cut cavity crass filled with the largest mean shape error, seen along its normal "
       << "(`--pictures`): the scan shaded by its normals, the cut-away truth (green), the patch points "
       << "(where the patch lies over the truth it hides it). The generated scans only: a picture of a "
       << "third-party scan would be a copy of its data.\n\n";
    const fs::path from = fs::absolute(o.output).parent_path();
    for (const CutRow& r : cut_rows) {
      if (!r.ok)
        continue;
      md << "- **" << r.scan << "**: " << r.picture_caption << "\n";
      if (!r.picture.empty())
        md << "\n  ![" << r.scan << "](" << fs::relative(fs::absolute(o.pictures) / r.picture, from).generic_string()
           << ")\n";
    }
    md << "\n";
  }
  if (!mesh_rows.empty())
    md << "## Real holes, against the scan's own mesh (`crass assess --mesh`)\n\n"
       << "Each scan uncut, filled with the defaults.\n\n"
       << meshTable(mesh_rows) << "\n";
  for (const std::string& n : notes)
    md << n << "\n\n";
  md << kDefinitions;
  const std::string text = md.str();
  std::fputs(text.c_str(), stdout);
  crass::writeFileAtomically(o.output, [&](std::ostream& out) { out << text; });
  std::fprintf(stderr, "crass-quality: wrote %s in %.0f s\n", o.output.c_str(), total);
  return 0;
}

} // namespace

int
main(int argc, char** argv)
{
  Options o;
  std::string command = "crass-quality";
  const auto need = [&](int& i) -> std::string {
    if (i + 1 >= argc) {
      std::fprintf(stderr, "crass-quality: %s needs a value\n", argv[i]);
      std::exit(2);
    }
    return argv[++i];
  };
  const auto count = [&](int& i) -> std::size_t {
    const std::string flag = argv[i];
    const std::string v = need(i);
    char* end = nullptr;
    const unsigned long long n = std::strtoull(v.c_str(), &end, 10);
    if (v.empty() || v[0] == '-' || *end != '\0') {
      std::fprintf(stderr, "crass-quality: %s needs a whole number, got '%s'\n", flag.c_str(), v.c_str());
      std::exit(2);
    }
    return static_cast<std::size_t>(n);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::printf("usage: crass-quality [-o docs/quality.md] [--data DIR] [--crass PATH] [--points N]\n"
                  "                     [--big-points N] [--cavities K] [--big-cavities K]\n"
                  "                     [--scan-cavities K] [--dense NAME[,NAME...]|none]\n"
                  "                     [--threads T] [--smoke] [--keep]\n"
                  "                     [--details] [--poisson-depths D[,D...]|none]\n"
                  "                     [--poisson-vertices] [--no-analytic]\n"
                  "                     [--set KEY=VALUE]... [--only NAME[,NAME...]]\n"
                  "                     [--pictures DIR [--viewer PATH]]\n\n"
                  "The quality benchmark of issue 9: cuts seeded cavities out of synthetic bodies\n"
                  "(crass synth body, N = 200000 points, one row of 1000000; --big-points 0 drops it)\n"
                  "and every scan of DIR (default ../shared/data or $CRASS_SHARED_DATA), fills them\n"
                  "with crass fill's built-in defaults, assesses, and writes one row per scan to\n"
                  "-o (default docs/quality.md) and stdout; scans with faces or a range grid also\n"
                  "get a real-holes row. --dense: the scans with faces also sampled on their faces at\n"
                  "N points, as a body scanner would (default smplx_neutral_body; none: no such row).\n"
                  "--smoke: one small body only (for the test suite).\n"
                  "--keep: keep the cut files (and the removed points, NAME_truth.ply); --details: every cut cavity's "
                  "row on stderr,\nand which reported loops lie on its rim (and how much of it one loop follows).\n"
                  "Every cut is also filled by Screened Poisson (PCL's pcl::Poisson on crops around\n"
                  "each cavity) at each of --poisson-depths (default 10; none: no baseline), sampled\n"
                  "at the scan's spacing (--poisson-vertices: the mesh's own vertices), and assessed\n"
                  "the same way. An analytic sphere and cylinder (shape error against the exact\n"
                  "surface) come before the real scans; --no-analytic drops them.\n"
                  "--set KEY=VALUE: override the default configuration as crass fill --set does\n"
                  "(repeatable); --only: the rows whose name contains one of the given parts.\n"
                  "--pictures DIR: draw each generated scan's hardest filled cavity into DIR with crass-view\n"
                  "(--viewer, default the build's viewer/crass-view; xvfb-run without a display).\n");
      return 0;
    }
    if (a == "-o")
      o.output = need(i);
    else if (a == "--data")
      o.data_dir = need(i);
    else if (a == "--crass")
      o.crass = need(i);
    else if (a == "--points")
      o.body_points = count(i);
    else if (a == "--big-points")
      o.big_points = count(i);
    else if (a == "--cavities")
      o.body_cavities = count(i);
    else if (a == "--big-cavities")
      o.big_cavities = count(i);
    else if (a == "--scan-cavities")
      o.scan_cavities = count(i);
    else if (a == "--dense") {
      const std::string v = need(i);
      o.dense.clear();
      std::stringstream in(v);
      for (std::string part; v != "none" && std::getline(in, part, ',');)
        if (!part.empty())
          o.dense.push_back(part);
    }
    else if (a == "--threads")
      o.threads = static_cast<unsigned>(count(i));
    else if (a == "--smoke")
      o.smoke = true;
    else if (a == "--keep")
      o.keep = true;
    else if (a == "--details")
      o.details = true;
    else if (a == "--poisson-vertices")
      o.poisson_vertices = true;
    else if (a == "--no-analytic")
      o.analytic = false;
    else if (a == "--set")
      o.sets.push_back(need(i));
    else if (a == "--pictures")
      o.pictures = need(i);
    else if (a == "--viewer")
      o.viewer = need(i);
    else if (a == "--only") {
      std::stringstream in(need(i));
      for (std::string part; std::getline(in, part, ',');)
        if (!part.empty())
          o.only.push_back(part);
    }
    else if (a == "--poisson-depths") {
      const std::string v = need(i);
      o.poisson_depths.clear();
      std::stringstream in(v);
      for (std::string item; v != "none" && std::getline(in, item, ',');) {
        char* end = nullptr;
        const long d = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || d < 4 || d > 14) {
          std::fprintf(stderr, "crass-quality: --poisson-depths needs depths 4 to 14 like 10,11 or none, got '%s'\n",
                       v.c_str());
          return 2;
        }
        o.poisson_depths.push_back(int(d));
      }
    }
    else {
      std::fprintf(stderr, "crass-quality: unknown argument '%s' (see --help)\n", a.c_str());
      return 2;
    }
    command += " " + a;
    if (a != "--smoke" && a != "--keep" && a != "--details" && a != "--poisson-vertices" && a != "--no-analytic")
      command += std::string(" ") + argv[i];
  }
  o.command = command;
  if (o.viewer.empty())
    o.viewer = (fs::path(o.crass).parent_path().parent_path() / "viewer" / "crass-view").string();
  try {
    defaultConfig(o.sets); // a bad --set fails here, before any work
    if (!o.pictures.empty()) {
      fs::create_directories(o.pictures);
      if (!fs::exists(o.viewer))
        throw std::runtime_error("--pictures: no viewer at " + o.viewer + " (build crass-view or give --viewer)");
    }
    return run(o);
  }
  catch (const std::exception& e) {
    std::fprintf(stderr, "crass-quality: %s\n", e.what());
    return 1;
  }
}
