#include "assess_io.h"

#include "cli.h"

#include <crass/core/length.h>
#include <crass/io/atomic_file.h>
#include <crass/io/mesh_io.h>
#include <crass/io/point_conversion.h>

#include <cmath>
#include <cstdlib>
#include <optional>

namespace crass::cli {

double
parseNumber(const std::string& text, const std::string& what)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || !end || *end != '\0' || !std::isfinite(v))
    throw UsageError(what + " needs a number, got '" + text + "'");
  return v;
}

std::size_t
parseSize(const std::string& text, const std::string& what)
{
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || !end || *end != '\0')
    throw UsageError(what + " needs a whole number, got '" + text + "'");
  return static_cast<std::size_t>(v);
}

double
parseLength(const std::string& text, double amd, const std::string& what)
{
  const std::optional<Length> length = crass::parseLength(text);
  if (!length)
    throw UsageError(what + " needs a number, got '" + text + "'");
  return length->resolve(amd);
}

ScanFaces
loadScanFaces(const std::string& path)
{
  const LoadedMesh mesh = loadMesh(path);
  ScanFaces out;
  out.vertices = convertCloud<pcl::PointNormal>(*mesh.vertices.cloud);
  out.triangles = mesh.triangles;
  out.faces = "faces";
  if (!mesh.grid.empty()) {
    const std::vector<MeshTriangle> grid = rangeGridTriangles(mesh.grid, mesh.grid_columns, mesh.grid_rows,
                                                              out.vertices);
    out.triangles.insert(out.triangles.end(), grid.begin(), grid.end());
    out.faces = "range grid " + std::to_string(mesh.grid_columns) + " x " + std::to_string(mesh.grid_rows);
  }
  return out;
}

namespace {

void
setStats(Json& o, const Statistics& s, bool zero_when_empty = false)
{
  const double z = zero_when_empty && s.count == 0 ? 0.0 : std::nan("");
  o.set("min", Json::number(s.count ? s.min : z));
  o.set("max", Json::number(s.count ? s.max : z));
  o.set("mean", Json::number(s.count ? s.mean : z));
  o.set("median", Json::number(s.count ? s.median : z));
  o.set("p95", Json::number(s.count ? s.p95 : z));
}

void
setMeasures(Json& o, const CavityAssessment& c)
{
  Json coverage = Json::object();
  coverage.set("value", Json::number(c.coverage));
  coverage.set("covered", Json::number(double(c.covered)));
  coverage.set("removed", Json::number(double(c.removed)));
  coverage.set("of", Json::string("distance of each removed original to the nearest new point (AMD)"));
  setStats(coverage, c.gap);
  o.set("coverage", coverage);

  Json density = Json::object();
  density.set("value", Json::number(c.density_ratio));
  density.set("new_points", Json::number(double(c.new_points)));
  density.set("removed", Json::number(double(c.removed)));
  density.set("of", Json::string("new points over removed originals within 2 AMD of each removed original"));
  setStats(density, c.local_density);
  o.set("density_ratio", density);

  Json sampling = Json::object();
  sampling.set("value", Json::number(c.sampling_density));
  sampling.set("new_points", Json::number(double(c.new_points)));
  sampling.set("covered", Json::number(double(c.covered)));
  sampling.set("of", Json::string("new points within 2 AMD of a removed original per removed original with a new "
                                  "point within 1 AMD: 1 at the scan's own sampling, whatever the coverage"));
  o.set("sampling_density", sampling);

  Json jump = Json::object();
  jump.set("count", Json::number(double(c.normal_jump.count)));
  jump.set("rim_points", Json::number(double(c.rim_points)));
  jump.set("of", Json::string("angle (degrees) between the normal of each new point within 2 AMD of a kept rim "
                              "point (kept within 2 AMD of a removed original) and that rim point's normal"));
  setStats(jump, c.normal_jump);
  o.set("normal_jump", jump);

  Json spill = Json::object();
  spill.set("count", Json::number(double(c.spill)));
  spill.set("value", Json::number(c.spill_share));
  spill.set("of", Json::string("distance of each new point to the nearest removed original (AMD)"));
  setStats(spill, c.spill_distance);
  o.set("spill", spill);

  Json off = Json::object();
  off.set("count", Json::number(double(c.off_surface)));
  off.set("value", Json::number(c.off_surface_share));
  off.set("of", Json::string("new points farther than 1 AMD from the true surface, over all new points"));
  o.set("off_surface", off);

  Json rim = Json::object();
  rim.set("count", Json::number(double(c.past_rim)));
  rim.set("of", Json::string("new points farther than 2 AMD from the complete scan, displaced along its tangent "
                             "plane: past an open rim"));
  o.set("past_rim", rim);

  Json changed = Json::object();
  changed.set("count", Json::number(double(c.originals_changed)));
  changed.set("moved", Json::number(double(c.originals_moved)));
  changed.set("missing", Json::number(double(c.originals_missing)));
  changed.set("of", Json::string("displacement of each moved original (AMD)"));
  setStats(changed, c.displacement, true);
  o.set("originals_changed", changed);

  Json paper = Json::object();
  paper.set("count", Json::number(double(c.paper_error.count)));
  setStats(paper, c.paper_error);
  o.set("paper_error", paper);

  Json shape = Json::object();
  shape.set("count", Json::number(double(c.shape_error.count)));
  setStats(shape, c.shape_error);
  shape.set("bias", Json::number(c.shape_bias));
  o.set("shape_error", shape);
}

} // namespace

Json
assessmentJson(const Assessment& a)
{
  Json root = Json::object();
  root.set("amd", Json::number(a.amd));
  root.set("cut_points", Json::number(double(a.cut_points)));
  root.set("filled_points", Json::number(double(a.filled_points)));
  root.set("truth_points", Json::number(double(a.truth_points)));
  root.set("new_points", Json::number(double(a.points.size())));
  root.set("new_points_from", Json::string(a.new_points_from));
  root.set("shape_reference", Json::string(a.shape_reference));
  setMeasures(root, a.overall);
  // The per-cavity medians next to the overall figures (which low coverage flatters).
  Json shape = root.at("shape_error");
  shape.set("cavity_median", Json::number(a.shape_error_cavity_median));
  shape.set("cavities", Json::number(double(a.shape_cavities)));
  root.set("shape_error", shape);
  Json jump = root.at("normal_jump");
  jump.set("cavity_median", Json::number(a.normal_jump_cavity_median));
  root.set("normal_jump", jump);
  Json cavities = Json::array();
  for (const CavityAssessment& c : a.cavities) {
    Json o = Json::object();
    o.set("id", Json::number(c.id));
    o.set("shape", Json::string(c.shape));
    o.set("centre", Json::numbers(c.frame.origin));
    o.set("normal", Json::numbers(c.frame.axes.col(2)));
    setMeasures(o, c);
    cavities.push(o);
  }
  root.set("cavities", cavities);
  return root;
}

Json
meshAssessmentJson(const MeshAssessment& m)
{
  Json root = Json::object();
  root.set("amd", Json::number(m.amd));
  root.set("mesh_points", Json::number(double(m.mesh_points)));
  root.set("triangles", Json::number(double(m.triangles)));
  root.set("filled_points", Json::number(double(m.filled_points)));
  root.set("new_points", Json::number(double(m.new_points)));
  root.set("new_points_from", Json::string(m.new_points_from));
  root.set("added_share", Json::number(m.added_share));
  root.set("holes", Json::number(double(m.holes)));
  root.set("holes_filled", Json::number(double(m.holes_filled)));
  root.set("coverage", Json::number(m.coverage));
  root.set("in_holes", Json::number(double(m.in_holes)));
  root.set("on_faces", Json::number(double(m.on_faces)));
  root.set("false_fill", Json::number(double(m.false_fill)));
  root.set("past_rim", Json::number(double(m.past_rim)));
  Json loops = Json::array();
  for (const LoopAssessment& l : m.loops) {
    Json o = Json::object();
    o.set("id", Json::number(l.id));
    o.set("kind", Json::string(l.kind));
    o.set("edges", Json::number(double(l.edges)));
    o.set("closed", Json::boolean(l.closed));
    o.set("diameter_amd", Json::number(l.diameter));
    o.set("centre", Json::numbers(l.centroid));
    o.set("normal", Json::numbers(l.normal));
    o.set("samples", Json::number(double(l.samples)));
    o.set("covered", Json::number(double(l.covered)));
    o.set("coverage", Json::number(l.coverage));
    o.set("new_points", Json::number(double(l.new_points)));
    o.set("filled", Json::boolean(l.filled));
    loops.push(o);
  }
  root.set("loops", loops);
  return root;
}

} // namespace crass::cli
