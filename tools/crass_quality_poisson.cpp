#include "crass_quality_poisson.h"
#include "crass_quality_spacer.h"

#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <pcl/surface/poisson.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace crass::quality {

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

/// The hole of one cavity: its axis, reach and slab, in cloud units.
struct HoleRegion {
  Eigen::Vector3d centre, normal;
  double radius = 0.0, slab = 0.0;

  bool
  contains(const Eigen::Vector3d& p, double grow = 0.0) const
  {
    const Eigen::Vector3d d = p - centre;
    const double h = d.dot(normal);
    return std::abs(h) <= slab + grow && (d - h * normal).norm() <= radius + grow;
  }
};

} // namespace

PoissonFill
poissonFill(const Cloud& kept,
            const std::vector<ArtificialCavity>& cavities,
            double amd,
            const PoissonParameters& parameters)
{
  const auto started = std::chrono::steady_clock::now();
  PoissonFill out;
  const pcl::Indices finite = finiteIndices(kept);
  if (finite.empty() || !(amd > 0.0))
    return out;
  const Cloud::ConstPtr shared = kept.makeShared();
  const auto search = makeSearch<pcl::PointNormal>(shared, finite);
  const double spacing = parameters.spacing * amd;
  Spacer spacer(spacing);
  // The kept points near the holes seed the spacer: most samples over the scan are
  // turned down by it before the (slower) search for the nearest kept point.
  pcl::Indices nn;
  std::vector<float> d2;
  for (const ArtificialCavity& c : cavities) {
    pcl::PointNormal centre;
    centre.getVector3fMap() = c.centre.cast<float>();
    search->radiusSearch(centre, c.reach() + (parameters.region_margin + 2.0 * parameters.spacing) * amd, nn, d2);
    for (pcl::index_t i : nn)
      spacer.insert(positionOf(kept[std::size_t(i)]));
  }

  for (const ArtificialCavity& c : cavities) {
    pcl::PointNormal centre;
    centre.getVector3fMap() = c.centre.cast<float>();
    search->radiusSearch(centre, c.reach() + parameters.crop_margin * amd, nn, d2);
    Cloud::Ptr crop(new Cloud);
    for (pcl::index_t i : nn)
      if (hasUsableNormal(kept[std::size_t(i)]))
        crop->push_back(kept[std::size_t(i)]);
    if (crop->size() < parameters.min_crop_points) {
      ++out.skipped;
      continue;
    }
    int depth = parameters.depth;
    if (parameters.scan_extent > 0.0) {
      Eigen::AlignedBox3d box;
      for (const pcl::PointNormal& q : *crop)
        box.extend(positionOf(q));
      const double extent = box.sizes().maxCoeff();
      const double finer = std::log2(parameters.scan_extent / std::max(extent, 1e-30));
      depth = std::clamp(static_cast<int>(std::ceil(parameters.depth - finer - 1e-9)), std::min(6, parameters.depth),
                         parameters.depth);
    }
    pcl::Poisson<pcl::PointNormal> poisson;
    poisson.setDepth(depth);
    poisson.setPointWeight(parameters.point_weight);
    poisson.setSamplesPerNode(parameters.samples_per_node);
    poisson.setThreads(std::max(1, parameters.threads));
    poisson.setInputCloud(crop);
    Cloud mesh_points;
    std::vector<pcl::Vertices> polygons;
    poisson.reconstruct(mesh_points, polygons);
    if (polygons.empty()) {
      ++out.skipped;
      continue;
    }
    ++out.reconstructed;
    out.crop_depth_min = out.reconstructed == 1 ? depth : std::min(out.crop_depth_min, depth);
    out.crop_depth_max = out.reconstructed == 1 ? depth : std::max(out.crop_depth_max, depth);
    out.triangles += polygons.size();

    HoleRegion region;
    region.centre = c.centre;
    region.normal = c.normal.normalized();
    region.radius = c.reach() + parameters.region_margin * amd;
    region.slab = std::max(parameters.slab * amd, 0.5 * c.reach());
    // Adds `p` when no kept point lies within the spacing (the seeded spacer only
    // knows the kept points near the cavity's centre).
    const auto add = [&](const Eigen::Vector3d& p, Eigen::Vector3d n) {
      pcl::PointNormal q;
      q.getVector3fMap() = p.cast<float>();
      if (search->nearestKSearch(q, 1, nn, d2) <= 0 || double(d2[0]) < spacing * spacing)
        return false;
      const pcl::PointNormal& near = kept[std::size_t(nn[0])];
      if (hasUsableNormal(near) && n.dot(normalOf(near)) < 0.0)
        n = -n;
      q.getNormalVector3fMap() = n.cast<float>();
      out.points.push_back(q);
      out.cavity.push_back(c.id);
      return true;
    };

    if (parameters.vertices) {
      // Each vertex's normal: the area-weighted mean of its triangles'.
      std::vector<Eigen::Vector3d> normal(mesh_points.size(), Eigen::Vector3d::Zero());
      for (const pcl::Vertices& t : polygons)
        for (std::size_t k = 0; k + 2 < t.vertices.size(); ++k) {
          const Eigen::Vector3d a = positionOf(mesh_points[t.vertices[0]]),
                                b = positionOf(mesh_points[t.vertices[k + 1]]),
                                e = positionOf(mesh_points[t.vertices[k + 2]]);
          const Eigen::Vector3d n = (b - a).cross(e - a);
          for (std::uint32_t v : {t.vertices[0], t.vertices[k + 1], t.vertices[k + 2]})
            normal[v] += n;
        }
      for (std::size_t v = 0; v < mesh_points.size(); ++v) {
        const Eigen::Vector3d p = positionOf(mesh_points[v]);
        if (region.contains(p) && normal[v].norm() > 0.0)
          add(p, normal[v].normalized());
      }
      continue;
    }
    // Triangles sampled on a barycentric grid at a quarter of the spacing, thinned.
    const double step = 0.25 * spacing;
    for (const pcl::Vertices& t : polygons)
      for (std::size_t k = 0; k + 2 < t.vertices.size(); ++k) {
        const Eigen::Vector3d a = positionOf(mesh_points[t.vertices[0]]),
                              b = positionOf(mesh_points[t.vertices[k + 1]]),
                              e = positionOf(mesh_points[t.vertices[k + 2]]);
        const double edge = std::max({(b - a).norm(), (e - b).norm(), (a - e).norm()});
        if (!region.contains((a + b + e) / 3.0, edge))
          continue;
        const Eigen::Vector3d n = (b - a).cross(e - a);
        if (!(n.norm() > 0.0))
          continue;
        const int parts = std::max(1, static_cast<int>(std::ceil(edge / step)));
        for (int i = 0; i <= parts; ++i)
          for (int j = 0; i + j <= parts; ++j) {
            const double u = double(i) / parts, v = double(j) / parts;
            const Eigen::Vector3d p = a + u * (b - a) + v * (e - a);
            if (region.contains(p) && spacer.clear(p) && add(p, n.normalized()))
              spacer.insert(p);
          }
      }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

} // namespace crass::quality
