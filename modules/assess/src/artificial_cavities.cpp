#include <crass/assess/artificial_cavities.h>
#include <crass/core/random.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <pcl/common/point_tests.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

namespace crass {

CutResult
cutCavities(const pcl::PointCloud<pcl::PointNormal>& cloud, const std::vector<DiscCavity>& cavities)
{
  CutResult out;
  std::vector<int> owner(cloud.size(), -1);
  if (!cloud.empty() && !cavities.empty()) {
    pcl::KdTreeFLANN<pcl::PointNormal> tree;
    tree.setInputCloud(cloud.makeShared());
    pcl::Indices nn;
    std::vector<float> d2;
    for (std::size_t c = 0; c < cavities.size(); ++c) {
      const DiscCavity& cav = cavities[c];
      pcl::PointNormal q;
      q.getVector3fMap() = cav.centre.cast<float>();
      tree.radiusSearch(q, cav.radius, nn, d2);
      for (pcl::index_t j : nn) {
        const Eigen::Vector3d n = cloud[static_cast<std::size_t>(j)].getNormalVector3fMap().cast<double>();
        if (n.dot(cav.normal) > 0.0 && owner[static_cast<std::size_t>(j)] < 0)
          owner[static_cast<std::size_t>(j)] = static_cast<int>(c);
      }
    }
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (owner[i] < 0)
      out.kept.push_back(cloud[i]);
    else {
      out.removed.push_back(cloud[i]);
      out.removed_cavity.push_back(owner[i]);
    }
  }
  return out;
}

std::vector<DiscCavity>
randomDiscCavities(const pcl::PointCloud<pcl::PointNormal>& cloud,
                   std::size_t count,
                   double min_radius,
                   double max_radius,
                   double gap,
                   std::uint64_t seed)
{
  std::vector<DiscCavity> out;
  if (cloud.empty())
    return out;
  SplitMix64 random(seed);
  const std::size_t tries = 50 * count;
  for (std::size_t t = 0; t < tries && out.size() < count; ++t) {
    const pcl::PointNormal& p = cloud[random.below(cloud.size())];
    DiscCavity cav;
    cav.centre = p.getVector3fMap().cast<double>();
    cav.normal = p.getNormalVector3fMap().cast<double>().normalized();
    cav.radius = min_radius + random.uniform() * (max_radius - min_radius);
    bool clear = true;
    for (const DiscCavity& other : out)
      if ((other.centre - cav.centre).norm() < other.radius + cav.radius + gap) {
        clear = false;
        break;
      }
    if (clear)
      out.push_back(cav);
  }
  return out;
}

const char*
toString(CavityShape shape)
{
  switch (shape) {
  case CavityShape::Disc: return "disc";
  case CavityShape::Ellipse: return "ellipse";
  case CavityShape::Blob: return "blob";
  }
  return "disc";
}

CavityShape
cavityShapeFromString(const std::string& name)
{
  if (name == "disc")
    return CavityShape::Disc;
  if (name == "ellipse")
    return CavityShape::Ellipse;
  if (name == "blob")
    return CavityShape::Blob;
  throw std::invalid_argument("unknown cavity shape '" + name + "' (disc, ellipse or blob)");
}

double
ArtificialCavity::reach() const
{
  switch (shape) {
  case CavityShape::Disc: return radius;
  case CavityShape::Ellipse: return std::max(radius, radius2);
  case CavityShape::Blob: {
    double sum = 0.0;
    for (double a : harmonics)
      sum += std::abs(a);
    return radius * (1.0 + sum);
  }
  }
  return radius;
}

bool
ArtificialCavity::contains(double x, double y) const
{
  switch (shape) {
  case CavityShape::Disc: return x * x + y * y <= radius * radius;
  case CavityShape::Ellipse: {
    const double a = x / radius;
    const double b = y / radius2;
    return a * a + b * b <= 1.0;
  }
  case CavityShape::Blob: {
    const double theta = std::atan2(y, x);
    double r = 1.0;
    for (std::size_t k = 0; k < harmonics.size(); ++k)
      r += harmonics[k] * std::cos(double(k + 2) * theta + (k < phases.size() ? phases[k] : 0.0));
    return std::sqrt(x * x + y * y) <= radius * r;
  }
  }
  return false;
}

namespace {

/// A unit vector orthogonal to `n`: the world x axis projected onto its plane, or y
/// when x is too close to `n`.
Eigen::Vector3d
tangentAxis(const Eigen::Vector3d& n)
{
  Eigen::Vector3d a = Eigen::Vector3d::UnitX() - n.x() * n;
  if (a.norm() < 0.3)
    a = Eigen::Vector3d::UnitY() - n.y() * n;
  return a.normalized();
}

void
drawShape(ArtificialCavity& cav, double radius, double radius2, SplitMix64& random)
{
  cav.radius = radius;
  cav.radius2 = cav.shape == CavityShape::Ellipse ? radius2 : radius;
  cav.harmonics.clear();
  cav.phases.clear();
  if (cav.shape == CavityShape::Blob)
    for (int k = 0; k < 3; ++k) {
      cav.harmonics.push_back(0.1 * (2.0 * random.uniform() - 1.0));
      cav.phases.push_back(2.0 * EIGEN_PI * random.uniform());
    }
}

} // namespace

ArtificialCut
cutArtificialCavities(const pcl::PointCloud<pcl::PointNormal>& cloud,
                      const std::vector<ArtificialCavity>& cavities,
                      const CavityCutParameters& parameters)
{
  ArtificialCut out;
  out.cavities = cavities;
  std::vector<int> owner(cloud.size(), -1);
  const pcl::Indices finite = finiteIndices(cloud);
  if (finite.size() >= 2 && !cavities.empty()) {
    const auto shared = cloud.makeShared();
    const auto search = makeSearch<pcl::PointNormal>(shared, finite);
    double link = parameters.link_distance;
    if (!(link > 0.0))
      link = 1.5 * estimateAmd(cloud, finite, *search);
    pcl::Indices nn;
    std::vector<float> d2;
    for (std::size_t k = 0; k < out.cavities.size(); ++k) {
      ArtificialCavity& cav = out.cavities[k];
      cav.points = 0;
      pcl::PointNormal q;
      q.getVector3fMap() = cav.centre.cast<float>();
      if (search->nearestKSearch(q, 1, nn, d2) < 1)
        continue;
      const std::size_t seed = static_cast<std::size_t>(nn[0]);
      cav.centre = positionOf(cloud[seed]);
      cav.normal.normalize();
      cav.axis = (cav.axis - cav.axis.dot(cav.normal) * cav.normal);
      cav.axis = cav.axis.norm() > 1e-9 ? cav.axis.normalized() : tangentAxis(cav.normal);
      const Eigen::Vector3d side = cav.normal.cross(cav.axis);
      const auto accepts = [&](std::size_t j) {
        const pcl::PointNormal& p = cloud[j];
        if (!hasUsableNormal(p) || normalOf(p).normalized().dot(cav.normal) <= parameters.centre_agreement)
          return false;
        const Eigen::Vector3d d = positionOf(p) - cav.centre;
        return cav.contains(d.dot(cav.axis), d.dot(side));
      };
      if (owner[seed] >= 0 || !accepts(seed))
        continue;
      const int mark = static_cast<int>(k);
      std::deque<std::size_t> queue{seed};
      owner[seed] = mark;
      while (!queue.empty()) {
        const std::size_t i = queue.front();
        queue.pop_front();
        ++cav.points;
        const Eigen::Vector3d ni = normalOf(cloud[i]).normalized();
        search->radiusSearch(cloud[i], link, nn, d2);
        for (pcl::index_t jj : nn) {
          const std::size_t j = static_cast<std::size_t>(jj);
          if (owner[j] >= 0 || !accepts(j) || normalOf(cloud[j]).normalized().dot(ni) < parameters.neighbour_agreement)
            continue;
          owner[j] = mark;
          queue.push_back(j);
        }
      }
    }
  }
  out.point_cavity.assign(cloud.size(), -1);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (owner[i] < 0)
      out.kept.push_back(cloud[i]);
    else {
      out.removed.push_back(cloud[i]);
      out.point_cavity[i] = out.cavities[static_cast<std::size_t>(owner[i])].id;
      out.removed_cavity.push_back(out.point_cavity[i]);
    }
  }
  return out;
}

std::vector<ArtificialCavity>
randomArtificialCavities(const pcl::PointCloud<pcl::PointNormal>& cloud, const RandomCavityOptions& options)
{
  std::vector<ArtificialCavity> out;
  if (cloud.empty() || options.shapes.empty())
    return out;
  SplitMix64 random(options.seed);
  const std::size_t tries = 200 * options.count + 100;
  for (std::size_t t = 0; t < tries && out.size() < options.count; ++t) {
    const pcl::PointNormal& p = cloud[random.below(cloud.size())];
    const double radius = options.min_radius + random.uniform() * (options.max_radius - options.min_radius);
    const double ratio = 0.5 + 0.4 * random.uniform();
    const double turn = 2.0 * EIGEN_PI * random.uniform();
    if (!pcl::isFinite(p) || !hasUsableNormal(p))
      continue;
    ArtificialCavity cav;
    cav.id = static_cast<int>(out.size());
    cav.shape = options.shapes[out.size() % options.shapes.size()];
    cav.centre = positionOf(p);
    cav.normal = normalOf(p).normalized();
    const Eigen::Vector3d a = tangentAxis(cav.normal);
    cav.axis = std::cos(turn) * a + std::sin(turn) * cav.normal.cross(a);
    drawShape(cav, radius, ratio * radius, random);
    bool clear = true;
    for (const ArtificialCavity& other : out)
      if ((other.centre - cav.centre).norm() < other.reach() + cav.reach() + options.gap) {
        clear = false;
        break;
      }
    if (clear)
      out.push_back(cav);
  }
  return out;
}

ArtificialCavity
cavityAt(const pcl::PointCloud<pcl::PointNormal>& cloud,
         const Eigen::Vector3d& at,
         CavityShape shape,
         double radius,
         double radius2,
         std::uint64_t seed)
{
  ArtificialCavity cav;
  cav.shape = shape;
  cav.centre = at;
  double best = std::numeric_limits<double>::infinity();
  for (const pcl::PointNormal& p : cloud) {
    if (!pcl::isFinite(p) || !hasUsableNormal(p))
      continue;
    const double d = (positionOf(p) - at).squaredNorm();
    if (d < best) {
      best = d;
      cav.centre = positionOf(p);
      cav.normal = normalOf(p).normalized();
    }
  }
  cav.axis = tangentAxis(cav.normal);
  SplitMix64 random(seed);
  drawShape(cav, radius, radius2 > 0.0 ? radius2 : radius, random);
  return cav;
}

} // namespace crass
