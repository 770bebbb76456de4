#include "demo_scene.h"

#include <crass/assess/synthetic.h>

namespace crass::tools {

Scene
makeScene(const SceneOptions& options)
{
  Scene scene;
  scene.radius = sphereRadiusForSpacing(options.points, 1.0);
  const auto sphere = makeSphere(options.points, scene.radius);
  // Rims at least 12 spacings apart, beyond d_maxExtnd (10 AMD), so no two cavities
  // can merge into one polyline.
  scene.cavities = randomDiscCavities(sphere, options.cavities, options.min_radius,
                                      options.max_radius, 12.0, options.seed);
  CutResult cut = cutCavities(sphere, scene.cavities);
  scene.cut = cut.kept.makeShared();
  scene.removed = std::move(cut.removed);
  return scene;
}

} // namespace crass::tools
