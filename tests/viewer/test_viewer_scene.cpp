// The scene. Rendering tests ([display]) need an X display (Debian's VTK 9.1 renders
// through GLX even offscreen): CTest runs them through with_display.sh, which starts
// Xvfb when there is no DISPLAY; without any display they pass with a warning.

#include "viewer_fixture.h"

#include <crass/viewer/cavity_labels.h>
#include <crass/viewer/colour_map.h>
#include <crass/viewer/palette.h>
#include <crass/viewer/viewer_scene.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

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

/// The demo's files with these maps.
crass::ViewerData
loadDemo(const std::string& maps)
{
  const crass::test::DemoFiles& demo = crass::test::demoFiles();
  crass::ViewerInputs in;
  in.cloud = demo.scan;
  in.maps = maps;
  in.report = demo.report;
  in.filled = demo.filled;
  in.truth = demo.truth;
  return crass::loadViewerData(in);
}

/// With the maps crass writes.
const crass::ViewerData&
demoData()
{
  static const crass::ViewerData data = loadDemo(crass::test::demoFiles().maps);
  return data;
}

/// With the robust test's maps too (see demoRobustMaps).
const crass::ViewerData&
robustData()
{
  static const crass::ViewerData data = loadDemo(crass::test::demoRobustMaps().path);
  return data;
}

const crass::Rgb kBackground{82, 87, 110}; // the scene's background (0.32, 0.34, 0.43)

bool
isBackground(const crass::Rgb& c)
{
  return std::abs(c.r - kBackground.r) <= 2 && std::abs(c.g - kBackground.g) <= 2 && std::abs(c.b - kBackground.b) <= 2;
}

/// Scene options for an image of this size.
crass::SceneOptions
sized(int width, int height)
{
  crass::SceneOptions options;
  options.width = width;
  options.height = height;
  return options;
}

/// Renders `scene` into `path` and counts the pixels that are not background.
std::size_t
foregroundPixels(crass::ViewerScene& scene, const std::string& path)
{
  scene.writeScreenshot(path);
  const Image image = readPng(path);
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      n += !isBackground(image.at(x, y));
  return n;
}

double
colourDistance(const crass::Rgb& a, const crass::Rgb& b)
{
  const double dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
  return std::sqrt(dr * dr + dg * dg + db * db);
}

/// The pixel of every point `wanted` (by index) that faces the camera and lies on the
/// image away from its edges and the bar or legend on the right.
template <typename Wanted>
std::vector<crass::Rgb>
pixelsOfPoints(const crass::ViewerScene& scene, const crass::ViewerData& data, const Image& image, Wanted wanted)
{
  std::vector<crass::Rgb> out;
  const Eigen::Vector3d eye = scene.camera().position;
  for (std::size_t i = 0; i < data.cloud->size(); ++i) {
    if (!wanted(i))
      continue;
    const pcl::PointNormal& p = data.cloud->at(i);
    const Eigen::Vector3d position = p.getVector3fMap().cast<double>();
    if (p.getNormalVector3fMap().cast<double>().dot((eye - position).normalized()) < 0.5)
      continue;
    const Eigen::Vector3d d = scene.worldToDisplay(position);
    const int x = int(std::lround(d.x())), y = int(std::lround(d.y()));
    if (x < 2 || y < 2 || x >= image.width - 2 || y >= image.height - 2 || x > 0.8 * image.width)
      continue;
    out.push_back(image.at(x, y));
  }
  return out;
}

double
meanLightness(const std::vector<crass::Rgb>& pixels)
{
  double sum = 0.0;
  for (const crass::Rgb& p : pixels)
    sum += crass::lightness(p);
  return pixels.empty() ? 0.0 : sum / double(pixels.size());
}

double
meanRed(const std::vector<crass::Rgb>& pixels)
{
  double sum = 0.0;
  for (const crass::Rgb& p : pixels)
    sum += p.r;
  return pixels.empty() ? 0.0 : sum / double(pixels.size());
}

} // namespace

TEST_CASE("a wedge-angle screenshot shows the map where the points are", "[display][screenshot]")
{
  if (!haveDisplay())
    return;
  const crass::ViewerData& data = demoData();
  crass::SceneOptions options = sized(640, 480);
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
  INFO("foreground " << foreground << ", dark " << dark << ", red/white " << bright_red);
  CHECK(foreground > total / 3);
  CHECK(dark > total / 20);
  CHECK(bright_red > 100);

  // Where the map says boundary (the rim of the framed cavity) the pixels are brighter
  // and redder than where it says regular surface (points off the boundary with
  // alpha_max in the lowest quarter of the range), on points facing the camera.
  const crass::ScalarRange range = scene.alphaRange();
  CHECK((scene.camera().focal_point - framed->centre).norm() < 1e-9);
  const auto high = pixelsOfPoints(scene, data, image, [&](std::size_t i) { return data.cavity[i] == id; });
  const auto low = pixelsOfPoints(scene, data, image, [&](std::size_t i) {
    return !data.boundary[i] && crass::normaliseScalar(data.alpha_max[i], range) <= 0.25;
  });
  const auto high_matching = std::count_if(high.begin(), high.end(), [](const crass::Rgb& c) { return c.r > 150; });
  INFO("high " << high.size() << " low " << low.size());
  REQUIRE(high.size() >= 5);
  REQUIRE(low.size() >= 100);
  CHECK(meanLightness(high) > meanLightness(low) + 0.2);
  CHECK(meanRed(high) > meanRed(low) + 60.0);
  CHECK(std::size_t(high_matching) >= high.size() * 3 / 4);

  // Picking at a rim pixel finds a point near the one drawn there.
  bool picked = false;
  for (pcl::index_t i : framed->points) {
    const Eigen::Vector3d position = data.cloud->at(std::size_t(i)).getVector3fMap().cast<double>();
    const Eigen::Vector3d d = scene.worldToDisplay(position);
    if (d.x() < 0 || d.y() < 0 || d.x() >= 0.8 * image.width || d.y() >= image.height)
      continue;
    const crass::PickResult r = scene.pick(int(std::lround(d.x())), int(std::lround(d.y())));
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
  crass::SceneOptions options = sized(320, 240);
  crass::ViewerScene scene(data, options);
  const crass::LayerSet defaults = crass::ViewerScene::defaultLayers(data, false);
  CHECK(scene.layers().describe() == defaults.describe());
  CHECK(defaults.has(crass::Layer::Alpha));
  CHECK(!defaults.has(crass::Layer::Help));
  CHECK(crass::ViewerScene::defaultLayers(data, true).has(crass::Layer::Help));

  crass::test::TempDir dir;
  const auto foreground = [&](const std::string& name) { return foregroundPixels(scene, dir.file(name)); };
  const std::size_t with_map = foreground("a.png");
  CHECK(!scene.pick(0, 0).found);    // a corner of the background (front view of the sphere)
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
  CHECK_THROWS_AS(scene.setCamera(crass::parseCamera("cavity:999")), std::invalid_argument);
  CHECK_THROWS_AS(scene.writeScreenshot(dir.file("no/such/dir/x.png")), crass::IoError);
}

TEST_CASE("a scene refuses data whose maps do not fit the cloud", "[scene]")
{
  // Refused before any VTK object is made, so no display is needed.
  crass::ViewerData data = demoData();
  crass::SceneOptions options;
  CHECK_THROWS_AS(crass::ViewerScene(crass::ViewerData(), options), std::invalid_argument);
  data.alpha_max.pop_back();
  CHECK_THROWS_AS(crass::ViewerScene(data, options), std::invalid_argument);
  data = demoData();
  data.cavities.front().points.push_back(pcl::index_t(data.cloud->size()));
  CHECK_THROWS_AS(crass::ViewerScene(data, options), std::invalid_argument);
  data = demoData();
  data.patch_cavity.clear();
  CHECK_THROWS_AS(crass::ViewerScene(data, options), std::invalid_argument);
  // The optional maps: absent, or one entry per point.
  data = robustData();
  data.strength.pop_back();
  CHECK_THROWS_AS(crass::ViewerScene(data, options), std::invalid_argument);
  data = robustData();
  data.empty_circle.push_back(1.0f);
  CHECK_THROWS_AS(crass::ViewerScene(data, options), std::invalid_argument);
}

TEST_CASE("the robust test's layers: strength in its categories, the empty-circle "
          "and spacing maps",
          "[display][screenshot]")
{
  if (!haveDisplay())
    return;
  const crass::ViewerData& data = robustData();
  REQUIRE(!data.strength.empty());
  crass::SceneOptions options = sized(640, 480);
  crass::ViewerScene scene(data, options);
  crass::test::TempDir dir;

  // Strength, framing the largest filled cavity: its rim (strong) in the strong
  // colour, the surface away from any boundary (none) in the none colour.
  const crass::ViewerCavity* framed = nullptr;
  for (const crass::ViewerCavity& c : data.cavities)
    if (c.filled() && (!framed || c.points.size() > framed->points.size()))
      framed = &c;
  REQUIRE(framed);
  const int id = framed->report.id;
  crass::LayerSet layers;
  layers.set(crass::Layer::Strength, true);
  scene.setLayers(layers);
  scene.setCamera(crass::parseCamera("cavity:" + std::to_string(id)));
  scene.writeScreenshot(dir.file("strength.png"));
  Image image = readPng(dir.file("strength.png"));
  const auto in_framed = [&](std::size_t i) { return data.cavity[i] == id; };
  const auto strong = pixelsOfPoints(scene, data, image, in_framed);
  const auto none = pixelsOfPoints(scene, data, image, [&](std::size_t i) { return data.strength[i] == 0; });
  INFO("strong " << strong.size() << ", none " << none.size());
  REQUIRE(strong.size() >= 5);
  REQUIRE(none.size() >= 100);
  const auto near = [](const std::vector<crass::Rgb>& pixels, const crass::Rgb& c) {
    std::size_t n = 0;
    for (const crass::Rgb& p : pixels)
      n += colourDistance(p, c) < 50.0;
    return n;
  };
  CHECK(near(strong, crass::kStrengthStrongColour) >= strong.size() * 3 / 4);
  CHECK(near(none, crass::kStrengthNoneColour) >= none.size() * 9 / 10);
  CHECK(near(none, crass::kStrengthStrongColour) == 0);

  // The empty-circle map (here 2 alpha_max / pi): the rim brighter than the surface.
  layers.set(crass::Layer::Circle, true);
  scene.setLayers(layers);
  CHECK(!scene.layers().has(crass::Layer::Strength));
  const crass::ScalarRange circle = scene.mapRange(crass::Layer::Circle);
  CHECK(circle.min == Approx(crass::finiteRange(data.empty_circle).min));
  CHECK(circle.max == Approx(crass::finiteRange(data.empty_circle).max));
  scene.writeScreenshot(dir.file("circle.png"));
  image = readPng(dir.file("circle.png"));
  const auto rim = pixelsOfPoints(scene, data, image, in_framed);
  const auto surface = pixelsOfPoints(scene, data, image, [&](std::size_t i) {
    return !data.boundary[i] && crass::normaliseScalar(data.empty_circle[i], circle) <= 0.25;
  });
  REQUIRE(rim.size() >= 5);
  REQUIRE(surface.size() >= 100);
  CHECK(meanLightness(rim) > meanLightness(surface) + 0.2);

  // The spacing map rises with x: from the front (+x to the right) the left of the
  // sphere is darker than its right.
  layers.set(crass::Layer::Spacing, true);
  scene.setLayers(layers);
  scene.setCamera(crass::parseCamera("front"));
  scene.writeScreenshot(dir.file("spacing.png"));
  image = readPng(dir.file("spacing.png"));
  float lo = INFINITY, hi = -INFINITY;
  for (const pcl::PointNormal& p : *data.cloud) {
    lo = std::min(lo, p.x);
    hi = std::max(hi, p.x);
  }
  const auto left = pixelsOfPoints(scene, data, image,
                                   [&](std::size_t i) { return data.cloud->at(i).x < lo + 0.3f * (hi - lo); });
  const auto right = pixelsOfPoints(scene, data, image,
                                    [&](std::size_t i) { return data.cloud->at(i).x > hi - 0.3f * (hi - lo); });
  INFO("left " << left.size() << ", right " << right.size());
  REQUIRE(left.size() > 500);
  REQUIRE(right.size() > 500);
  CHECK(meanLightness(right) > meanLightness(left) + 0.2);

  // A fixed range is kept.
  options.spacing_range = crass::ScalarRange{0.0, 10.0};
  crass::ViewerScene fixed(data, options);
  CHECK(fixed.mapRange(crass::Layer::Spacing).max == 10.0);
  CHECK(!fixed.mapRange(crass::Layer::Cavities).valid());
}

TEST_CASE("labels: filled ones by default, the selected cavity, all or none on demand", "[display][screenshot]")
{
  if (!haveDisplay())
    return;
  // The robust test fills every cavity of the demo sphere; skip the last one here so
  // there is a skipped cavity to label.
  crass::ViewerData data = robustData();
  REQUIRE(data.cavities.size() >= 2);
  data.cavities.back().report.status = crass::CavityStatus::Open;
  std::vector<int> filled, all;
  int skipped = -1;
  for (const crass::ViewerCavity& c : data.cavities) {
    all.push_back(c.report.id);
    if (c.filled())
      filled.push_back(c.report.id);
    else if (skipped < 0)
      skipped = c.report.id;
  }
  REQUIRE(skipped >= 0);
  REQUIRE(!filled.empty());

  crass::SceneOptions options = sized(320, 240);
  crass::ViewerScene scene(data, options); // default layers: cavities and skipped
  CHECK(scene.labelMode() == crass::LabelMode::Filled);
  CHECK(scene.labelledCavities() == filled);
  CHECK(scene.handleKey("l"));
  CHECK(scene.labelMode() == crass::LabelMode::All);
  CHECK(scene.labelledCavities() == all);
  CHECK(scene.handleKey("l"));
  CHECK(scene.labelledCavities().empty());
  CHECK(scene.handleKey("l"));
  CHECK(scene.labelMode() == crass::LabelMode::Filled);

  // Framing a skipped cavity labels it; leaving it takes the label away again.
  scene.setCamera(crass::parseCamera("cavity:" + std::to_string(skipped)));
  const std::vector<int> with_skipped = crass::labelledCavities(data, crass::LabelMode::Filled, {skipped});
  CHECK(with_skipped.size() == filled.size() + 1);
  CHECK(scene.labelledCavities() == with_skipped);
  scene.setCamera(crass::parseCamera("bottom"));
  CHECK(scene.labelledCavities() == filled);

  // A hidden layer hides its labels, in any mode.
  scene.setLabelMode(crass::LabelMode::All);
  crass::LayerSet layers = scene.layers();
  layers.set(crass::Layer::Skipped, false);
  scene.setLayers(layers);
  CHECK(scene.labelledCavities() == filled);
  layers.set(crass::Layer::Cavities, false);
  scene.setLayers(layers);
  CHECK(scene.labelledCavities().empty());

  // The option's mode is the scene's at start.
  options.labels = crass::LabelMode::None;
  CHECK(crass::ViewerScene(data, options).labelledCavities().empty());
}

TEST_CASE("the bottom view renders the scan from below", "[display][screenshot]")
{
  if (!haveDisplay())
    return;
  const crass::ViewerData& data = robustData();
  crass::SceneOptions options = sized(320, 240);
  crass::ViewerScene scene(data, options);
  scene.setCamera(crass::parseCamera("bottom"));
  const crass::CameraPose pose = scene.camera();
  const Eigen::Vector3d look = (pose.focal_point - pose.position).normalized();
  CHECK(look.dot(Eigen::Vector3d::UnitY()) == Approx(1.0));
  // The lowest point of the sphere is the nearest to the camera and in the middle.
  std::size_t lowest = 0;
  for (std::size_t i = 0; i < data.cloud->size(); ++i)
    if (data.cloud->at(i).y < data.cloud->at(lowest).y)
      lowest = i;
  const Eigen::Vector3d d = scene.worldToDisplay(data.cloud->at(lowest).getVector3fMap().cast<double>());
  CHECK(std::abs(d.x() - 160.0) < 30.0);
  CHECK(std::abs(d.y() - 120.0) < 30.0);
  crass::test::TempDir dir;
  CHECK(foregroundPixels(scene, dir.file("bottom.png")) > std::size_t(320 * 240) / 8);
  // The 'v' cycle reaches it after top.
  for (int k = 0; k < 5; ++k)
    scene.handleKey("v");
  const crass::CameraPose cycled = scene.camera();
  CHECK((cycled.focal_point - cycled.position).normalized().y() == Approx(1.0));
}
