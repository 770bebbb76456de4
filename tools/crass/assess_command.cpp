#include "assess_io.h"
#include "cli.h"
#include "commands.h"

#include <crass/assess/assessment.h>
#include <crass/assess/assessment_mesh.h>
#include <crass/io/atomic_file.h>
#include <crass/io/cloud_io.h>
#include <crass/io/mesh_io.h>

#if CRASS_HAVE_PLOTS
#include <crass/assess/assessment_plots.h>
#endif

#include <cstdio>
#include <stdexcept>

namespace crass::cli {

namespace {

void
writeReport(const Arguments& a, const Json& report, bool quiet)
{
  if (!a.has("--json"))
    return;
  const std::string text = report.dump() + "\n";
  writeFileAtomically(a.value("--json"), [&](std::ostream& out) { out << text; });
  if (!quiet)
    std::printf("report: %s\n", a.value("--json").c_str());
}

/// `crass assess --mesh SCAN --filled OUT`: real holes against the scan's own mesh.
int
assessMesh(const Arguments& a, double amd, unsigned threads)
{
  for (const char* other : {"--cut", "--truth", "--cavities", "--plots", "--analytic", "--surface"})
    if (a.has(other))
      throw UsageError(std::string("--mesh measures against the scan's mesh and takes no ") + other);
  const std::string mesh_path = a.value("--mesh");
  const ScanFaces mesh = loadScanFaces(mesh_path);
  const pcl::PointCloud<pcl::PointNormal>& vertices = mesh.vertices;
  const std::vector<MeshTriangle>& triangles = mesh.triangles;
  const std::string& faces = mesh.faces;
  if (triangles.empty())
    throw UsageError(mesh_path + " has no faces and no range grid: nothing to find holes in");
  const LoadedCloud filled_file = loadCloud(a.value("--filled"));
  const pcl::PointCloud<pcl::PointNormal> filled = convertCloud<pcl::PointNormal>(*filled_file.cloud);
  MeshAssessmentInput in;
  in.vertices = &vertices;
  in.triangles = &triangles;
  in.filled = &filled;
  in.filled_labels = filled_file.cavity.empty() ? nullptr : &filled_file.cavity;
  MeshAssessmentParameters p;
  p.amd = amd;
  p.threads = threads;
  MeshAssessment result;
  try {
    result = assessMeshFill(in, p);
  }
  catch (const std::invalid_argument& e) {
    throw UsageError(a.value("--filled") + ": " + e.what());
  }
  const bool quiet = a.has("--quiet") || a.has("-q");
  if (!quiet) {
    std::printf("%s: %zu triangles (%s), %zu boundary loops; AMD %.4g; %s: %zu new points (%s)\n\n", mesh_path.c_str(),
                result.triangles, faces.c_str(), result.loops.size(), result.amd, a.value("--filled").c_str(),
                result.new_points, result.new_points_from.c_str());
    std::fputs(formatMeshAssessmentTable(result).c_str(), stdout);
  }
  Json report = meshAssessmentJson(result);
  report.set("mesh", Json::string(mesh_path));
  report.set("faces", Json::string(faces));
  report.set("filled", Json::string(a.value("--filled")));
  writeReport(a, report, quiet);
  return kOk;
}

/// One line under the table: the shape error, density and rim figures of issue 10.
void
printShapeSummary(const Assessment& r)
{
  std::printf("shape error (AMD): per-cavity median %.3f over %zu cavities; overall mean %.3f, median %.3f, p95 "
              "%.3f\n",
              r.shape_error_cavity_median, r.shape_cavities, r.overall.shape_error.mean, r.overall.shape_error.median,
              r.overall.shape_error.p95);
  std::printf("sampling density %.3f (new points per covered removed original); normal jump at the rim %.1f deg "
              "median (%zu points near %zu kept rim points), per-cavity median %.1f deg\n",
              r.overall.sampling_density, r.overall.normal_jump.median, r.overall.normal_jump.count,
              r.overall.rim_points, r.normal_jump_cavity_median);
}

} // namespace

int
assessCommand(const std::vector<std::string>& args)
{
  const Arguments a(args,
                    {"--cut", "--truth", "--cavities", "--filled", "--json", "--plots", "--analytic", "--amd",
                     "--threads", "--mesh", "--surface"},
                    {"--quiet", "-q", "--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    std::printf("usage: crass assess --cut CUT --truth TRUTH.ply [--cavities CAVITIES.json] --filled OUT\n"
                "                    [--json REPORT.json] [--plots DIR] [--analytic SURFACE | --surface MESH]\n"
                "                    [--amd A] [--threads T] [--quiet]\n"
                "       crass assess --mesh SCAN --filled OUT [--json REPORT.json] [--amd A] [--threads T]\n\n"
                "Measures a fill of artificial cavities against the removed points (TRUTH: x y z\n"
                "nx ny nz and the int field cavity; without --cavities the cavities are its groups).\n"
                "OUT must start with CUT's points in order; its new points are those with cavity >= 0,\n"
                "or those beyond CUT's count when it has no labels. Lengths are in AMD of CUT.\n"
                "  paper_error  the paper's relative error (Sec. 4.1): the original nearest in the new\n"
                "               point's tangent frame with the sqrt(5) xy privilege, distance / AMD\n"
                "  shape_error  distance to the true surface: --analytic SURFACE, exact:\n"
                "                 sphere:R, sphere:R@x,y,z or sphere:x,y,z,R (centre default 0,0,0)\n"
                "                 cylinder:R, cylinder:R@x,y,z[,ax,ay,az] or cylinder:x,y,z,ax,ay,az,R\n"
                "                   (a point on the axis, default the origin; the axis, default z)\n"
                "                 plane:z=H or plane:nx,ny,nz,d\n"
                "               else --surface MESH, the complete scan's faces or range grid (distance\n"
                "               to the nearest triangle), else the PCA plane of the 10 nearest removed\n"
                "               originals. Mean, median, p95 over the new points; cavity_median: the\n"
                "               median over the cavities of each one's mean\n"
                "  coverage     removed originals with a new point within 1 AMD\n"
                "  density_ratio new points per removed original\n"
                "  sampling_density new points per covered removed original: 1 at the scan's own\n"
                "               sampling, whatever the coverage\n"
                "  normal_jump  degrees between the normal of each new point within 2 AMD of a kept\n"
                "               rim point (a CUT point within 2 AMD of a removed original) and that\n"
                "               rim point's normal (CUT's, else OUT's, else PCA), unoriented\n"
                "  spill        new points farther than 2 AMD from every removed original\n"
                "  off_surface  new points with a shape error above 1 AMD (bulges, dents, bridges)\n"
                "  past_rim     new points farther than 2 AMD from every point of CUT + TRUTH and\n"
                "               displaced along its local PCA plane more than along its normal:\n"
                "               beyond where anything was scanned (an open rim, a real hole)\n"
                "  originals_changed  points of CUT missing or moved in OUT\n"
                "Prints a table like the paper's Table 2; --json writes every measure (min, max,\n"
                "mean, median) overall and per cavity; --plots writes the error histograms and maps\n"
                "(PNG, VTK offscreen; without $DISPLAY a private Xvfb is started).\n\n"
                "--mesh SCAN measures a fill of SCAN's real holes (no ground truth) against its own\n"
                "faces (PLY face / tristrips, OBJ f) or range grid (PLY range_grid, triangulated with\n"
                "edges up to 4 times the median grid step). Its boundary loops (open edges) are holes,\n"
                "except the outer rim: the longest loop when it holds half the open edges and spans a\n"
                "quarter of the bounding box. Per loop: filled (a new point inside it: in its PCA plane\n"
                "within the loop, near the plane), coverage (interior samples at 0.5 AMD with a new\n"
                "point within 1 AMD in the plane); new points in no hole are false fills, and those\n"
                "of them farther than 2 AMD from the faces, beside the nearest face rather than over\n"
                "it, lie past the open rim (a closed mesh has none).\n");
    return kOk;
  }
  if (!a.positional().empty())
    throw UsageError("assess takes options only (got '" + a.positional()[0] + "')");
  double amd = 0.0;
  if (a.has("--amd")) {
    amd = parseNumber(a.value("--amd"), "--amd");
    if (!(amd > 0.0))
      throw UsageError("--amd needs a positive length");
  }
  if (a.has("--mesh")) {
    if (!a.has("--filled"))
      throw UsageError("assess --mesh needs --filled");
    return assessMesh(a, amd, a.count("--threads", 0));
  }
  for (const char* need : {"--cut", "--truth", "--filled"})
    if (!a.has(need))
      throw UsageError(std::string("assess needs ") + need);
#if !CRASS_HAVE_PLOTS
  if (a.has("--plots"))
    throw UsageError("--plots is not available: this crass was built without VTK (install libvtk9-dev and "
                     "rebuild)");
#endif
  AssessmentParameters p;
  if (a.has("--analytic")) {
    try {
      p.analytic = parseAnalyticSurface(a.value("--analytic"));
    }
    catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--analytic: ") + e.what());
    }
  }
  p.amd = amd;
  p.threads = a.count("--threads", 0);
  if (a.has("--surface") && a.has("--analytic"))
    throw UsageError("--surface and --analytic both give the true surface: choose one");
  ScanFaces surface;
  if (a.has("--surface")) {
    surface = loadScanFaces(a.value("--surface"));
    if (surface.triangles.empty())
      throw UsageError(a.value("--surface") + " has no faces and no range grid: no surface to measure against");
  }

  const LoadedCloud cut_file = loadCloud(a.value("--cut"));
  const LoadedCloud truth_file = loadCloud(a.value("--truth"));
  const LoadedCloud filled_file = loadCloud(a.value("--filled"));
  if (truth_file.cavity.size() != truth_file.cloud->size())
    throw UsageError(a.value("--truth") + " has no int field 'cavity' (the id of each removed point's cavity)");
  std::vector<ArtificialCavity> listed;
  if (a.has("--cavities")) {
    try {
      listed = readCavityList(a.value("--cavities"));
    }
    catch (const IoError& e) { // a bad --cavities is a usage error, as a bad option is
      throw UsageError(e.what());
    }
  }
  const pcl::PointCloud<pcl::PointNormal> cut = convertCloud<pcl::PointNormal>(*cut_file.cloud);
  const pcl::PointCloud<pcl::PointNormal> truth = convertCloud<pcl::PointNormal>(*truth_file.cloud);
  const pcl::PointCloud<pcl::PointNormal> filled = convertCloud<pcl::PointNormal>(*filled_file.cloud);

  AssessmentInput in;
  in.cut = &cut;
  in.filled = &filled;
  in.filled_labels = filled_file.cavity.empty() ? nullptr : &filled_file.cavity;
  in.truth = &truth;
  in.truth_cavity = &truth_file.cavity;
  in.cavities = a.has("--cavities") ? &listed : nullptr;
  if (a.has("--surface")) {
    in.surface.vertices = &surface.vertices;
    in.surface.triangles = &surface.triangles;
  }
  Assessment result;
  try {
    result = assessFill(in, p);
  }
  catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  const bool quiet = a.has("--quiet") || a.has("-q");
  if (!quiet) {
    std::printf("%s: %zu new points (%s) against %zu removed originals in %zu cavities; AMD %.4g; shape error "
                "from the %s\n\n",
                a.value("--filled").c_str(), result.points.size(), result.new_points_from.c_str(), result.truth_points,
                result.cavities.size(), result.amd, result.shape_reference.c_str());
    std::fputs(formatAssessmentTable(result).c_str(), stdout);
    std::printf("\ncoverage %.1f %%, density ratio %.3f, spill %zu (%.2f %%), off the surface %zu (%.2f %%), "
                "past open rims %zu, originals changed %zu (moved %zu, missing %zu)\n",
                100.0 * result.overall.coverage, result.overall.density_ratio, result.overall.spill,
                100.0 * result.overall.spill_share, result.overall.off_surface,
                100.0 * result.overall.off_surface_share, result.overall.past_rim, result.overall.originals_changed,
                result.overall.originals_moved, result.overall.originals_missing);
    printShapeSummary(result);
  }
  Json report = assessmentJson(result);
  report.set("cut", Json::string(a.value("--cut")));
  report.set("truth", Json::string(a.value("--truth")));
  report.set("filled", Json::string(a.value("--filled")));
  if (a.has("--surface"))
    report.set("surface", Json::string(a.value("--surface") + " (" + surface.faces + ")"));
  // The report is written even when the plots fail (no display, say).
  std::string plot_error;
#if CRASS_HAVE_PLOTS
  if (a.has("--plots")) {
    try {
      const std::vector<std::string> pngs = writeAssessmentPlots(result, a.value("--plots"));
      Json list = Json::array();
      for (const std::string& png : pngs)
        list.push(Json::string(png));
      report.set("plots", list);
      if (!quiet)
        std::printf("plots: %zu PNG files in %s\n", pngs.size(), a.value("--plots").c_str());
    }
    catch (const std::exception& e) {
      plot_error = e.what();
    }
  }
#endif
  writeReport(a, report, quiet);
  if (!plot_error.empty())
    throw std::runtime_error(plot_error);
  return kOk;
}

} // namespace crass::cli
