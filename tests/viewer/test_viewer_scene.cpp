// The scene. Rendering tests ([display]) need an X display (Debian's VTK 9.1 renders
// through GLX even offscreen): CTest runs them through with_display.sh, which starts
// Xvfb when there is no DISPLAY; without any display they pass with a warning.

#include "viewer_fixture.h"

#include <crass/viewer/colour_map.h>
#include <crass/viewer/viewer_scene.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

namespace {

struct Image {
  int width = 0, height = 0, components = 0;
  vtkSmartPointer<vtkImageData> data;

  crass::Rgb
  at(int x, int y) const
  {
    const auto* p = static_cast<const unsigned char*>(data->GetScalarPointer(x, y, 0));
    return {p[0], p[1], p[2]};
  }
};

Image
readPng(const std::string& path)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  Image image;
  image.data = reader->GetOutput();
  int dims[3];
  image.data->GetDimensions(dims);
  image.width = dims[0];
  image.height = dims[1];
  image.components = image.data->GetNumberOfScalarComponents();
  return image;
}

bool
haveDisplay()
{
  std::string why;
  if (crass::displayAvailable(&why))
    return true;
  WARN("rendering test skipped: " << why);
  return false;
}

const crass::ViewerData&
demoData()
{
  static const crass::ViewerData data = [] {
    const crass::test::DemoFiles& demo = crass::test::demoFiles();
    crass::ViewerInputs in;
    in.cloud = demo.scan;
    in.maps = demo.maps;
    in.report = demo.report;
    in.filled = demo.filled;
    in.truth = demo.truth;
    return crass::loadViewerData(in);
  }();
  return data;
}

const crass::Rgb kBackground{82, 87, 110}; // the scene's background (0.32, 0.34, 0.43)

bool
isBackground(const crass::Rgb& c)
{
  return std::abs(c.r - kBackground.r) <= 2 && std::abs(c.g - kBackground.g) <= 2 &&
         std::abs(c.b - kBackground.b) <= 2;
}

} // namespace

TEST_CASE("a wedge-angle screenshot shows the map where the points are",
          "[display][screenshot]")
{
  if (!haveDisplay())
    return;
  const crass::ViewerData& data = demoData();
  crass::SceneOptions options;
  options.width = 640;
  options.height = 480;
  crass::ViewerScene scene(data, options);
  crass::LayerSet layers;
  layers.set(crass::Layer::Alpha, true);
  scene.setLayers(layers);
  // Frame the largest filled cavity (the sphere's lattice also gives small "covered"
  // ones at its poles).
  const crass::ViewerCavity* framed = nullptr;
  for (const crass::ViewerCavity& c : data.cavities)
    if (c.filled() && (!framed || c.points.size() > framed->points.size()))
      framed = &c;
  REQUIRE(framed);
  const int id = framed->report.id;
  scene.setCamera(crass::parseCamera("cavity:" + std::to_string(id)));

  crass::test::TempDir dir;
  const std::string png = dir.file("alpha.png");
  scene.writeScreenshot(png);
  // Written atomically: the PNG and nothing else.
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    files += entry.is_regular_file();
  CHECK(files == 1);

  const Image image = readPng(png);
  REQUIRE(image.width == 640);
  REQUIRE(image.height == 480);
  REQUIRE(image.components >= 3);

  // Not blank; dark pixels (the regular surface) and red or white ones (the rim).
  std::size_t foreground = 0, dark = 0, bright_red = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const crass::Rgb c = image.at(x, y);
      if (isBackground(c))
        continue;
      ++foreground;
      dark += crass::lightness(c) < 0.2;
      bright_red += c.r > 200 && c.r >= c.g;
    }
  const std::size_t total = std::size_t(image.width) * image.height;
  INFO("foreground " << foreground << ", dark " << dark << ", red/white "
                     << bright_red);
  CHECK(foreground > total / 3);
  CHECK(dark > total / 20);
  CHECK(bright_red > 100);

  // Where the map says boundary (the rim of the framed cavity) the pixels are brighter
  // and redder than where it says regular surface (points off the boundary with
  // alpha_max in the lowest quarter of the range), on points facing the camera.
  const crass::ScalarRange range = scene.alphaRange();
  const Eigen::Vector3d eye = scene.camera().position;
  CHECK((scene.camera().focal_point - framed->centre).norm() < 1e-9);
  double high_light = 0.0, low_light = 0.0, high_red = 0.0, low_red = 0.0;
  std::size_t high = 0, low = 0, high_matching = 0;
  for (std::size_t i = 0; i < data.cloud->size(); ++i) {
    const float alpha = data.alpha_max[i];
    const double t = crass::normaliseScalar(alpha, range);
    const bool is_high = data.cavity[i] == id, is_low = !data.boundary[i] && t <= 0.25;
    if (!is_high && !is_low)
      continue;

    const pcl::PointNormal& p = data.cloud->at(i);
    const Eigen::Vector3d position = p.getVector3fMap().cast<double>();
    if (p.getNormalVector3fMap().cast<double>().dot((eye - position).normalized()) <
        0.5)
      continue;
    const Eigen::Vector3d d = scene.worldToDisplay(position);
    const int x = int(std::lround(d.x())), y = int(std::lround(d.y()));
    if (x < 2 || y < 2 || x >= image.width - 2 || y >= image.height - 2 ||
        x > 0.8 * image.width)
      continue; // off screen, or under the scalar bar
    const crass::Rgb c = image.at(x, y);
    if (is_high) {
      high_light += crass::lightness(c);
      high_red += c.r;
      high_matching += c.r > 150;
      ++high;
    }
    else {
      low_light += crass::lightness(c);
      low_red += c.r;
      ++low;
    }
  }
  INFO("high " << high << " low " << low);
  REQUIRE(high >= 5);
  REQUIRE(low >= 100);
  CHECK(high_light / high > low_light / low + 0.2);
  CHECK(high_red / high > low_red / low + 60.0);
  CHECK(high_matching >= high * 3 / 4);

  // Picking at a rim pixel finds a point near the one drawn there.
  bool picked = false;
  for (pcl::index_t i : framed->points) {
    const Eigen::Vector3d position =
        data.cloud->at(std::size_t(i)).getVector3fMap().cast<double>();
    const Eigen::Vector3d d = scene.worldToDisplay(position);
    if (d.x() < 0 || d.y() < 0 || d.x() >= 0.8 * image.width || d.y() >= image.height)
      continue;
    const crass::PickResult r =
        scene.pick(int(std::lround(d.x())), int(std::lround(d.y())));
    REQUIRE(r.found);
    CHECK((r.position.cast<double>() - position).norm() < 2.0 * data.amd);
    picked = true;
    break;
  }
  CHECK(picked);
}

TEST_CASE("layer keys and views change the rendered image", "[display][screenshot]")
{
  if (!haveDisplay())
    return;
  const crass::ViewerData& data = demoData();
  crass::SceneOptions options;
  options.width = 320;
  options.height = 240;
  crass::ViewerScene scene(data, options);
  const crass::LayerSet defaults = crass::ViewerScene::defaultLayers(data, false);
  CHECK(scene.layers().describe() == defaults.describe());
  CHECK(defaults.has(crass::Layer::Alpha));
  CHECK(!defaults.has(crass::Layer::Help));
  CHECK(crass::ViewerScene::defaultLayers(data, true).has(crass::Layer::Help));

  crass::test::TempDir dir;
  const auto foreground = [&](const std::string& name) {
    scene.writeScreenshot(dir.file(name));
    const Image image = readPng(dir.file(name));
    std::size_t n = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        n += !isBackground(image.at(x, y));
    return n;
  };
  const std::size_t with_map = foreground("a.png");
  CHECK(
      !scene.pick(0, 0).found); // a corner of the background (front view of the sphere)
  CHECK(scene.pick(160, 120).found); // its centre
  CHECK(scene.handleKey("a"));       // hides the map; only the cavity overlays are left
  CHECK(!scene.layers().has(crass::Layer::Alpha));
  const std::size_t without = foreground("b.png");
  CHECK(without < with_map / 4);
  CHECK(scene.handleKey("n")); // the shaded cloud
  CHECK(scene.layers().has(crass::Layer::Cloud));
  CHECK(foreground("c.png") > 2 * without);
  CHECK(scene.handleKey("h"));
  CHECK(scene.layers().has(crass::Layer::Help));
  CHECK(scene.handleKey("v"));
  CHECK(scene.handleKey("bracketright"));
  CHECK(scene.handleKey("plus"));
  CHECK(!scene.handleKey("w"));
  CHECK_THROWS_AS(scene.setCamera(crass::parseCamera("cavity:999")),
                  std::invalid_argument);
  CHECK_THROWS_AS(scene.writeScreenshot(dir.file("no/such/dir/x.png")), crass::IoError);
}

TEST_CASE("a scene refuses data whose maps do not fit the cloud", "[scene]")
{
  // Refused before any VTK object is made, so no display is needed.
  crass::ViewerData data = demoData();
  crass::SceneOptions options;
  CHECK_THROWS_AS(crass::ViewerScene(crass::ViewerData(), options),
                  std::invalid_argument);
  data.alpha_max.pop_back();
  CHECK_THROWS_AS(crass::ViewerScene(data, options), std::invalid_argument);
  data = demoData();
  data.cavities.front().points.push_back(pcl::index_t(data.cloud->size()));
  CHECK_THROWS_AS(crass::ViewerScene(data, options), std::invalid_argument);
  data = demoData();
  data.patch_cavity.clear();
  CHECK_THROWS_AS(crass::ViewerScene(data, options), std::invalid_argument);
}
