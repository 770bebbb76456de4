#include "demo_scene.h"

#include <crass/assess/synthetic.h>
#include <crass/assess/synthetic_body.h>
#include <crass/core/average_minimum_distance.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <cmath>
#include <stdexcept>

namespace crass::tools {

namespace {
/// Mean nearest-neighbour distance of a sample of the surface points.
double
spacingOf(const pcl::PointCloud<pcl::PointNormal>& surface)
{
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(surface.makeShared());
  std::vector<double> nearest;
  pcl::Indices nn(2);
  std::vector<float> d2(2);
  for (std::size_t i : sampleIndices(surface.size(), 2000, 1))
    if (tree.nearestKSearch(surface[i], 2, nn, d2) == 2)
      nearest.push_back(std::sqrt(double(d2[1])));
  return averageMinimumDistance(nearest);
}
} // namespace

Scene
makeScene(const SceneOptions& options)
{
  Scene scene;
  pcl::PointCloud<pcl::PointNormal> surface;
  if (options.shape == "sphere") {
    scene.radius = sphereRadiusForSpacing(options.points, 1.0);
    surface = makeSphere(options.points, scene.radius);
  }
  else if (options.shape == "body") {
    BodyParameters body;
    body.points = options.points;
    body.seed = options.seed;
    surface = makeBody(body);
    scene.spacing = spacingOf(surface);
  }
  else
    throw std::invalid_argument("unknown shape '" + options.shape + "' (sphere or body)");
  // Rims at least 12 spacings apart, beyond d_maxExtnd (10 AMD), so no two cavities
  // can merge into one polyline.
  const double d = scene.spacing;
  scene.cavities = randomDiscCavities(surface, options.cavities, options.min_radius * d, options.max_radius * d,
                                      12.0 * d, options.seed);
  CutResult cut = cutCavities(surface, scene.cavities);
  scene.cut = cut.kept.makeShared();
  scene.removed = std::move(cut.removed);
  return scene;
}

} // namespace crass::tools
