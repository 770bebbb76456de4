// crass-quality: the quality benchmark of issue 9. On every scan of the shared data
// folder and on synthetic bodies in several samplings, cuts seeded cavities, fills
// them with `crass fill`'s built-in defaults (the same runner), assesses the fill and
// writes one row per scan to a Markdown file; real holes (mesh boundary loops, range
// grids) are measured against the scan's own mesh. A benchmark, not a test: nothing
// here asserts a quality.

#include "crass_quality_match.h"

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/assessment.h>
#include <crass/assess/assessment_mesh.h>
#include <crass/assess/synthetic_body.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/io/atomic_file.h>
#include <crass/io/cloud_io.h>
#include <crass/io/mesh_io.h>
#include <crass/pipeline/config.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/runner.h>

#include <pcl/common/io.h>
#include <pcl/common/point_tests.h>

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
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using crass::ArtificialCavity;
using Cloud = pcl::PointCloud<pcl::PointNormal>;

namespace {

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
  unsigned threads = 2;
  bool smoke = false;
  bool keep = false;
  /// Print every cut cavity's row (coverage, spill, off-surface) to stderr.
  bool details = false;
  std::string command;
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
  std::size_t new_points = 0, past_rim = 0;
  double fill_seconds = 0.0;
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

std::string
shellQuote(const std::string& s)
{
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

double
since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Cloud
toPointNormal(const crass::PipelineCloud& cloud)
{
  Cloud out;
  out.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    out[i].getVector3fMap() = cloud[i].getVector3fMap();
    out[i].getNormalVector3fMap() = cloud[i].getNormalVector3fMap();
  }
  return out;
}

crass::PipelineCloud
toPipeline(const Cloud& cloud, bool normals)
{
  crass::PipelineCloud out;
  out.resize(cloud.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    out[i].getVector3fMap() = cloud[i].getVector3fMap();
    if (normals)
      out[i].getNormalVector3fMap() = cloud[i].getNormalVector3fMap();
    else
      out[i].normal_x = out[i].normal_y = out[i].normal_z = nan;
    out[i].r = out[i].g = out[i].b = out[i].a = 255;
  }
  return out;
}

/// The built-in default configuration, as `crass fill` uses it without -c.
crass::PipelineConfig
defaultConfig()
{
  return crass::parseConfig(crass::defaultConfigText(), "built-in default");
}

/// The scan with normals: the file's, or estimated by the default configuration's
/// normals stage (as `crass fill` does), non-finite points dropped.
Cloud
scanWithNormals(const std::string& path, bool& had_normals, unsigned threads)
{
  crass::PipelineConfig config = defaultConfig();
  std::vector<crass::StageConfig> normals;
  for (const crass::StageConfig& s : config.stages)
    if (s.stage() == "normals")
      normals.push_back(s);
  if (normals.empty())
    throw std::runtime_error("the default configuration has no normals stage");
  config.stages = normals;
  crass::RunOptions options;
  options.threads = threads;
  crass::LoadInfo info;
  const crass::RunState state = crass::runStages(config, path, options, info);
  had_normals = info.file_normals;
  return toPointNormal(*state.cloud);
}

double
diagonal(const Cloud& cloud)
{
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
  for (const auto& p : cloud) {
    low = low.cwiseMin(crass::positionOf(p));
    high = high.cwiseMax(crass::positionOf(p));
  }
  return (high - low).norm();
}

/// Adds cavities at `places` (in order) where they keep `gap` from every other.
void
addPlacedCavities(const Cloud& cloud,
                  const std::vector<Eigen::Vector3d>& places,
                  double radius,
                  double gap,
                  std::uint64_t seed,
                  std::vector<ArtificialCavity>& cavities)
{
  const crass::CavityShape shapes[] = {crass::CavityShape::Blob, crass::CavityShape::Disc,
                                       crass::CavityShape::Ellipse};
  for (std::size_t k = 0; k < places.size(); ++k) {
    const crass::CavityShape shape = shapes[k % 3];
    ArtificialCavity c = crass::cavityAt(cloud, places[k], shape, radius, 0.7 * radius, seed + k);
    bool room = true;
    for (const ArtificialCavity& o : cavities)
      room = room && (o.centre - c.centre).norm() >= o.reach() + c.reach() + gap;
    if (!room)
      continue;
    c.id = cavities.empty() ? 0 : cavities.back().id + 1;
    cavities.push_back(c);
  }
}

/// Points where the surface folds most: over a seeded sample, the largest angle
/// between a point's normal and its neighbours' within 6 AMD, best first.
std::vector<Eigen::Vector3d>
foldPlaces(const Cloud& cloud, double amd, std::size_t count, std::uint64_t seed)
{
  const auto shared = cloud.makeShared();
  const pcl::Indices all = crass::finiteIndices(cloud);
  const auto search = crass::makeSearch<pcl::PointNormal>(shared, all);
  std::mt19937_64 random(seed);
  std::vector<std::pair<double, std::size_t>> scored;
  pcl::Indices nn;
  std::vector<float> d2;
  for (std::size_t s = 0; s < 3000 && !all.empty(); ++s) {
    const std::size_t i = std::size_t(all[random() % all.size()]);
    if (!crass::hasUsableNormal(cloud[i]))
      continue;
    search->radiusSearch(cloud[i], 6.0 * amd, nn, d2);
    double worst = 1.0;
    for (pcl::index_t j : nn)
      if (crass::hasUsableNormal(cloud[std::size_t(j)]))
        worst = std::min(worst, double(crass::normalOf(cloud[i]).dot(crass::normalOf(cloud[std::size_t(j)]))));
    scored.emplace_back(worst, i);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<Eigen::Vector3d> out;
  for (const auto& [score, i] : scored) {
    if (out.size() == 4 * count)
      break;
    out.push_back(crass::positionOf(cloud[i]));
  }
  return out;
}

/// Drops cavities that reach within 4 AMD of an open rim of the scan (those rims are
/// not "surrounded by the scan"), and renumbers.
void
keepAwayFrom(const std::vector<Eigen::Vector3d>& rim, double amd, std::vector<ArtificialCavity>& cavities)
{
  std::vector<ArtificialCavity> kept;
  for (const ArtificialCavity& c : cavities) {
    bool clear = true;
    for (const Eigen::Vector3d& p : rim)
      clear = clear && (p - c.centre).norm() > c.reach() + 4.0 * amd;
    if (clear)
      kept.push_back(c);
  }
  for (std::size_t k = 0; k < kept.size(); ++k)
    kept[k].id = static_cast<int>(k);
  cavities = kept;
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

/// Cuts, fills with the defaults, assesses and matches one scan.
CutRow
runCut(const std::string& name,
       const std::string& how,
       const Cloud& complete,
       double amd,
       bool write_normals,
       std::vector<ArtificialCavity> cavities,
       const std::string& work,
       const Options& options)
{
  CutRow row;
  row.scan = name;
  row.how = how;
  row.points = complete.size();
  // Links of 2.5 AMD: on irregular sampling the first ring of neighbours lies near
  // 1.8 AMD, and the default 1.5 AMD graph falls apart there.
  crass::CavityCutParameters cut_parameters;
  cut_parameters.link_distance = 2.5 * amd;
  // Cavities that removed (almost) nothing are no holes: cut again without them.
  crass::ArtificialCut cut = crass::cutArtificialCavities(complete, cavities, cut_parameters);
  std::vector<ArtificialCavity> real;
  for (const ArtificialCavity& c : cut.cavities)
    if (c.points >= 12)
      real.push_back(c);
  if (real.size() != cut.cavities.size())
    cut = crass::cutArtificialCavities(complete, real, cut_parameters);
  const std::string cut_path = work + "/" + name + "_cut.ply";
  crass::SaveOptions save;
  save.normals = write_normals;
  crass::saveCloud(cut_path, toPipeline(cut.kept, write_normals), save);

  crass::RunOptions run;
  run.threads = options.threads;
  crass::LoadInfo info;
  const auto t0 = Clock::now();
  const crass::RunState state = crass::runStages(defaultConfig(), cut_path, run, info);
  row.fill_seconds = since(t0);
  row.amd = state.amd;
  const Cloud filled = toPointNormal(*state.cloud);

  crass::AssessmentInput in;
  in.cut = &cut.kept;
  in.filled = &filled;
  in.filled_labels = &state.labels;
  in.truth = &cut.removed;
  in.truth_cavity = &cut.removed_cavity;
  in.cavities = &cut.cavities;
  crass::AssessmentParameters p;
  p.amd = state.amd;
  p.threads = options.threads;
  const crass::Assessment a = crass::assessFill(in, p);
  row.coverage = a.overall.coverage;
  row.spill = a.overall.spill_share;
  row.off_surface = a.overall.off_surface_share;
  row.past_rim = a.overall.past_rim;
  row.new_points = a.points.size();
  if (options.details)
    for (const crass::CavityAssessment& c : a.cavities)
      std::fprintf(stderr, "%s cavity %d %s at (%.4g, %.4g, %.4g): removed %zu new %zu cover %.1f %% spill %.1f %% off %.1f %%\n",
                   name.c_str(), c.id, c.shape.c_str(), c.frame.origin.x(), c.frame.origin.y(), c.frame.origin.z(),
                   c.removed, c.new_points, 100.0 * c.coverage, 100.0 * c.spill_share, 100.0 * c.off_surface_share);

  std::vector<int> ids;
  for (const ArtificialCavity& c : cut.cavities)
    ids.push_back(c.id);
  const Cloud scan = state.maps_cloud ? toPointNormal(*state.maps_cloud) : cut.kept;
  row.match = crass::quality::matchLoops(cut.kept, cut.removed, cut.removed_cavity, ids, scan, state.cavity_sets,
                                         state.cavities, state.amd);
  row.ok = true;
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
  const crass::RunState state = crass::runStages(defaultConfig(), path, run, info);
  row.fill_seconds = since(t0);
  const Cloud filled = toPointNormal(*state.cloud);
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
      rows.push_back({std::string("body-") + s, "--points " + n + " --sampling " + s, o.body_points,
                      o.body_cavities, false});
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

double
estimateAmdOf(const Cloud& cloud)
{
  const auto shared = cloud.makeShared();
  const pcl::Indices all = crass::finiteIndices(cloud);
  return crass::estimateAmd(cloud, all, *crass::makeSearch<pcl::PointNormal>(shared, all));
}

std::string
percent(double v)
{
  char t[32];
  std::snprintf(t, sizeof t, "%.1f %%", 100.0 * v);
  return t;
}

std::string
cutTable(const std::vector<CutRow>& rows)
{
  std::ostringstream s;
  s << "| scan | cavities (how) | points | AMD | loops (closed) | cut | found as one closed loop | filled | false "
       "fills | coverage | spill | off-surface | past open rims | fill time |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  char amd[32], t[32];
  for (const CutRow& r : rows) {
    if (!r.ok) {
      s << "| " << r.scan << " | " << r.how << " | | | | | | | | | | | | skipped: " << r.note << " |\n";
      continue;
    }
    std::snprintf(amd, sizeof amd, "%.3g", r.amd);
    std::snprintf(t, sizeof t, "%.1f s", r.fill_seconds);
    s << "| " << r.scan << " | " << r.how << " | " << r.points << " | " << amd << " | " << r.match.loops << " ("
      << r.match.closed << ") | " << r.match.cut << " | " << r.match.found_count << " | " << r.match.filled_count
      << " | " << r.match.false_fills << " | " << percent(r.coverage) << " | " << percent(r.spill) << " | "
      << percent(r.off_surface) << " | " << r.past_rim << " | " << t << " |\n";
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
  return cpu + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores online, " + u.sysname + " " +
         u.release;
}

const char* kDefinitions = R"(## Definitions

- **Cavities cut**: seeded cavities of `crass cut`'s library code (`randomArtificialCavities`,
  shapes cycling disc, ellipse, blob; mean radius 3 AMD to min(30 AMD, 6 % of the scan's
  bounding-box diagonal); outlines at least 12 AMD apart), plus cavities of radius 8 AMD
  (or the upper bound if smaller) at named places: the body's landmarks (navel, abdomen, chest, back, side, hip,
  neck), and on the real scans the 3 points of strongest fold (largest angle between a
  point's normal and its neighbours' within 6 AMD, over 3000 seeded points). Cavities
  that would overlap, that come within 4 AMD of an open rim of the scan's mesh, or that
  remove fewer than 12 points are dropped. The cut follows the sheet over links of
  2.5 AMD (irregular sampling breaks a 1.5 AMD neighbour graph). Seeds are fixed: the same binary gives the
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
- **False fills**: filled loops that lie on no cut cavity's rim.
- **Coverage**: removed originals with a new point within 1 AMD (`crass assess`).
- **Spill**: share of new points farther than 2 AMD from every removed original.
- **Off-surface**: share of new points farther than 1 AMD from the true surface, here
  the PCA plane of the 10 nearest removed originals (of the complete scan for spill).
- **Past open rims**: new points farther than 2 AMD from every point of the complete
  scan (cut + removed) whose offset to the nearest one lies more in the local PCA plane
  (10 nearest) than along its normal: the surface was extended sideways where nothing
  was scanned (a partial scan's rim; on scans with real holes, a fill of those holes
  counts here too).
- **Real holes** (`crass assess --mesh`): the uncut scan is filled and measured against
  its own faces or range grid (triangulated, edges up to 4 times the median grid step).
  Its boundary loops are holes, except the outer rim (the longest loop, when it holds
  half the open edges and spans a quarter of the bounding-box diagonal). A new point
  is in a hole when it projects inside the loop in the loop's PCA plane (1 AMD margin)
  within max(3 AMD, half the loop's diameter) of that plane. Hole coverage: interior
  samples (0.5 AMD grid in the plane) with such a point within 1 AMD. On faces: new
  points in no hole but within 1 AMD of a triangle (they fill a gap of the vertex
  sampling, such as a large triangle of a decimated mesh, on the surface). False-fill
  points: all the others; past open rims: those of them outside the footprint as
  above, against the mesh's vertices.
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
    const double amd = estimateAmdOf(body);
    std::vector<ArtificialCavity> cavities = randomCavities(body, amd, b.cavities, 30.0 * amd, 7);
    std::vector<Eigen::Vector3d> places;
    for (const auto& [name, p] : crass::BodySurface().landmarks())
      places.push_back(p);
    if (!o.smoke)
      addPlacedCavities(body, places, 8.0 * amd, 12.0 * amd, 11, cavities);
    const std::string how = "synth body " + b.synth + (b.strip_normals ? ", normals removed" : "") + "; " +
                            std::to_string(b.cavities) + " random" + (o.smoke ? "" : " + landmarks");
    row = runCut(b.label, how, body, amd, !b.strip_normals, cavities, work, o);
    cut_rows.push_back(row);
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
      notes.push_back("No real scans: " + dir + " is missing or empty (set CRASS_SHARED_DATA or --data); their "
                      "rows are skipped.");
    for (const fs::path& f : files) {
      const std::string name = f.stem().string();
      std::fprintf(stderr, "crass-quality: %s\n", name.c_str());
      try {
        bool had_normals = false;
        const Cloud scan = scanWithNormals(f.string(), had_normals, o.threads);
        const double amd = estimateAmdOf(scan);
        const double upper = std::min(30.0 * amd, 0.06 * diagonal(scan));
        std::vector<ArtificialCavity> cavities = randomCavities(scan, amd, o.scan_cavities, upper, 7);
        addPlacedCavities(scan, foldPlaces(scan, amd, 3, 13), std::min(8.0 * amd, upper), 12.0 * amd, 17,
                          cavities);
        ScanMesh mesh;
        if (f.extension() == ".ply" || f.extension() == ".obj")
          mesh = loadScanMesh(f.string());
        keepAwayFrom(meshRim(mesh), amd, cavities);
        const std::string how = std::to_string(o.scan_cavities) + " random + 3 at folds" +
                                (had_normals ? "" : ", normals estimated");
        cut_rows.push_back(runCut(name, how, scan, amd, had_normals, cavities, work, o));
        if (!mesh.triangles.empty())
          mesh_rows.push_back(runMesh(name, f.string(), mesh, o));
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
  md << "# Quality benchmark (issue 9)\n\n"
     << "Generated by `" << o.command << "` on " << date << ", " << machine() << "; " << o.threads
     << " threads, total " << std::lround(total) << " s. Every fill uses `crass fill`'s built-in defaults, no "
     << "tuning. Regenerate with `cmake --build build --target crass-quality crass && ./build/tools/crass-quality`.\n\n"
     << "## Cut cavities\n\n"
     << cutTable(cut_rows) << "\n";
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
                  "                     [--scan-cavities K] [--threads T] [--smoke] [--keep]\n"
                  "                     [--details]\n\n"
                  "The quality benchmark of issue 9: cuts seeded cavities out of synthetic bodies\n"
                  "(crass synth body, N = 200000 points, one row of 1000000; --big-points 0 drops it)\n"
                  "and every scan of DIR (default ../shared/data or $CRASS_SHARED_DATA), fills them\n"
                  "with crass fill's built-in defaults, assesses, and writes one row per scan to\n"
                  "-o (default docs/quality.md) and stdout; scans with faces or a range grid also\n"
                  "get a real-holes row. --smoke: one small body only (for the test suite).\n"
                  "--keep: keep the cut files; --details: every cut cavity's row on stderr.\n");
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
    else if (a == "--threads")
      o.threads = static_cast<unsigned>(count(i));
    else if (a == "--smoke")
      o.smoke = true;
    else if (a == "--keep")
      o.keep = true;
    else if (a == "--details")
      o.details = true;
    else {
      std::fprintf(stderr, "crass-quality: unknown argument '%s' (see --help)\n", a.c_str());
      return 2;
    }
    command += " " + a;
    if (a != "--smoke" && a != "--keep" && a != "--details")
      command += std::string(" ") + argv[i];
  }
  o.command = command;
  try {
    return run(o);
  }
  catch (const std::exception& e) {
    std::fprintf(stderr, "crass-quality: %s\n", e.what());
    return 1;
  }
}
