// crass-view: the viewer of boundary and wedge-angle maps, cavities and patches.
// Exit status: 0 ok, 1 bad input / failed run / no display, 2 usage or configuration
// error.

#include <crass/viewer/viewer_options.h>
#include <crass/viewer/viewer_scene.h>

#include <crass/io/atomic_file.h>
#include <crass/pipeline/config.h>
#include <crass/pipeline/errors.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

int
fail(const std::string& message, int status)
{
  std::fprintf(stderr, "crass-view: %s\n", message.c_str());
  return status;
}

int
run(const crass::ViewerOptions& o)
{
  crass::ViewerData data;
  if (o.pipelineMode()) {
    const crass::PipelineConfig config = o.config.empty() ? crass::parseConfig(crass::defaultConfigText(),
                                                                               "built-in default", o.sets)
                                                          : crass::loadConfig(o.config, o.sets);
    data = crass::runViewerPipeline(o.cloud, config, o.threads, [&](const std::string& stage, double s) {
      std::fprintf(stderr, "crass-view: %s: %s %.2f s\n", o.cloud.c_str(), stage.c_str(), s);
    });
    if (!o.filled.empty())
      crass::loadFilledCloud(data, o.filled);
    if (!o.truth.empty())
      crass::loadTruthCloud(data, o.truth);
  }
  else {
    crass::ViewerInputs in;
    in.cloud = o.cloud;
    in.maps = o.maps;
    in.report = o.report;
    in.filled = o.filled;
    in.truth = o.truth;
    data = crass::loadViewerData(in);
  }
  for (const std::string& note : data.notes)
    std::fprintf(stderr, "crass-view: note: %s\n", note.c_str());

  if (o.camera && o.camera->preset == crass::CameraPreset::Cavity && !data.findCavity(o.camera->cavity)) {
    std::string ids = " (there are no cavities)";
    if (!data.cavities.empty())
      ids = " (ids " + std::to_string(data.cavities.front().report.id) + "-" +
            std::to_string(data.cavities.back().report.id) + ")";
    return fail("--camera: no cavity " + std::to_string(o.camera->cavity) + ids, 2);
  }

  std::string why;
  if (!crass::displayAvailable(&why))
    return fail(why, 1);

  crass::SceneOptions scene_options;
  const bool screenshot = !o.screenshot.empty();
  scene_options.width = o.width > 0 ? o.width : (screenshot ? 800 : 1024);
  scene_options.height = o.height > 0 ? o.height : (screenshot ? 600 : 768);
  scene_options.up_axis = o.up_axis;
  scene_options.point_size = o.point_size;
  scene_options.alpha_range = o.alpha_range;
  scene_options.offset_range = o.offset_range;
  scene_options.circle_range = o.circle_range;
  scene_options.spacing_range = o.spacing_range;
  scene_options.labels = o.labels;
  scene_options.offscreen = screenshot;
  crass::ViewerScene scene(data, scene_options);
  if (!o.layers.empty()) {
    crass::LayerSet layers;
    for (crass::Layer layer : o.layers)
      layers.set(layer, true);
    scene.setLayers(layers);
  }
  if (o.camera) {
    try {
      scene.setCamera(*o.camera);
    }
    catch (const std::invalid_argument& e) {
      return fail(std::string("--camera: ") + e.what(), 2);
    }
  }
  if (screenshot) {
    scene.writeScreenshot(o.screenshot);
    std::fprintf(stderr, "crass-view: wrote %s (%dx%d, layers %s)\n", o.screenshot.c_str(), scene_options.width,
                 scene_options.height, scene.layers().describe().c_str());
    return 0;
  }
  scene.interact();
  return 0;
}

} // namespace

int
main(int argc, char** argv)
{
  crass::ViewerOptions options;
  try {
    options = crass::parseViewerOptions(std::vector<std::string>(argv + 1, argv + argc));
  }
  catch (const crass::UsageError& e) {
    std::fprintf(stderr, "crass-view: %s\n%s", e.what(), "usage: crass-view CLOUD [options]; crass-view --help\n");
    return 2;
  }
  if (options.help) {
    std::fputs(crass::viewerUsage().c_str(), stdout);
    return 0;
  }
  try {
    return run(options);
  }
  catch (const crass::ConfigError& e) {
    return fail(e.what(), 2);
  }
  catch (const crass::IoError& e) {
    return fail(e.what(), 1);
  }
  catch (const crass::RunError& e) {
    return fail(e.what(), 1);
  }
  catch (const std::exception& e) {
    return fail(options.cloud + ": " + e.what(), 1);
  }
}
