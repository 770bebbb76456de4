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
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace crass {

Statistics
summarize(std::vector<double> values)
{
  Statistics s;
  s.count = values.size();
  if (values.empty())
    return s;
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.max = values.back();
  double sum = 0.0;
  for (double v : values)
    sum += v;
  s.mean = sum / double(values.size());
  const std::size_t h = values.size() / 2;
  s.median = values.size() % 2 ? values[h] : 0.5 * (values[h - 1] + values[h]);
  const double rank = 0.95 * double(values.size() - 1);
  const std::size_t low = static_cast<std::size_t>(rank);
  const std::size_t high = std::min(low + 1, values.size() - 1);
  const double t = rank - double(low);
  s.p95 = t > 0.0 ? values[low] + t * (values[high] - values[low]) : values[low];
  return s;
}

double
AnalyticSurface::signedDistance(const Eigen::Vector3d& p) const
{
  switch (kind) {
  case Kind::Sphere:
    return (p - centre).norm() - radius;
  case Kind::Plane:
    return normal.dot(p) - offset;
  case Kind::Cylinder: {
    const Eigen::Vector3d d = p - centre;
    return (d - d.dot(axis) * axis).norm() - radius;
  }
  case Kind::None:
    break;
  }
  return 0.0;
}

Eigen::Vector3d
AnalyticSurface::normalAt(const Eigen::Vector3d& p) const
{
  const Eigen::Vector3d d = p - centre;
  switch (kind) {
  case Kind::Sphere:
    return d.normalized();
  case Kind::Cylinder:
    return (d - d.dot(axis) * axis).normalized();
  case Kind::Plane:
  case Kind::None:
    break;
  }
  return normal;
}

std::string
AnalyticSurface::describe() const
{
  char text[160];
  switch (kind) {
  case Kind::Sphere:
    std::snprintf(text, sizeof text, "analytic sphere r=%g at (%g, %g, %g)", radius, centre.x(), centre.y(),
                  centre.z());
    return text;
  case Kind::Plane:
    std::snprintf(text, sizeof text, "analytic plane (%g, %g, %g) . x = %g", normal.x(), normal.y(), normal.z(),
                  offset);
    return text;
  case Kind::Cylinder:
    std::snprintf(text, sizeof text, "analytic cylinder r=%g, axis (%g, %g, %g) through (%g, %g, %g)", radius,
                  axis.x(), axis.y(), axis.z(), centre.x(), centre.y(), centre.z());
    return text;
  case Kind::None:
    break;
  }
  return "";
}

namespace {

std::vector<double>
parseNumbers(const std::string& text, const std::string& spec)
{
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || !end || *end != '\0' || !std::isfinite(v))
      throw std::invalid_argument("bad number '" + item + "' in analytic surface '" + spec + "'");
    out.push_back(v);
  }
  return out;
}

} // namespace

AnalyticSurface
parseAnalyticSurface(const std::string& spec)
{
  AnalyticSurface s;
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const std::string usage = " (sphere:R, sphere:R@x,y,z, sphere:x,y,z,R, cylinder:R, cylinder:R@x,y,z[,ax,ay,az], "
                            "cylinder:x,y,z,ax,ay,az,R, plane:z=H or plane:nx,ny,nz,d)";
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("analytic surface '" + spec + "' needs " + what + usage);
  };
  if (kind == "sphere" || kind == "cylinder") {
    const bool cylinder = kind == "cylinder";
    s.kind = cylinder ? AnalyticSurface::Kind::Cylinder : AnalyticSurface::Kind::Sphere;
    // Either "R[@point[,axis]]" or all numbers with the radius last.
    const auto at = rest.find('@');
    std::vector<double> place;
    if (at != std::string::npos) {
      const std::vector<double> r = parseNumbers(rest.substr(0, at), spec);
      if (r.size() != 1)
        fail("one radius before '@'");
      s.radius = r[0];
      place = parseNumbers(rest.substr(at + 1), spec);
    }
    else {
      place = parseNumbers(rest, spec);
      if (place.empty())
        fail("a radius");
      s.radius = place.back();
      place.pop_back();
    }
    if (!(s.radius > 0.0))
      fail("a positive radius");
    const bool fits = place.empty() || place.size() == 3 || (cylinder && place.size() == 6);
    if (!fits)
      fail(cylinder ? "a point on the axis x,y,z and optionally the axis ax,ay,az" : "a centre x,y,z");
    if (place.size() >= 3)
      s.centre = Eigen::Vector3d(place[0], place[1], place[2]);
    if (place.size() == 6) {
      const Eigen::Vector3d axis(place[3], place[4], place[5]);
      if (axis.norm() < 1e-12)
        fail("a non-zero axis");
      s.axis = axis.normalized();
    }
    return s;
  }
  if (kind == "plane") {
    s.kind = AnalyticSurface::Kind::Plane;
    if (rest.rfind("z=", 0) == 0) {
      const std::vector<double> h = parseNumbers(rest.substr(2), spec);
      if (h.size() != 1)
        fail("one height");
      s.offset = h[0];
      return s;
    }
    const std::vector<double> v = parseNumbers(rest, spec);
    const Eigen::Vector3d n = v.size() == 4 ? Eigen::Vector3d(v[0], v[1], v[2]) : Eigen::Vector3d::Zero();
    if (v.size() != 4 || n.norm() < 1e-12)
      fail("a normal and an offset");
    s.normal = n.normalized();
    s.offset = v[3] / n.norm();
    return s;
  }
  throw std::invalid_argument("unknown analytic surface '" + spec + "'" + usage);
}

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

} // namespace

Assessment
assessFill(const AssessmentInput& input, const AssessmentParameters& parameters)
{
  if (!input.cut || !input.filled || !input.truth || !input.truth_cavity)
    throw std::invalid_argument("assessFill needs the cut, filled and truth clouds and the truth's cavity ids");
  const Cloud& cut = *input.cut;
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
  const int threads = resolveThreads(parameters.threads);

  Assessment a;
  a.cut_points = cut.size();
  a.filled_points = filled.size();
  a.truth_points = truth.size();
  a.new_points_from = labelled ? "cavity labels" : "order";
  const pcl::Indices cut_finite = finiteIndices(cut);
  double amd = parameters.amd;
  if (!(amd > 0.0) && cut_finite.size() >= 2)
    amd = estimateAmd(cut, cut_finite, *makeSearch<pcl::PointNormal>(cut.makeShared(), cut_finite));
  if (!(amd > 0.0))
    throw std::runtime_error("cannot estimate the AMD of the cut cloud (" + std::to_string(cut_finite.size()) +
                             " finite points)");
  a.amd = amd;
  const bool analytic = parameters.analytic.kind != AnalyticSurface::Kind::None;
  std::unique_ptr<detail::MeshDistance> mesh;
  if (!analytic && input.surface.vertices && input.surface.triangles && !input.surface.triangles->empty()) {
    for (const MeshTriangle& t : *input.surface.triangles)
      for (std::uint32_t v : t)
        if (v >= input.surface.vertices->size())
          throw std::invalid_argument("a triangle of the true surface names vertex " + std::to_string(v) + " of " +
                                      std::to_string(input.surface.vertices->size()));
    const pcl::Indices finite = finiteIndices(*input.surface.vertices);
    if (!finite.empty())
      mesh = std::make_unique<detail::MeshDistance>(*input.surface.vertices, *input.surface.triangles, finite);
  }
  a.shape_reference = analytic ? parameters.analytic.describe()
                      : mesh   ? "mesh of " + std::to_string(input.surface.triangles->size()) + " triangles"
                               : "pca plane of the " + std::to_string(parameters.plane_neighbours) +
                                   " nearest removed originals";

  // Cavities: the list's first, then any other id of the truth.
  std::map<int, int> index_of;
  const auto addCavity = [&](int id, const std::string& shape) {
    if (index_of.count(id))
      return;
    index_of[id] = static_cast<int>(a.cavities.size());
    CavityAssessment c;
    c.id = id;
    c.shape = shape;
    a.cavities.push_back(c);
  };
  if (input.cavities)
    for (const ArtificialCavity& c : *input.cavities)
      addCavity(c.id, toString(c.shape));
  {
    std::vector<int> ids(truth_id);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (int id : ids)
      addCavity(id, "");
  }
  std::vector<std::vector<std::size_t>> members(a.cavities.size());
  std::vector<int> truth_cav(truth.size(), -1);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    truth_cav[i] = index_of[truth_id[i]];
    if (pcl::isFinite(truth[i]))
      members[static_cast<std::size_t>(truth_cav[i])].push_back(i);
  }
  for (std::size_t k = 0; k < a.cavities.size(); ++k) {
    CavityAssessment& c = a.cavities[k];
    c.removed = members[k].size();
    const ArtificialCavity* listed = nullptr;
    if (input.cavities)
      for (const ArtificialCavity& l : *input.cavities)
        if (l.id == c.id)
          listed = &l;
    if (listed) {
      c.frame.origin = listed->centre;
      const Eigen::Vector3d z = listed->normal.normalized();
      Eigen::Vector3d x = listed->axis - listed->axis.dot(z) * z;
      if (x.norm() < 1e-9)
        x = z.unitOrthogonal();
      x.normalize();
      c.frame.axes.col(0) = x;
      c.frame.axes.col(1) = z.cross(x);
      c.frame.axes.col(2) = z;
    }
    else if (members[k].size() >= 3) {
      Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(members[k].size()));
      Eigen::Vector3d mean_normal = Eigen::Vector3d::Zero();
      for (std::size_t j = 0; j < members[k].size(); ++j) {
        m.col(static_cast<Eigen::Index>(j)) = positionOf(truth[members[k][j]]);
        if (hasUsableNormal(truth[members[k][j]]))
          mean_normal += normalOf(truth[members[k][j]]);
      }
      c.frame = frameOf(fitPlane(m), mean_normal);
    }
  }

  // New points.
  std::vector<std::size_t> new_index;
  for (std::size_t i = 0; i < filled.size(); ++i)
    if (labelled ? (*input.filled_labels)[i] >= 0 : i >= cut.size())
      new_index.push_back(i);
  Cloud::Ptr fresh(new Cloud);
  fresh->reserve(new_index.size());
  for (std::size_t i : new_index)
    if (pcl::isFinite(filled[i]))
      fresh->push_back(filled[i]);

  // Searches: the removed originals, the complete original scan, the new points.
  const Cloud::Ptr truth_ptr = truth.makeShared();
  const pcl::Indices truth_finite = finiteIndices(truth);
  const auto truth_search =
      truth_finite.empty() ? nullptr : makeSearch<pcl::PointNormal>(truth_ptr, truth_finite);
  Cloud::Ptr complete(new Cloud(cut));
  *complete += truth;
  const pcl::Indices complete_finite = finiteIndices(*complete);
  const auto complete_search = makeSearch<pcl::PointNormal>(complete, complete_finite);
  const auto fresh_search =
      fresh->empty() ? nullptr : makeSearch<pcl::PointNormal>(fresh, finiteIndices(*fresh));
  const Unroller unroll = makeUnroller(cut, truth);

  // The kept rim of each cavity and its normals: the cut points within rim_band of a
  // removed original (of the nearest one's cavity), found from the removed side.
  const std::vector<RimPoint> rim = keptRim(cut, filled, truth, truth_cav, *complete, *complete_search,
                                            parameters.rim_band * amd, k_plane_of(parameters), threads);
  Cloud::Ptr rim_cloud(new Cloud);
  for (const RimPoint& r : rim) {
    pcl::PointNormal q;
    q.getVector3fMap() = r.position.cast<float>();
    rim_cloud->push_back(q);
  }
  const auto rim_search = rim.empty() ? nullptr : makeSearch<pcl::PointNormal>(rim_cloud, finiteIndices(*rim_cloud));
  for (const RimPoint& r : rim)
    ++a.cavities[static_cast<std::size_t>(r.cavity)].rim_points;

  // Per new point: nearest removed original, shape error, the paper's error.
  a.points.resize(fresh->size());
  const int k_plane = k_plane_of(parameters);
  ParallelErrors errors;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(fresh->size()); ++s) {
    errors.run([&] {
      const pcl::PointNormal& q = (*fresh)[static_cast<std::size_t>(s)];
      NewPointError& e = a.points[static_cast<std::size_t>(s)];
      e.position = positionOf(q);
      e.global = unroll(e.position);
      pcl::Indices nn;
      std::vector<float> d2;
      Eigen::Vector3d surface_normal = Eigen::Vector3d::Zero();
      e.nearest_removed = std::numeric_limits<double>::infinity();
      if (truth_search && truth_search->nearestKSearch(q, k_plane, nn, d2) > 0) {
        e.nearest_removed = std::sqrt(double(d2[0])) / amd;
        e.cavity = truth_cav[static_cast<std::size_t>(nn[0])];
        // Spill lies away from the removed originals: its true surface is that of the
        // nearest originals of the complete scan.
        const bool away = !(e.nearest_removed <= parameters.spill_radius);
        const Cloud& reference = away ? *complete : truth;
        if (away)
          complete_search->nearestKSearch(q, k_plane, nn, d2);
        Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(nn.size()));
        Eigen::Vector3d towards = Eigen::Vector3d::Zero();
        for (std::size_t j = 0; j < nn.size(); ++j) {
          const pcl::PointNormal& t = reference[static_cast<std::size_t>(nn[j])];
          m.col(static_cast<Eigen::Index>(j)) = positionOf(t);
          if (hasUsableNormal(t))
            towards += normalOf(t);
        }
        if (!analytic && !mesh) {
          const LocalFrame f = frameOf(fitPlane(m), towards);
          e.shape_signed = (e.position - f.origin).dot(f.axes.col(2)) / amd;
          surface_normal = f.axes.col(2);
        }
      }
      if (analytic) {
        e.shape_signed = parameters.analytic.signedDistance(e.position) / amd;
        surface_normal = parameters.analytic.normalAt(e.position);
      }
      else if (mesh) {
        const detail::MeshDistance::Result r = (*mesh)(e.position);
        e.shape_signed = r.signed_distance / amd;
        surface_normal = r.normal;
      }
      if (rim_search && hasUsableNormal(q) && rim_search->nearestKSearch(q, 1, nn, d2) > 0 &&
          std::sqrt(double(d2[0])) <= parameters.normal_jump_band * amd) {
        const Eigen::Vector3d mine = normalOf(q).normalized();
        const double c = std::min(1.0, std::abs(mine.dot(rim[static_cast<std::size_t>(nn[0])].normal)));
        e.normal_jump = std::acos(c) * 180.0 / EIGEN_PI;
      }
      e.shape_error = std::abs(e.shape_signed);
      e.off_surface = e.shape_error > parameters.off_surface_distance;
      e.spill = !(e.nearest_removed <= parameters.spill_radius);
      const detail::FootprintTest footprint =
          detail::footprintTest(*complete, *complete_search, e.position, k_plane, amd, parameters.rim_distance);
      e.nearest_original = footprint.nearest;
      e.past_rim = footprint.past_rim;
      if (e.cavity >= 0)
        e.local = a.cavities[static_cast<std::size_t>(e.cavity)].frame.toLocal(e.position).head<2>();

      // Paper Sec. 4.1: the original nearest in p_r's tangent frame, xy privileged.
      const Eigen::Vector3d n = hasUsableNormal(q) ? Eigen::Vector3d(normalOf(q).normalized()) : surface_normal;
      e.paper_error = std::numeric_limits<double>::infinity();
      if (complete_search->nearestKSearch(q, 1, nn, d2) > 0) {
        complete_search->radiusSearch(q, privilegedSearchRadius(std::sqrt(double(d2[0])), amd), nn, d2);
        const auto offset = [&](std::size_t j) -> Eigen::Vector3d {
          return positionOf((*complete)[static_cast<std::size_t>(nn[j])]) - e.position;
        };
        const std::size_t best = privilegedNearest(nn.size(), [&](std::size_t j) {
          const Eigen::Vector3d d = offset(j);
          const double z = d.dot(n);
          return LocalOffset{(d - z * n).norm(), std::abs(z)};
        });
        if (best < nn.size())
          e.paper_error = offset(best).norm() / amd;
      }
    });
  }
  errors.rethrow();

  // Per removed original: the gap to the nearest new point, the local density ratio.
  std::vector<double> gap(truth.size(), std::numeric_limits<double>::infinity());
  std::vector<double> density(truth.size(), 0.0);
  const double density_r = parameters.density_radius * amd;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(truth.size()); ++s) {
    const std::size_t i = static_cast<std::size_t>(s);
    if (!pcl::isFinite(truth[i]))
      continue;
    pcl::Indices nn;
    std::vector<float> d2;
    if (fresh_search && fresh_search->nearestKSearch(truth[i], 1, nn, d2) > 0)
      gap[i] = std::sqrt(double(d2[0])) / amd;
    const int news = fresh_search ? fresh_search->radiusSearch(truth[i], density_r, nn, d2) : 0;
    const int olds = truth_search->radiusSearch(truth[i], density_r, nn, d2);
    density[i] = olds > 0 ? double(news) / double(olds) : 0.0;
  }

  // Originals: missing or moved, in order.
  struct Changed {
    std::size_t index;
    bool missing;
    double moved;
  };
  std::vector<Changed> changed;
  const double tolerance = parameters.moved_tolerance * amd;
  for (std::size_t i = 0; i < cut.size(); ++i) {
    if (i >= filled.size() || (labelled && (*input.filled_labels)[i] >= 0)) {
      changed.push_back({i, true, 0.0});
      continue;
    }
    double moved = 0.0;
    if (!samePosition(cut[i], filled[i], tolerance, moved))
      changed.push_back({i, false, moved / amd});
  }

  // Aggregate per cavity and overall.
  const auto fill = [&](CavityAssessment& c, const std::vector<std::size_t>& removed,
                        const std::vector<std::size_t>& news, const std::vector<const Changed*>& lost) {
    std::vector<double> g, dens, spill_d, paper, shape, moved, jump;
    double bias = 0.0;
    c.covered = 0;
    for (std::size_t i : removed) {
      g.push_back(gap[i]);
      dens.push_back(density[i]);
      if (gap[i] <= parameters.coverage_radius)
        ++c.covered;
    }
    c.removed = removed.size();
    c.new_points = 0;
    c.spill = 0;
    c.off_surface = 0;
    c.past_rim = 0;
    for (std::size_t s : news) {
      const NewPointError& e = a.points[s];
      (e.spill ? c.spill : c.new_points) += 1;
      c.off_surface += e.off_surface;
      c.past_rim += e.past_rim;
      spill_d.push_back(e.nearest_removed);
      paper.push_back(e.paper_error);
      shape.push_back(e.shape_error);
      bias += e.shape_signed;
      if (std::isfinite(e.normal_jump))
        jump.push_back(e.normal_jump);
    }
    c.coverage = removed.empty() ? 0.0 : double(c.covered) / double(removed.size());
    c.density_ratio = removed.empty() ? 0.0 : double(c.new_points) / double(removed.size());
    c.sampling_density = c.covered ? double(c.new_points) / double(c.covered) : 0.0;
    c.spill_share = news.empty() ? 0.0 : double(c.spill) / double(news.size());
    c.off_surface_share = news.empty() ? 0.0 : double(c.off_surface) / double(news.size());
    c.shape_bias = news.empty() ? 0.0 : bias / double(news.size());
    c.originals_changed = lost.size();
    c.originals_missing = c.originals_moved = 0;
    for (const Changed* l : lost) {
      if (l->missing)
        ++c.originals_missing;
      else {
        ++c.originals_moved;
        moved.push_back(l->moved);
      }
    }
    c.gap = summarize(std::move(g));
    c.local_density = summarize(std::move(dens));
    c.spill_distance = summarize(std::move(spill_d));
    c.paper_error = summarize(std::move(paper));
    c.shape_error = summarize(std::move(shape));
    c.displacement = summarize(std::move(moved));
    c.normal_jump = summarize(std::move(jump));
  };

  std::vector<std::vector<std::size_t>> news_of(a.cavities.size());
  std::vector<std::size_t> all_news(a.points.size());
  for (std::size_t s = 0; s < a.points.size(); ++s) {
    all_news[s] = s;
    if (a.points[s].cavity >= 0)
      news_of[static_cast<std::size_t>(a.points[s].cavity)].push_back(s);
  }
  std::vector<std::vector<const Changed*>> lost_of(a.cavities.size());
  std::vector<const Changed*> all_lost;
  for (const Changed& l : changed) {
    all_lost.push_back(&l);
    if (!truth_search || !pcl::isFinite(cut[l.index]))
      continue;
    pcl::Indices nn;
    std::vector<float> d2;
    if (truth_search->nearestKSearch(cut[l.index], 1, nn, d2) > 0)
      lost_of[static_cast<std::size_t>(truth_cav[static_cast<std::size_t>(nn[0])])].push_back(&l);
  }
  std::vector<std::size_t> all_removed;
  for (std::size_t k = 0; k < a.cavities.size(); ++k) {
    fill(a.cavities[k], members[k], news_of[k], lost_of[k]);
    all_removed.insert(all_removed.end(), members[k].begin(), members[k].end());
  }
  std::sort(all_removed.begin(), all_removed.end());
  fill(a.overall, all_removed, all_news, all_lost);
  a.overall.id = -1;
  a.overall.shape = "all";
  a.overall.rim_points = rim.size();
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
  return a;
}

std::string
formatAssessmentTable(const Assessment& a)
{
  std::string out;
  char line[400];
  std::snprintf(line, sizeof line,
                "%-8s %-7s %8s %8s %7s %7s %6s %6s %6s %6s |%7s %7s %7s %7s |%7s %7s %7s %7s\n", "cavity",
                "shape", "removed", "new", "cover%", "density", "spill", "off%", "rim", "moved", "min", "max", "mean",
                "median", "min", "max", "mean", "median");
  std::string header = line;
  std::snprintf(line, sizeof line, "%-78s | %-30s | %s\n", "", "relative error, paper Sec. 4.1 (AMD)",
                "shape error (AMD)");
  out += line;
  out += header;
  const auto row = [&](const CavityAssessment& c, const std::string& name) {
    std::snprintf(line, sizeof line,
                  "%-8s %-7s %8zu %8zu %7.1f %7.3f %6zu %6.1f %6zu %6zu |%7.3f %7.3f %7.3f %7.3f |%7.3f %7.3f "
                  "%7.3f %7.3f\n",
                  name.c_str(), c.shape.c_str(), c.removed, c.new_points, 100.0 * c.coverage, c.density_ratio,
                  c.spill, 100.0 * c.off_surface_share, c.past_rim, c.originals_changed, c.paper_error.min,
                  c.paper_error.max, c.paper_error.mean,
                  c.paper_error.median, c.shape_error.min, c.shape_error.max, c.shape_error.mean,
                  c.shape_error.median);
    out += line;
  };
  for (const CavityAssessment& c : a.cavities)
    row(c, std::to_string(c.id));
  row(a.overall, "all");
  return out;
}

} // namespace crass
