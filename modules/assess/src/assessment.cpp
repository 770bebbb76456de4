#include "assessment_common.h"

#include <crass/assess/assessment.h>
#include <crass/core/plane_fit.h>
#include <crass/core/privileged_nearest.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <pcl/common/point_tests.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

namespace crass {

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

/// The right-handed frame of a PCA plane with z turned towards `towards`.
LocalFrame
frameOf(const Plane& plane, const Eigen::Vector3d& towards)
{
  LocalFrame f;
  f.origin = plane.centroid;
  Eigen::Vector3d z = plane.normal();
  if (z.dot(towards) < 0.0)
    z = -z;
  const Eigen::Vector3d x = plane.axes.col(0);
  f.axes.col(0) = x;
  f.axes.col(1) = z.cross(x);
  f.axes.col(2) = z;
  return f;
}

/// Unrolls the cloud for the overall map: its best plane when it is flat, else a
/// cylinder around its main axis.
struct Unroller {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  double radius = 1.0;
  bool flat = false;

  Eigen::Vector2d
  operator()(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = p - centre;
    if (flat)
      return Eigen::Vector2d(d.dot(axes.col(0)), d.dot(axes.col(1)));
    const double h = d.dot(axes.col(0));
    return Eigen::Vector2d(radius * std::atan2(d.dot(axes.col(2)), d.dot(axes.col(1))), h);
  }
};

Unroller
makeUnroller(const Cloud& a, const Cloud& b)
{
  Unroller u;
  std::vector<Eigen::Vector3d> sample;
  const std::size_t total = a.size() + b.size();
  const std::size_t stride = std::max<std::size_t>(1, total / 20000);
  for (std::size_t i = 0; i < total; i += stride) {
    const pcl::PointNormal& p = i < a.size() ? a[i] : b[i - a.size()];
    if (pcl::isFinite(p))
      sample.push_back(positionOf(p));
  }
  if (sample.size() < 3)
    return u;
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(sample.size()));
  for (std::size_t k = 0; k < sample.size(); ++k)
    m.col(static_cast<Eigen::Index>(k)) = sample[k];
  const Plane plane = fitPlane(m);
  u.centre = plane.centroid;
  u.axes = plane.axes;
  u.flat = plane.variances(2) < 0.01 * plane.variances(1);
  double sum = 0.0;
  for (const Eigen::Vector3d& p : sample) {
    const Eigen::Vector3d d = p - u.centre;
    sum += (d - d.dot(u.axes.col(0)) * u.axes.col(0)).norm();
  }
  u.radius = sum / double(sample.size());
  return u;
}

bool
samePosition(const pcl::PointNormal& a, const pcl::PointNormal& b, double tolerance, double& moved)
{
  const bool fa = pcl::isFinite(a);
  const bool fb = pcl::isFinite(b);
  if (!fa || !fb) {
    moved = std::numeric_limits<double>::infinity();
    return !fa && !fb;
  }
  moved = (positionOf(a) - positionOf(b)).norm();
  return moved <= tolerance;
}

int
k_plane_of(const AssessmentParameters& parameters)
{
  return std::max(3, parameters.plane_neighbours);
}

/// A kept point on a cavity's rim, with the normal the scan has there.
struct RimPoint {
  Eigen::Vector3d position;
  Eigen::Vector3d normal;
  int cavity;
};

/// The cut points within `band` of a removed original, each once, in cut order, with
/// the cavity of the nearest removed original and a unit normal: the cut file's, else
/// the fill's (the filled cloud repeats the cut's points first, with the normals the
/// fill estimated), else the PCA normal of its `k` nearest originals in `complete`.
std::vector<RimPoint>
keptRim(const Cloud& cut,
        const Cloud& filled,
        const Cloud& truth,
        const std::vector<int>& truth_cav,
        const Cloud& complete,
        const pcl::search::Search<pcl::PointNormal>& complete_search,
        double band,
        int k,
        int threads)
{
  // Per cut point, the nearest removed original within the band (complete = cut, then
  // truth, so indices below cut.size() are cut points).
  std::vector<double> best(cut.size(), std::numeric_limits<double>::infinity());
  std::vector<int> cavity(cut.size(), -1);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!pcl::isFinite(truth[i]))
      continue;
    pcl::Indices nn;
    std::vector<float> d2;
    complete_search.radiusSearch(truth[i], band, nn, d2);
    for (std::size_t j = 0; j < nn.size(); ++j) {
      const std::size_t c = static_cast<std::size_t>(nn[j]);
      if (c < cut.size() && d2[j] < best[c]) {
        best[c] = d2[j];
        cavity[c] = truth_cav[i];
      }
    }
  }
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < cut.size(); ++i)
    if (cavity[i] >= 0)
      at.push_back(i);
  std::vector<RimPoint> rim(at.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(at.size()); ++s) {
    const std::size_t i = at[static_cast<std::size_t>(s)];
    RimPoint& r = rim[static_cast<std::size_t>(s)];
    r.position = positionOf(cut[i]);
    r.cavity = cavity[i];
    if (hasUsableNormal(cut[i]))
      r.normal = normalOf(cut[i]).normalized();
    else if (i < filled.size() && hasUsableNormal(filled[i]))
      r.normal = normalOf(filled[i]).normalized();
    else {
      pcl::Indices nn;
      std::vector<float> d2;
      complete_search.nearestKSearch(cut[i], k, nn, d2);
      Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(nn.size()));
      for (std::size_t j = 0; j < nn.size(); ++j)
        m.col(static_cast<Eigen::Index>(j)) = positionOf(complete[static_cast<std::size_t>(nn[j])]);
      r.normal = nn.size() >= 3 ? fitPlane(m).normal() : Eigen::Vector3d::UnitZ();
    }
  }
  return rim;
}

using SearchPtr = pcl::search::Search<pcl::PointNormal>::Ptr;

/// Checks the clouds and ids of `input`; true when the filled cloud's cavity labels
/// tell its new points (else they are those past the cut's count).
bool
checkInput(const AssessmentInput& input)
{
  if (!input.cut || !input.filled || !input.truth || !input.truth_cavity)
    throw std::invalid_argument("assessFill needs the cut, filled and truth clouds and the truth's cavity ids");
  const Cloud& filled = *input.filled;
  const Cloud& truth = *input.truth;
  const std::vector<int>& truth_id = *input.truth_cavity;
  if (truth_id.size() != truth.size())
    throw std::invalid_argument("the truth has " + std::to_string(truth.size()) + " points but " +
                                std::to_string(truth_id.size()) + " cavity ids");
  const bool labelled = input.filled_labels && input.filled_labels->size() == filled.size() && !filled.empty();
  if (input.filled_labels && !input.filled_labels->empty() && !labelled)
    throw std::invalid_argument("the filled cloud has " + std::to_string(filled.size()) + " points but " +
                                std::to_string(input.filled_labels->size()) + " cavity labels");
  return labelled;
}

/// The AMD given, else the cut cloud's.
double
resolveAmd(const Cloud& cut, double given)
{
  const pcl::Indices cut_finite = finiteIndices(cut);
  double amd = given;
  if (!(amd > 0.0) && cut_finite.size() >= 2)
    amd = estimateAmd(cut, cut_finite, *makeSearch<pcl::PointNormal>(cut.makeShared(), cut_finite));
  if (!(amd > 0.0))
    throw std::runtime_error("cannot estimate the AMD of the cut cloud (" + std::to_string(cut_finite.size()) +
                             " finite points)");
  return amd;
}

/// The distance to the true surface's mesh, when one is given and no analytic surface
/// (its triangles checked against its vertices); null otherwise.
std::unique_ptr<detail::MeshDistance>
makeMeshDistance(const SurfaceMesh& surface, bool analytic)
{
  if (analytic || !surface.vertices || !surface.triangles || surface.triangles->empty())
    return nullptr;
  for (const MeshTriangle& t : *surface.triangles)
    for (std::uint32_t v : t)
      if (v >= surface.vertices->size())
        throw std::invalid_argument("a triangle of the true surface names vertex " + std::to_string(v) + " of " +
                                    std::to_string(surface.vertices->size()));
  const pcl::Indices finite = finiteIndices(*surface.vertices);
  if (finite.empty())
    return nullptr;
  return std::make_unique<detail::MeshDistance>(*surface.vertices, *surface.triangles, finite);
}

/// What the shape error is measured against, as the report says it.
std::string
shapeReference(const AssessmentParameters& parameters, const SurfaceMesh& surface, bool analytic, bool mesh)
{
  return analytic ? parameters.analytic.describe()
         : mesh   ? "mesh of " + std::to_string(surface.triangles->size()) + " triangles"
                  : "pca plane of the " + std::to_string(parameters.plane_neighbours) + " nearest removed originals";
}

/// The truth's points by cavity: the finite removed originals of each cavity, and the
/// cavity index of every truth point.
struct CavityMembers {
  std::vector<std::vector<std::size_t>> members;
  std::vector<int> truth_cav;
};

/// Lists the cavities (the input list's first, then any other id of the truth, in
/// increasing order) and sorts the truth's points into them.
CavityMembers
listCavities(const AssessmentInput& input, std::vector<CavityAssessment>& cavities)
{
  const Cloud& truth = *input.truth;
  const std::vector<int>& truth_id = *input.truth_cavity;
  std::map<int, int> index_of;
  const auto addCavity = [&](int id, const std::string& shape) {
    if (index_of.count(id))
      return;
    index_of[id] = static_cast<int>(cavities.size());
    CavityAssessment c;
    c.id = id;
    c.shape = shape;
    cavities.push_back(c);
  };
  if (input.cavities)
    for (const ArtificialCavity& c : *input.cavities)
      addCavity(c.id, toString(c.shape));
  std::vector<int> ids(truth_id);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (int id : ids)
    addCavity(id, "");
  CavityMembers m;
  m.members.resize(cavities.size());
  m.truth_cav.assign(truth.size(), -1);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    m.truth_cav[i] = index_of[truth_id[i]];
    if (pcl::isFinite(truth[i]))
      m.members[static_cast<std::size_t>(m.truth_cav[i])].push_back(i);
  }
  return m;
}

/// A listed cavity's frame: at its centre, z its normal, x its axis in the tangent plane.
LocalFrame
listedFrame(const ArtificialCavity& listed)
{
  LocalFrame f;
  f.origin = listed.centre;
  const Eigen::Vector3d z = listed.normal.normalized();
  Eigen::Vector3d x = listed.axis - listed.axis.dot(z) * z;
  if (x.norm() < 1e-9)
    x = z.unitOrthogonal();
  x.normalize();
  f.axes.col(0) = x;
  f.axes.col(1) = z.cross(x);
  f.axes.col(2) = z;
  return f;
}

/// The removed count and frame of every cavity: the list's frame (the last entry of
/// its id), else the PCA plane of its removed originals turned to their mean normal.
void
setCavityFrames(std::vector<CavityAssessment>& cavities, const CavityMembers& m, const AssessmentInput& input)
{
  const Cloud& truth = *input.truth;
  for (std::size_t k = 0; k < cavities.size(); ++k) {
    CavityAssessment& c = cavities[k];
    const std::vector<std::size_t>& members = m.members[k];
    c.removed = members.size();
    const ArtificialCavity* listed = nullptr;
    if (input.cavities)
      for (const ArtificialCavity& l : *input.cavities)
        if (l.id == c.id)
          listed = &l;
    if (listed)
      c.frame = listedFrame(*listed);
    else if (members.size() >= 3) {
      Eigen::Matrix3Xd pts(3, static_cast<Eigen::Index>(members.size()));
      Eigen::Vector3d mean_normal = Eigen::Vector3d::Zero();
      for (std::size_t j = 0; j < members.size(); ++j) {
        pts.col(static_cast<Eigen::Index>(j)) = positionOf(truth[members[j]]);
        if (hasUsableNormal(truth[members[j]]))
          mean_normal += normalOf(truth[members[j]]);
      }
      c.frame = frameOf(fitPlane(pts), mean_normal);
    }
  }
}

/// The finite new points of the filled cloud: those with a cavity label when
/// `labelled`, else those past the cut's points.
Cloud::Ptr
newPoints(const AssessmentInput& input, bool labelled)
{
  const Cloud& filled = *input.filled;
  Cloud::Ptr fresh(new Cloud);
  for (std::size_t i = 0; i < filled.size(); ++i) {
    const bool is_new = labelled ? (*input.filled_labels)[i] >= 0 : i >= input.cut->size();
    if (is_new && pcl::isFinite(filled[i]))
      fresh->push_back(filled[i]);
  }
  return fresh;
}

/// The searches: the removed originals (null without a finite one), the complete
/// original scan (cut, then truth) and the new points (null without one).
struct Searches {
  SearchPtr truth;
  Cloud::Ptr complete;
  SearchPtr complete_search;
  SearchPtr fresh;
};

Searches
makeSearches(const Cloud& cut, const Cloud& truth, const Cloud::Ptr& fresh)
{
  Searches s;
  const pcl::Indices truth_finite = finiteIndices(truth);
  if (!truth_finite.empty())
    s.truth = makeSearch<pcl::PointNormal>(truth.makeShared(), truth_finite);
  s.complete.reset(new Cloud(cut));
  *s.complete += truth;
  s.complete_search = makeSearch<pcl::PointNormal>(s.complete, finiteIndices(*s.complete));
  if (!fresh->empty())
    s.fresh = makeSearch<pcl::PointNormal>(fresh, finiteIndices(*fresh));
  return s;
}

/// The kept rim of every cavity and a search over its points (null when empty).
struct Rim {
  std::vector<RimPoint> points;
  SearchPtr search;
};

Rim
makeRim(std::vector<RimPoint> points)
{
  Rim rim;
  rim.points = std::move(points);
  Cloud::Ptr cloud(new Cloud);
  for (const RimPoint& r : rim.points) {
    pcl::PointNormal q;
    q.getVector3fMap() = r.position.cast<float>();
    cloud->push_back(q);
  }
  if (!rim.points.empty())
    rim.search = makeSearch<pcl::PointNormal>(cloud, finiteIndices(*cloud));
  return rim;
}

/// What the measures of one new point read.
struct PointContext {
  const AssessmentParameters& parameters;
  double amd;
  int k_plane;
  bool analytic;
  const detail::MeshDistance* mesh;
  const Cloud& truth;
  const std::vector<int>& truth_cav;
  const Searches& searches;
  const Rim& rim;
  const Unroller& unroll;
  const std::vector<CavityAssessment>& cavities;
};

/// The nearest removed original of `q` (distance, cavity) and, when neither an analytic
/// surface nor a mesh is given, the shape error from the PCA plane of the nearest
/// originals (the removed ones; for spill, those of the complete scan). Returns that
/// plane's normal, zero without one.
Eigen::Vector3d
measureNearestRemoved(const pcl::PointNormal& q, const PointContext& c, NewPointError& e)
{
  pcl::Indices nn;
  std::vector<float> d2;
  Eigen::Vector3d surface_normal = Eigen::Vector3d::Zero();
  e.nearest_removed = std::numeric_limits<double>::infinity();
  if (!c.searches.truth || c.searches.truth->nearestKSearch(q, c.k_plane, nn, d2) <= 0)
    return surface_normal;
  e.nearest_removed = std::sqrt(double(d2[0])) / c.amd;
  e.cavity = c.truth_cav[static_cast<std::size_t>(nn[0])];
  // Spill lies away from the removed originals: its true surface is that of the
  // nearest originals of the complete scan.
  const bool away = !(e.nearest_removed <= c.parameters.spill_radius);
  const Cloud& reference = away ? *c.searches.complete : c.truth;
  if (away)
    c.searches.complete_search->nearestKSearch(q, c.k_plane, nn, d2);
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(nn.size()));
  Eigen::Vector3d towards = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < nn.size(); ++j) {
    const pcl::PointNormal& t = reference[static_cast<std::size_t>(nn[j])];
    m.col(static_cast<Eigen::Index>(j)) = positionOf(t);
    if (hasUsableNormal(t))
      towards += normalOf(t);
  }
  if (!c.analytic && !c.mesh) {
    const LocalFrame f = frameOf(fitPlane(m), towards);
    e.shape_signed = (e.position - f.origin).dot(f.axes.col(2)) / c.amd;
    surface_normal = f.axes.col(2);
  }
  return surface_normal;
}

/// The signed shape error of `q` against the true surface (analytic, mesh, else the
/// PCA plane of measureNearestRemoved); returns the surface's normal there.
Eigen::Vector3d
measureShape(const pcl::PointNormal& q, const PointContext& c, NewPointError& e)
{
  Eigen::Vector3d surface_normal = measureNearestRemoved(q, c, e);
  if (c.analytic) {
    e.shape_signed = c.parameters.analytic.signedDistance(e.position) / c.amd;
    surface_normal = c.parameters.analytic.normalAt(e.position);
  }
  else if (c.mesh) {
    const detail::MeshDistance::Result r = (*c.mesh)(e.position);
    e.shape_signed = r.signed_distance / c.amd;
    surface_normal = r.normal;
  }
  return surface_normal;
}

/// The angle (degrees) between the normal of `q` and that of the nearest kept rim
/// point within normal_jump_band; left as it is without one.
void
measureNormalJump(const pcl::PointNormal& q, const PointContext& c, NewPointError& e)
{
  pcl::Indices nn;
  std::vector<float> d2;
  if (c.rim.search && hasUsableNormal(q) && c.rim.search->nearestKSearch(q, 1, nn, d2) > 0 &&
      std::sqrt(double(d2[0])) <= c.parameters.normal_jump_band * c.amd) {
    const Eigen::Vector3d mine = normalOf(q).normalized();
    const double cosine = std::min(1.0, std::abs(mine.dot(c.rim.points[static_cast<std::size_t>(nn[0])].normal)));
    e.normal_jump = std::acos(cosine) * 180.0 / EIGEN_PI;
  }
}

/// Paper Sec. 4.1: the distance (AMD) from `q` to the original nearest in its tangent
/// frame (normal `n`), xy privileged; infinite without one.
double
paperError(const pcl::PointNormal& q, const Eigen::Vector3d& position, const Eigen::Vector3d& n, const PointContext& c)
{
  const Cloud& complete = *c.searches.complete;
  const auto& search = *c.searches.complete_search;
  pcl::Indices nn;
  std::vector<float> d2;
  if (search.nearestKSearch(q, 1, nn, d2) <= 0)
    return std::numeric_limits<double>::infinity();
  search.radiusSearch(q, privilegedSearchRadius(std::sqrt(double(d2[0])), c.amd), nn, d2);
  const auto offset = [&](std::size_t j) -> Eigen::Vector3d {
    return positionOf(complete[static_cast<std::size_t>(nn[j])]) - position;
  };
  const std::size_t best = privilegedNearest(nn.size(), [&](std::size_t j) {
    const Eigen::Vector3d d = offset(j);
    const double z = d.dot(n);
    return LocalOffset{(d - z * n).norm(), std::abs(z)};
  });
  return best < nn.size() ? offset(best).norm() / c.amd : std::numeric_limits<double>::infinity();
}

/// Every measure of one new point.
NewPointError
measureNewPoint(const pcl::PointNormal& q, const PointContext& c)
{
  NewPointError e;
  e.position = positionOf(q);
  e.global = c.unroll(e.position);
  const Eigen::Vector3d surface_normal = measureShape(q, c, e);
  measureNormalJump(q, c, e);
  e.shape_error = std::abs(e.shape_signed);
  e.off_surface = e.shape_error > c.parameters.off_surface_distance;
  e.spill = !(e.nearest_removed <= c.parameters.spill_radius);
  const detail::FootprintTest footprint = detail::footprintTest(
      *c.searches.complete, *c.searches.complete_search, e.position, c.k_plane, c.amd, c.parameters.rim_distance);
  e.nearest_original = footprint.nearest;
  e.past_rim = footprint.past_rim;
  if (e.cavity >= 0)
    e.local = c.cavities[static_cast<std::size_t>(e.cavity)].frame.toLocal(e.position).head<2>();
  const Eigen::Vector3d n = hasUsableNormal(q) ? Eigen::Vector3d(normalOf(q).normalized()) : surface_normal;
  e.paper_error = paperError(q, e.position, n, c);
  return e;
}

std::vector<NewPointError>
measureNewPoints(const Cloud& fresh, const PointContext& c, int threads)
{
  std::vector<NewPointError> points(fresh.size());
  ParallelErrors errors;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(fresh.size()); ++s)
    errors.run([&] { points[static_cast<std::size_t>(s)] = measureNewPoint(fresh[static_cast<std::size_t>(s)], c); });
  errors.rethrow();
  return points;
}

/// Per removed original: the gap to the nearest new point (AMD; infinite without one)
/// and the local density ratio, new points over removed originals within
/// density_radius.
struct RemovedMeasures {
  std::vector<double> gap;
  std::vector<double> density;
};

RemovedMeasures
measureRemoved(const Cloud& truth, const Searches& searches, double density_r, double amd, int threads)
{
  RemovedMeasures r;
  r.gap.assign(truth.size(), std::numeric_limits<double>::infinity());
  r.density.assign(truth.size(), 0.0);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(truth.size()); ++s) {
    const std::size_t i = static_cast<std::size_t>(s);
    if (!pcl::isFinite(truth[i]))
      continue;
    pcl::Indices nn;
    std::vector<float> d2;
    if (searches.fresh && searches.fresh->nearestKSearch(truth[i], 1, nn, d2) > 0)
      r.gap[i] = std::sqrt(double(d2[0])) / amd;
    const int news = searches.fresh ? searches.fresh->radiusSearch(truth[i], density_r, nn, d2) : 0;
    const int olds = searches.truth->radiusSearch(truth[i], density_r, nn, d2);
    r.density[i] = olds > 0 ? double(news) / double(olds) : 0.0;
  }
  return r;
}

/// An original of the cut missing from the filled cloud or moved in it (AMD).
struct Changed {
  std::size_t index;
  bool missing;
  double moved;
};

/// The changed originals, in order.
std::vector<Changed>
changedOriginals(const AssessmentInput& input, bool labelled, double tolerance, double amd)
{
  const Cloud& cut = *input.cut;
  const Cloud& filled = *input.filled;
  std::vector<Changed> changed;
  for (std::size_t i = 0; i < cut.size(); ++i) {
    if (i >= filled.size() || (labelled && (*input.filled_labels)[i] >= 0)) {
      changed.push_back({i, true, 0.0});
      continue;
    }
    double moved = 0.0;
    if (!samePosition(cut[i], filled[i], tolerance, moved))
      changed.push_back({i, false, moved / amd});
  }
  return changed;
}

/// One group of the aggregation (a cavity, or all): its removed originals (indices
/// into the truth), its new points (into Assessment::points) and its changed originals.
struct Group {
  std::vector<std::size_t> removed;
  std::vector<std::size_t> news;
  std::vector<const Changed*> lost;
};

/// Coverage and density of a group's removed originals.
void
aggregateRemoved(CavityAssessment& c, const Group& g, const RemovedMeasures& r, double coverage_radius)
{
  std::vector<double> gap, density;
  c.covered = 0;
  for (std::size_t i : g.removed) {
    gap.push_back(r.gap[i]);
    density.push_back(r.density[i]);
    if (r.gap[i] <= coverage_radius)
      ++c.covered;
  }
  c.removed = g.removed.size();
  c.gap = summarize(std::move(gap));
  c.local_density = summarize(std::move(density));
}

/// The counts and errors of a group's new points.
void
aggregateNew(CavityAssessment& c, const Group& g, const std::vector<NewPointError>& points)
{
  std::vector<double> spill, paper, shape, jump;
  double bias = 0.0;
  c.new_points = 0;
  c.spill = 0;
  c.off_surface = 0;
  c.past_rim = 0;
  for (std::size_t s : g.news) {
    const NewPointError& e = points[s];
    (e.spill ? c.spill : c.new_points) += 1;
    c.off_surface += e.off_surface;
    c.past_rim += e.past_rim;
    spill.push_back(e.nearest_removed);
    paper.push_back(e.paper_error);
    shape.push_back(e.shape_error);
    bias += e.shape_signed;
    if (std::isfinite(e.normal_jump))
      jump.push_back(e.normal_jump);
  }
  const double news = double(g.news.size());
  c.spill_share = g.news.empty() ? 0.0 : double(c.spill) / news;
  c.off_surface_share = g.news.empty() ? 0.0 : double(c.off_surface) / news;
  c.shape_bias = g.news.empty() ? 0.0 : bias / news;
  c.spill_distance = summarize(std::move(spill));
  c.paper_error = summarize(std::move(paper));
  c.shape_error = summarize(std::move(shape));
  c.normal_jump = summarize(std::move(jump));
}

/// A group's missing and moved originals.
void
aggregateChanged(CavityAssessment& c, const Group& g)
{
  std::vector<double> moved;
  c.originals_changed = g.lost.size();
  c.originals_missing = c.originals_moved = 0;
  for (const Changed* l : g.lost) {
    if (l->missing)
      ++c.originals_missing;
    else {
      ++c.originals_moved;
      moved.push_back(l->moved);
    }
  }
  c.displacement = summarize(std::move(moved));
}

void
aggregate(CavityAssessment& c,
          const Group& g,
          const RemovedMeasures& r,
          const std::vector<NewPointError>& points,
          double coverage_radius)
{
  aggregateRemoved(c, g, r, coverage_radius);
  aggregateNew(c, g, points);
  aggregateChanged(c, g);
  const double removed = double(g.removed.size());
  c.coverage = g.removed.empty() ? 0.0 : double(c.covered) / removed;
  c.density_ratio = g.removed.empty() ? 0.0 : double(c.new_points) / removed;
  c.sampling_density = c.covered ? double(c.new_points) / double(c.covered) : 0.0;
}

/// The groups of every cavity and of all: new points by their cavity, changed
/// originals by the cavity of the nearest removed original.
std::vector<Group>
groupByCavity(const Assessment& a,
              const CavityMembers& m,
              const std::vector<Changed>& changed,
              const Cloud& cut,
              const Searches& searches,
              Group& all)
{
  std::vector<Group> groups(a.cavities.size());
  for (std::size_t k = 0; k < groups.size(); ++k)
    groups[k].removed = m.members[k];
  all.news.resize(a.points.size());
  for (std::size_t s = 0; s < a.points.size(); ++s) {
    all.news[s] = s;
    if (a.points[s].cavity >= 0)
      groups[static_cast<std::size_t>(a.points[s].cavity)].news.push_back(s);
  }
  for (const Changed& l : changed) {
    all.lost.push_back(&l);
    if (!searches.truth || !pcl::isFinite(cut[l.index]))
      continue;
    pcl::Indices nn;
    std::vector<float> d2;
    if (searches.truth->nearestKSearch(cut[l.index], 1, nn, d2) > 0)
      groups[static_cast<std::size_t>(m.truth_cav[static_cast<std::size_t>(nn[0])])].lost.push_back(&l);
  }
  for (const Group& g : groups)
    all.removed.insert(all.removed.end(), g.removed.begin(), g.removed.end());
  std::sort(all.removed.begin(), all.removed.end());
  return groups;
}

/// The medians over the cavities of each one's mean shape error and median normal jump.
void
setCavityMedians(Assessment& a)
{
  std::vector<double> cavity_shape, cavity_jump;
  for (const CavityAssessment& c : a.cavities) {
    if (c.shape_error.count)
      cavity_shape.push_back(c.shape_error.mean);
    if (c.normal_jump.count)
      cavity_jump.push_back(c.normal_jump.median);
  }
  a.shape_cavities = cavity_shape.size();
  a.shape_error_cavity_median = summarize(std::move(cavity_shape)).median;
  a.normal_jump_cavity_median = summarize(std::move(cavity_jump)).median;
}

} // namespace

Assessment
assessFill(const AssessmentInput& input, const AssessmentParameters& parameters)
{
  const bool labelled = checkInput(input);
  const Cloud& cut = *input.cut;
  const Cloud& truth = *input.truth;
  const int threads = resolveThreads(parameters.threads);

  Assessment a;
  a.cut_points = cut.size();
  a.filled_points = input.filled->size();
  a.truth_points = truth.size();
  a.new_points_from = labelled ? "cavity labels" : "order";
  const double amd = resolveAmd(cut, parameters.amd);
  a.amd = amd;
  const bool analytic = parameters.analytic.kind != AnalyticSurface::Kind::None;
  const std::unique_ptr<detail::MeshDistance> mesh = makeMeshDistance(input.surface, analytic);
  a.shape_reference = shapeReference(parameters, input.surface, analytic, mesh != nullptr);

  // Cavities: the list's first, then any other id of the truth; their frames.
  const CavityMembers members = listCavities(input, a.cavities);
  setCavityFrames(a.cavities, members, input);

  // New points; searches over the removed originals, the complete scan, the new points.
  const Cloud::Ptr fresh = newPoints(input, labelled);
  const Searches searches = makeSearches(cut, truth, fresh);
  const Unroller unroll = makeUnroller(cut, truth);

  // The kept rim of each cavity and its normals: the cut points within rim_band of a
  // removed original (of the nearest one's cavity), found from the removed side.
  const Rim rim = makeRim(keptRim(cut, *input.filled, truth, members.truth_cav, *searches.complete,
                                  *searches.complete_search, parameters.rim_band * amd, k_plane_of(parameters),
                                  threads));
  for (const RimPoint& r : rim.points)
    ++a.cavities[static_cast<std::size_t>(r.cavity)].rim_points;

  // Per new point: nearest removed original, shape error, the paper's error.
  const PointContext context{
      parameters, amd,       k_plane_of(parameters), analytic, mesh.get(), truth, members.truth_cav, searches, rim,
      unroll,     a.cavities};
  a.points = measureNewPoints(*fresh, context, threads);

  // Per removed original: the gap to the nearest new point, the local density ratio;
  // the originals missing or moved.
  const RemovedMeasures removed = measureRemoved(truth, searches, parameters.density_radius * amd, amd, threads);
  const std::vector<Changed> changed = changedOriginals(input, labelled, parameters.moved_tolerance * amd, amd);

  // Aggregate per cavity and overall.
  Group all;
  const std::vector<Group> groups = groupByCavity(a, members, changed, cut, searches, all);
  for (std::size_t k = 0; k < a.cavities.size(); ++k)
    aggregate(a.cavities[k], groups[k], removed, a.points, parameters.coverage_radius);
  aggregate(a.overall, all, removed, a.points, parameters.coverage_radius);
  a.overall.id = -1;
  a.overall.shape = "all";
  a.overall.rim_points = rim.points.size();
  setCavityMedians(a);
  return a;
}

} // namespace crass
