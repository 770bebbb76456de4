#include <crass/viewer/viewer_scene.h>

#include <crass/viewer/cavity_labels.h>
#include <crass/viewer/colour_map.h>
#include <crass/viewer/palette.h>

#include <crass/io/atomic_file.h>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVariant.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace crass {

namespace {

constexpr double kViewAngle = 30.0; // VTK's default, degrees
const double kBackground[3] = {0.32, 0.34, 0.43};
const double kCloudColour[3] = {0.86, 0.82, 0.74};
const Rgb kBoundaryColour{0, 220, 255};
const Rgb kTruthColour{60, 230, 110};
const Rgb kPickColour{255, 255, 0};

/// The points `subset` of `cloud` as VTK vertices, with their normals when asked.
vtkSmartPointer<vtkPolyData>
makePolyData(const pcl::PointCloud<pcl::PointNormal>& cloud, const std::vector<std::size_t>& subset, bool with_normals)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(subset.size()));
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetName("normals");
  if (with_normals)
    normals->SetNumberOfTuples(static_cast<vtkIdType>(subset.size()));
  vtkNew<vtkCellArray> vertices;
  vertices->AllocateExact(static_cast<vtkIdType>(subset.size()), static_cast<vtkIdType>(subset.size()));
  for (std::size_t k = 0; k < subset.size(); ++k) {
    const pcl::PointNormal& p = cloud[subset[k]];
    const vtkIdType id = static_cast<vtkIdType>(k);
    points->SetPoint(id, p.x, p.y, p.z);
    if (with_normals) {
      float n[3] = {p.normal_x, p.normal_y, p.normal_z};
      if (!std::isfinite(n[0]) || !std::isfinite(n[1]) || !std::isfinite(n[2]))
        n[0] = n[1] = n[2] = 0.0f;
      normals->SetTypedTuple(id, n);
    }
    vertices->InsertNextCell(1, &id);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(vertices);
  if (with_normals)
    poly->GetPointData()->SetNormals(normals);
  return poly;
}

std::vector<std::size_t>
finitePoints(const pcl::PointCloud<pcl::PointNormal>& cloud, const std::vector<std::size_t>* among = nullptr)
{
  std::vector<std::size_t> out;
  const auto keep = [&](std::size_t i) {
    const pcl::PointNormal& p = cloud[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      out.push_back(i);
  };
  if (among)
    for (std::size_t i : *among)
      keep(i);
  else
    for (std::size_t i = 0; i < cloud.size(); ++i)
      keep(i);
  return out;
}

vtkSmartPointer<vtkUnsignedCharArray>
colourArray(const std::vector<Rgb>& colours)
{
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetNumberOfComponents(3);
  array->SetName("colours");
  array->SetNumberOfTuples(static_cast<vtkIdType>(colours.size()));
  for (std::size_t k = 0; k < colours.size(); ++k) {
    const unsigned char c[3] = {colours[k].r, colours[k].g, colours[k].b};
    array->SetTypedTuple(static_cast<vtkIdType>(k), c);
  }
  return array;
}

/// How an actor is lit by the headlight: not at all (flat colours), lightly (the
/// maps: a surface facing the camera shows its colour exactly, one facing away, such
/// as the far side seen through a hole, at half its lightness), or fully (the shaded
/// cloud).
enum class Lighting { Flat, Light, Full };

/// An actor drawing `poly` as points; per-point colours when `colours` is given.
vtkSmartPointer<vtkActor>
makeActor(const vtkSmartPointer<vtkPolyData>& poly, const std::vector<Rgb>* colours, Lighting lighting, bool round)
{
  if (colours)
    poly->GetPointData()->SetScalars(colourArray(*colours));
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  if (colours) {
    mapper->ScalarVisibilityOn();
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarModeToUsePointData();
  }
  else
    mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetRepresentationToPoints();
  property->SetLighting(lighting != Lighting::Flat);
  property->SetRenderPointsAsSpheres(round);
  if (lighting == Lighting::Light) {
    property->SetAmbient(0.5);
    property->SetDiffuse(0.5);
    property->SetSpecular(0.0);
  }
  else if (lighting == Lighting::Full) {
    property->SetAmbient(0.15);
    property->SetDiffuse(0.85);
    property->SetSpecular(0.1);
  }
  return actor;
}

vtkSmartPointer<vtkLookupTable>
blackRedWhiteTable(const ScalarRange& range)
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(256);
  for (int k = 0; k < 256; ++k) {
    const Rgb c = blackRedWhite(k / 255.0);
    table->SetTableValue(k, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
  }
  table->SetNanColor(kNanColour.r / 255.0, kNanColour.g / 255.0, kNanColour.b / 255.0, 1.0);
  if (range.valid())
    table->SetTableRange(range.min, range.max < range.min + 1e-12 ? range.min + 1e-12 : range.max);
  return table;
}

/// The strength legend: one swatch per strength value, named.
vtkSmartPointer<vtkLookupTable>
strengthTable()
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->IndexedLookupOn();
  table->SetNumberOfTableValues(3);
  for (std::uint8_t k = 0; k < 3; ++k) {
    const Rgb c = strengthColour(k);
    table->SetTableValue(k, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
    table->SetAnnotation(vtkVariant(int(k)), strengthName(k));
  }
  table->SetNanColor(kNanColour.r / 255.0, kNanColour.g / 255.0, kNanColour.b / 255.0, 1.0);
  return table;
}

void
styleText(vtkTextProperty* text, int size)
{
  text->SetFontSize(size);
  text->SetColor(1.0, 1.0, 1.0);
  text->SetFontFamilyToArial();
  text->ShadowOn();
  text->SetShadowOffset(1, -1);
}

/// A scalar bar at the right edge, titled, in the scene's text style.
vtkSmartPointer<vtkScalarBarActor>
makeBar(const vtkSmartPointer<vtkLookupTable>& table, const std::string& title)
{
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(table);
  bar->SetTitle(title.c_str());
  bar->SetDrawAnnotations(1);
  bar->SetAnnotationLeaderPadding(4);
  bar->SetPosition(0.86, 0.08);
  bar->SetWidth(0.13);
  bar->SetHeight(0.84);
  bar->SetMaximumWidthInPixels(110);
  bar->SetUnconstrainedFontSize(true);
  for (vtkTextProperty* t :
       {bar->GetTitleTextProperty(), bar->GetLabelTextProperty(), bar->GetAnnotationTextProperty()}) {
    styleText(t, 13);
    t->ItalicOff();
    t->BoldOff();
  }
  bar->GetTitleTextProperty()->BoldOn();
  bar->GetTitleTextProperty()->SetFontSize(14);
  return bar;
}

std::string
formatNumber(const char* pattern, double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

/// A scalar map layer: its values, and how its bar and the status line read it.
struct ScalarMapSpec {
  Layer layer;
  const std::vector<float>* values;
  std::optional<ScalarRange> fixed_range;
  /// The bar: title, label format, a second title line with the range divided by
  /// `title_scale` and followed by `title_unit` (none when the scale is 0), and a
  /// marked threshold (NaN: none).
  std::string title;
  const char* label_format;
  double title_scale;
  const char* title_unit;
  double threshold;
  const char* threshold_name;
  /// The status line: "NAME MIN-MAX UNIT", the range divided by `status_scale`.
  const char* status_name;
  const char* status_format;
  double status_scale;
  const char* status_unit;
};

} // namespace

struct ViewerScene::Impl {
  Impl(const ViewerData& d, const SceneOptions& o) : data(d), options(o), locator(d) {}

  /// A cavity's id label.
  struct Label {
    vtkSmartPointer<vtkBillboardTextActor3D> actor;
    const ViewerCavity* cavity = nullptr;
    bool skipped = false;
  };

  const ViewerData& data;
  SceneOptions options;
  LayerSet layers;
  LabelMode label_mode = LabelMode::Filled;
  PointLocator locator;

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkSmartPointer<vtkActor> actors[kLayerCount];
  /// Per layer (the scalar maps and the strength): its range (invalid for the other
  /// layers), whether the data has values for it, its scalar bar or legend.
  ScalarRange ranges[kLayerCount];
  bool has_values[kLayerCount] = {};
  vtkSmartPointer<vtkScalarBarActor> bars[kLayerCount];
  std::vector<ScalarMapSpec> scalar_maps;
  std::size_t strength_counts[3] = {0, 0, 0};
  std::vector<Label> labels;
  vtkNew<vtkTextActor> help_text, status_text;
  vtkSmartPointer<vtkActor> pick_actor;
  vtkNew<vtkCallbackCommand> size_callback;

  double point_scale = 1.0;
  CameraChoice camera;
  std::size_t preset_step = 0;
  int cavity_step = -1;
  std::string picked;
  /// The cavity of the picked point (-1: none), labelled like the framed one.
  int picked_cavity = -1;

  void
  build();
  void
  buildWindow();
  void
  buildMaps(const vtkSmartPointer<vtkPolyData>& base, const std::vector<std::size_t>& shown);
  void
  buildBoundary();
  void
  buildCavities();
  void
  buildPatchesAndTruth();
  void
  buildPickActor();
  void
  buildTexts();
  void
  applyLayers();
  void
  applyLabels();
  std::vector<int>
  selectedCavities() const;
  void
  updatePointSizes();
  void
  updateTexts();
  void
  setCamera(const CameraChoice& choice);
  PickResult
  pick(int x, int y);
  void
  showPick(const PickResult& result);
};

namespace {

/// Point sizes follow the zoom: the AMD seen at the focal distance, in pixels.
void
onRenderStart(vtkObject*, unsigned long, void* client, void*)
{
  static_cast<ViewerScene::Impl*>(client)->updatePointSizes();
}

/// Trackball camera plus the viewer's keys and shift+click picking.
class ViewerStyle : public vtkInteractorStyleTrackballCamera {
public:
  static ViewerStyle*
  New();
  vtkTypeMacro(ViewerStyle, vtkInteractorStyleTrackballCamera) // no ";": -Wpedantic

      ViewerScene* scene = nullptr;
  ViewerScene::Impl* impl = nullptr;

  void
  OnChar() override
  {
    vtkRenderWindowInteractor* rwi = this->Interactor;
    const char code = rwi->GetKeyCode();
    const std::string sym = rwi->GetKeySym() ? rwi->GetKeySym() : "";
    if (code == 'q' || code == 'Q' || code == 'e' || code == 'E') {
      vtkInteractorStyleTrackballCamera::OnChar(); // quits
      return;
    }
    const std::string key = code > ' ' && code < 127 ? std::string(1, code) : sym;
    if (scene->handleKey(key))
      rwi->Render();
    // Other keys are swallowed: VTK's defaults (wireframe, stereo, ...) mean nothing
    // here.
  }

  void
  OnLeftButtonDown() override
  {
    if (this->Interactor->GetShiftKey()) {
      const int* position = this->Interactor->GetEventPosition();
      impl->showPick(impl->pick(position[0], position[1]));
      this->Interactor->Render();
      return;
    }
    vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
  }
};
vtkStandardNewMacro(ViewerStyle);

} // namespace

void
ViewerScene::Impl::build()
{
  buildWindow();

  // The colourings of the cloud share its points.
  const pcl::PointCloud<pcl::PointNormal>& cloud = *data.cloud;
  const std::vector<std::size_t> shown = finitePoints(cloud);
  auto base = makePolyData(cloud, shown, true);
  actors[int(Layer::Cloud)] = makeActor(base, nullptr, Lighting::Full, false);
  actors[int(Layer::Cloud)]->GetProperty()->SetColor(kCloudColour[0], kCloudColour[1], kCloudColour[2]);
  buildMaps(base, shown);
  buildBoundary();
  buildCavities();
  buildPatchesAndTruth();
  for (const LayerInfo& info : layerTable())
    if (actors[int(info.layer)])
      renderer->AddActor(actors[int(info.layer)]);
  buildPickActor();
  buildTexts();

  size_callback->SetCallback(onRenderStart);
  size_callback->SetClientData(this);
  renderer->AddObserver(vtkCommand::StartEvent, size_callback);

  layers = ViewerScene::defaultLayers(data, !options.offscreen);
  label_mode = options.labels;
  setCamera(CameraChoice());
}

void
ViewerScene::Impl::buildWindow()
{
  renderer->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  window->SetMultiSamples(0); // exact map colours in the pixels
  window->SetOffScreenRendering(options.offscreen ? 1 : 0);
  window->SetSize(options.width, options.height);
  window->SetWindowName("crass-view");
  window->AddRenderer(renderer);
}

void
ViewerScene::Impl::buildBoundary()
{
  std::vector<std::size_t> boundary;
  for (std::size_t i = 0; i < data.boundary.size(); ++i)
    if (data.boundary[i])
      boundary.push_back(i);
  boundary = finitePoints(*data.cloud, &boundary);
  std::vector<Rgb> boundary_colours(boundary.size(), kBoundaryColour);
  actors[int(Layer::Boundary)] = makeActor(makePolyData(*data.cloud, boundary, false), &boundary_colours,
                                           Lighting::Flat, true);
}

void
ViewerScene::Impl::buildPatchesAndTruth()
{
  // Patch points in their cavity's colour, lit by their normals; the truth likewise.
  const std::vector<std::size_t> shown_patches = finitePoints(*data.patches);
  std::vector<Rgb> colours;
  for (std::size_t i : shown_patches)
    colours.push_back(cavityColour(i < data.patch_cavity.size() ? data.patch_cavity[i] : 0));
  actors[int(Layer::Patches)] = makeActor(makePolyData(*data.patches, shown_patches, true), &colours, Lighting::Full,
                                          false);
  const std::vector<std::size_t> shown_truth = finitePoints(*data.truth);
  std::vector<Rgb> truth_colours(shown_truth.size(), kTruthColour);
  actors[int(Layer::Truth)] = makeActor(makePolyData(*data.truth, shown_truth, false), &truth_colours, Lighting::Flat,
                                        true);
}

void
ViewerScene::Impl::buildPickActor()
{
  pcl::PointCloud<pcl::PointNormal> one(1, 1);
  pick_actor = makeActor(makePolyData(one, {0}, false), nullptr, Lighting::Flat, true);
  pick_actor->GetProperty()->SetColor(kPickColour.r / 255.0, kPickColour.g / 255.0, kPickColour.b / 255.0);
  pick_actor->GetProperty()->SetPointSize(12.0);
  pick_actor->VisibilityOff();
  renderer->AddActor(pick_actor);
}

void
ViewerScene::Impl::buildTexts()
{
  // Help (top left) and status (bottom left).
  styleText(help_text->GetTextProperty(), 14);
  help_text->GetTextProperty()->SetFontFamilyToCourier();
  help_text->GetTextProperty()->SetVerticalJustificationToTop();
  help_text->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0);
  help_text->GetTextProperty()->SetBackgroundOpacity(0.45);
  help_text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  help_text->SetPosition(0.01, 0.985);
  styleText(status_text->GetTextProperty(), 13);
  status_text->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0);
  status_text->GetTextProperty()->SetBackgroundOpacity(0.45);
  status_text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  status_text->SetPosition(0.01, 0.015);
  renderer->AddViewProp(help_text);
  renderer->AddViewProp(status_text);
}

void
ViewerScene::Impl::buildMaps(const vtkSmartPointer<vtkPolyData>& base, const std::vector<std::size_t>& shown)
{
  const auto colouringActor = [&](Layer layer, const std::vector<Rgb>& colours) {
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(base->GetPoints());
    poly->SetVerts(base->GetVerts());
    poly->GetPointData()->SetNormals(base->GetPointData()->GetNormals());
    actors[int(layer)] = makeActor(poly, &colours, Lighting::Light, false);
  };
  for (ScalarRange& r : ranges)
    r = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};

  const double nan = std::numeric_limits<double>::quiet_NaN();
  scalar_maps = {
      {Layer::Alpha, &data.alpha_max, options.alpha_range, "alpha_max (rad)", "%.2f", EIGEN_PI, "pi",
       data.wedge_angle_threshold, "eps_bangle", "alpha_max", "%.3f", EIGEN_PI, " pi"},
      {Layer::Offset, &data.centroid_offset, options.offset_range, "centroid offset", "%.3g", data.amd, "amd",
       data.distance_threshold, "eps_dist", "centroid offset", "%.4g", 1.0, ""},
      {Layer::Circle, &data.empty_circle, options.circle_range, "empty circle (h)", "%.2f", 0.0, "", nan, "",
       "empty circle", "%.3g", 1.0, " h"},
      {Layer::Spacing, &data.local_spacing, options.spacing_range, "local spacing", "%.3g", data.amd, "amd", nan, "",
       "local spacing", "%.4g", 1.0, ""},
  };
  for (const ScalarMapSpec& map : scalar_maps) {
    const int layer = int(map.layer);
    const std::vector<float>& values = *map.values;
    const ScalarRange range = map.fixed_range ? *map.fixed_range : finiteRange(values);
    ranges[layer] = range;
    has_values[layer] = finiteRange(values).valid();
    std::vector<Rgb> colours;
    colours.reserve(shown.size());
    for (std::size_t i : shown)
      colours.push_back(i < values.size() ? scalarColour(values[i], range) : kNanColour);
    colouringActor(map.layer, colours);

    auto table = blackRedWhiteTable(range);
    if (std::isfinite(map.threshold) && range.valid() && map.threshold >= range.min && map.threshold <= range.max)
      table->SetAnnotation(vtkVariant(map.threshold), map.threshold_name);
    std::string title = map.title;
    if (map.title_scale > 0.0 && range.valid())
      title += "\n" + formatNumber("%.2f", range.min / map.title_scale) + " - " +
               formatNumber("%.2f ", range.max / map.title_scale) + map.title_unit;
    bars[layer] = makeBar(table, title);
    bars[layer]->SetLabelFormat(map.label_format);
    bars[layer]->SetNumberOfLabels(5);
    bars[layer]->SetDrawNanAnnotation(1);
    bars[layer]->SetNanAnnotation("not computed");
  }

  // The strength is categorical: its own colours and a legend of the three values.
  {
    std::vector<Rgb> colours;
    colours.reserve(shown.size());
    bool unknown = false;
    for (std::size_t i : shown) {
      const bool have = i < data.strength.size();
      colours.push_back(have ? strengthColour(data.strength[i]) : kNanColour);
      if (have && data.strength[i] < 3)
        ++strength_counts[data.strength[i]];
      unknown = unknown || (have && data.strength[i] >= 3);
    }
    colouringActor(Layer::Strength, colours);
    has_values[int(Layer::Strength)] = !data.strength.empty();
    auto& bar = bars[int(Layer::Strength)];
    bar = makeBar(strengthTable(), "strength");
    bar->SetDrawNanAnnotation(unknown);
    bar->SetNanAnnotation("unknown");
    bar->SetHeight(0.3);
    bar->SetPosition(0.86, 0.62);
  }
  for (const auto& bar : bars)
    if (bar)
      renderer->AddViewProp(bar);
}

void
ViewerScene::Impl::buildCavities()
{
  // Cavity loops (filled or unknown status) and skipped cavities, with labels.
  const pcl::PointCloud<pcl::PointNormal>& cloud = *data.cloud;
  std::vector<std::size_t> loop_points, skipped_points;
  std::vector<Rgb> loop_colours, skipped_colours;
  for (const ViewerCavity& c : data.cavities) {
    const bool skipped = data.has_status && !c.filled();
    std::vector<std::size_t> members(c.points.begin(), c.points.end());
    members = finitePoints(cloud, &members);
    auto& points = skipped ? skipped_points : loop_points;
    auto& colours = skipped ? skipped_colours : loop_colours;
    points.insert(points.end(), members.begin(), members.end());
    const Rgb colour = skipped ? kSkippedColour : cavityColour(c.report.id);
    colours.insert(colours.end(), members.size(), colour);

    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    label->SetInput(cavityLabel(c, data.has_status).c_str());
    const double lift = 0.15 * c.radius + 3.0 * data.amd;
    const Eigen::Vector3d at = c.centre + lift * c.normal;
    label->SetPosition(at.x(), at.y(), at.z());
    vtkTextProperty* t = label->GetTextProperty();
    styleText(t, skipped ? 12 : 15);
    t->SetBold(!skipped);
    t->SetColor(colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
    t->SetBackgroundColor(0.0, 0.0, 0.0);
    t->SetBackgroundOpacity(0.55);
    t->SetJustificationToCentered();
    t->SetVerticalJustificationToCentered();
    labels.push_back({label, &c, skipped});
    renderer->AddViewProp(label);
  }
  // The loops' points index the cloud: build their poly data directly.
  actors[int(Layer::Cavities)] = makeActor(makePolyData(cloud, loop_points, false), &loop_colours, Lighting::Flat,
                                           true);
  actors[int(Layer::Skipped)] = makeActor(makePolyData(cloud, skipped_points, false), &skipped_colours, Lighting::Flat,
                                          true);
}

void
ViewerScene::Impl::applyLayers()
{
  for (const LayerInfo& info : layerTable())
    if (actors[int(info.layer)])
      actors[int(info.layer)]->SetVisibility(layers.has(info.layer));
  for (const LayerInfo& info : layerTable())
    if (bars[int(info.layer)])
      bars[int(info.layer)]->SetVisibility(layers.has(info.layer) && has_values[int(info.layer)]);
  help_text->SetVisibility(layers.has(Layer::Help));
  status_text->SetVisibility(layers.has(Layer::Help));
  applyLabels();
}

std::vector<int>
ViewerScene::Impl::selectedCavities() const
{
  std::vector<int> selected;
  if (camera.preset == CameraPreset::Cavity)
    selected.push_back(camera.cavity);
  if (picked_cavity >= 0)
    selected.push_back(picked_cavity);
  return selected;
}

void
ViewerScene::Impl::applyLabels()
{
  const std::vector<int> selected = selectedCavities();
  for (const Label& label : labels)
    label.actor->SetVisibility(layers.has(label.skipped ? Layer::Skipped : Layer::Cavities) &&
                               isLabelled(*label.cavity, data.has_status, label_mode, selected));
  updateTexts();
}

void
ViewerScene::Impl::updatePointSizes()
{
  double base = options.point_size;
  if (!(base > 0.0)) {
    // One AMD at the focal distance, in pixels, a little enlarged so that neighbouring
    // points touch and the surface reads as closed.
    vtkCamera* cam = renderer->GetActiveCamera();
    const double distance = cam->GetDistance();
    const int height = std::max(1, window->GetSize()[1]);
    const double visible = 2.0 * distance * std::tan(0.5 * cam->GetViewAngle() * EIGEN_PI / 180.0);
    const double amd = data.amd > 0.0 ? data.amd : 0.0;
    base = visible > 0.0 && amd > 0.0 ? 1.4 * amd * height / visible : 2.0;
    base = std::clamp(base, 2.0, 12.0);
  }
  base *= point_scale;
  base = std::clamp(base, 1.0, 64.0);
  for (const LayerInfo& info : layerTable())
    if (isColouringLayer(info.layer))
      actors[int(info.layer)]->GetProperty()->SetPointSize(float(base));
  actors[int(Layer::Patches)]->GetProperty()->SetPointSize(float(base));
  actors[int(Layer::Truth)]->GetProperty()->SetPointSize(float(std::max(3.0, base)));
  actors[int(Layer::Boundary)]->GetProperty()->SetPointSize(float(std::max(3.0, 1.5 * base)));
  // Skipped rims are drawn smaller: on sparse scans they can cover much of the cloud.
  actors[int(Layer::Cavities)]->GetProperty()->SetPointSize(float(std::max(4.0, 2.0 * base)));
  actors[int(Layer::Skipped)]->GetProperty()->SetPointSize(float(std::max(3.0, 1.5 * base)));
  pick_actor->GetProperty()->SetPointSize(float(std::max(10.0, 3.0 * base)));
}

void
ViewerScene::Impl::updateTexts()
{
  help_text->SetInput(helpText(layers, label_mode).c_str());
  std::size_t filled = 0;
  for (const ViewerCavity& c : data.cavities)
    filled += c.filled();
  std::string status = std::to_string(data.cloud->size()) + " points";
  if (data.amd > 0.0)
    status += ", AMD " + formatNumber("%.4g", data.amd);
  status += ", " + std::to_string(data.cavities.size()) + " cavities";
  if (data.has_status)
    status += " (" + std::to_string(filled) + " filled)";
  if (!data.patches->empty())
    status += ", " + std::to_string(data.patches->size()) + " patch points";
  status += "\n" + data.source + ", view " + toString(camera.preset);
  if (camera.preset == CameraPreset::Cavity)
    status += " " + std::to_string(camera.cavity);
  status += std::string(", labels ") + toString(label_mode);
  for (const ScalarMapSpec& map : scalar_maps) {
    const ScalarRange& range = ranges[int(map.layer)];
    if (layers.has(map.layer) && range.valid())
      status += std::string(", ") + map.status_name + " " +
                formatNumber(map.status_format, range.min / map.status_scale) + "-" +
                formatNumber(map.status_format, range.max / map.status_scale) + map.status_unit;
  }
  if (layers.has(Layer::Strength) && has_values[int(Layer::Strength)])
    status += ", strength " + std::to_string(strength_counts[2]) + " strong, " + std::to_string(strength_counts[1]) +
              " weak";
  if (camera.preset == CameraPreset::Cavity)
    if (const ViewerCavity* c = data.findCavity(camera.cavity))
      status += "\n" + describeCavity(*c, data);
  if (!picked.empty())
    status += "\npicked " + picked;
  status_text->SetInput(status.c_str());
}

void
ViewerScene::Impl::setCamera(const CameraChoice& choice)
{
  CameraPose pose;
  if (choice.preset == CameraPreset::Cavity) {
    const ViewerCavity* c = data.findCavity(choice.cavity);
    if (!c) {
      std::string ids;
      if (!data.cavities.empty())
        ids = " (ids " + std::to_string(data.cavities.front().report.id) + "-" +
              std::to_string(data.cavities.back().report.id) + ")";
      else
        ids = " (there are no cavities)";
      throw std::invalid_argument("no cavity " + std::to_string(choice.cavity) + ids);
    }
    pose = cavityPose(c->centre, c->normal, std::max(c->radius, 3.0 * data.amd), options.up_axis, kViewAngle);
  }
  else {
    Eigen::AlignedBox3d box;
    for (const auto* cloud : {data.cloud.get(), data.patches.get(), data.truth.get()})
      for (const pcl::PointNormal& p : *cloud)
        if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
          box.extend(Eigen::Vector3d(p.x, p.y, p.z));
    pose = presetPose(choice.preset, box, options.up_axis, kViewAngle);
  }
  camera = choice;
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->SetViewAngle(kViewAngle);
  cam->SetFocalPoint(pose.focal_point.data());
  cam->SetPosition(pose.position.data());
  cam->SetViewUp(pose.view_up.data());
  cam->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
  applyLabels(); // the framed cavity is selected
}

PickResult
ViewerScene::Impl::pick(int x, int y)
{
  const int* size = window->GetSize();
  if (x < 0 || y < 0 || x >= size[0] || y >= size[1])
    return {};
  const double z = renderer->GetZ(x, y);
  if (!(z < 1.0)) // the background
    return {};
  renderer->SetDisplayPoint(x, y, z);
  renderer->DisplayToWorld();
  const double* w = renderer->GetWorldPoint();
  if (w[3] == 0.0)
    return {};
  const Eigen::Vector3d location(w[0] / w[3], w[1] / w[3], w[2] / w[3]);
  return locator.nearest(location, layers.has(Layer::Patches));
}

void
ViewerScene::Impl::showPick(const PickResult& result)
{
  picked = describePick(result, data);
  picked_cavity = -1;
  if (result.found && result.patch && result.index < data.patch_cavity.size())
    picked_cavity = data.patch_cavity[result.index];
  else if (result.found && !result.patch && result.index < data.cavity.size())
    picked_cavity = data.cavity[result.index];
  std::printf("%s\n", picked.c_str());
  std::fflush(stdout);
  if (result.found) {
    pick_actor->SetPosition(result.position.x(), result.position.y(), result.position.z());
    pick_actor->VisibilityOn();
  }
  else
    pick_actor->VisibilityOff();
  applyLabels();
}

namespace {

/// The scene indexes the maps and the cavities' points by cloud index: refuse data
/// whose arrays do not fit (a bug of the caller, not bad input).
const ViewerData&
checked(const ViewerData& data)
{
  const auto fail = [](const std::string& what) { throw std::invalid_argument("crass::ViewerScene: " + what); };
  if (!data.cloud || !data.patches || !data.truth)
    fail("the data has no cloud, patch or truth cloud (make it with loadViewerData or "
         "runViewerPipeline)");
  const std::size_t n = data.cloud->size();
  if (data.hasMaps() && (data.alpha_max.size() != n || data.centroid_offset.size() != n || data.boundary.size() != n ||
                         data.cavity.size() != n))
    fail("the maps do not have one entry per cloud point");
  for (std::size_t size : {data.empty_circle.size(), data.local_spacing.size(), data.strength.size()})
    if (size != 0 && size != n)
      fail("an optional map (empty_circle, local_spacing, strength) does not have one "
           "entry per cloud point");
  for (const ViewerCavity& c : data.cavities)
    for (pcl::index_t i : c.points)
      if (i < 0 || static_cast<std::size_t>(i) >= n)
        fail("cavity " + std::to_string(c.report.id) + " has a point outside the cloud");
  if (data.patch_cavity.size() != data.patches->size())
    fail("patch_cavity does not have one entry per patch point");
  return data;
}

} // namespace

ViewerScene::ViewerScene(const ViewerData& data, const SceneOptions& options)
: impl_(std::make_unique<Impl>(checked(data), options))
{
  impl_->build();
  impl_->applyLayers();
}

ViewerScene::~ViewerScene() = default;

LayerSet
ViewerScene::defaultLayers(const ViewerData& data, bool interactive)
{
  LayerSet set;
  set.set(data.hasMaps() && finiteRange(data.alpha_max).valid() ? Layer::Alpha : Layer::Cloud, true);
  set.set(Layer::Cavities, true);
  set.set(Layer::Skipped, true);
  set.set(Layer::Patches, data.patches && !data.patches->empty());
  set.set(Layer::Truth, data.truth && !data.truth->empty());
  set.set(Layer::Help, interactive);
  return set;
}

const LayerSet&
ViewerScene::layers() const
{
  return impl_->layers;
}

void
ViewerScene::setLayers(const LayerSet& layers)
{
  impl_->layers = layers;
  impl_->applyLayers();
}

bool
ViewerScene::handleKey(const std::string& key)
{
  Impl& s = *impl_;
  if (key.size() == 1) {
    if (const auto layer = layerFromKey(key[0])) {
      s.layers.toggle(*layer);
      s.applyLayers();
      return true;
    }
  }
  static const CameraPreset cycle[] = {CameraPreset::Front, CameraPreset::Right, CameraPreset::Back,
                                       CameraPreset::Left,  CameraPreset::Top,   CameraPreset::Bottom};
  if (key == "v") {
    s.preset_step = (s.preset_step + 1) % std::size(cycle);
    s.setCamera({cycle[s.preset_step], -1});
    return true;
  }
  if (key == "r") {
    s.setCamera(s.camera);
    return true;
  }
  if (key == "l") {
    s.label_mode = nextLabelMode(s.label_mode);
    s.applyLabels();
    return true;
  }
  if (key == "[" || key == "]" || key == "bracketleft" || key == "bracketright") {
    if (s.data.cavities.empty())
      return true;
    const int n = static_cast<int>(s.data.cavities.size());
    const bool next = key == "]" || key == "bracketright";
    s.cavity_step = s.cavity_step < 0 ? (next ? 0 : n - 1) : (s.cavity_step + (next ? 1 : n - 1)) % n;
    s.setCamera({CameraPreset::Cavity, s.data.cavities[static_cast<std::size_t>(s.cavity_step)].report.id});
    return true;
  }
  if (key == "+" || key == "plus" || key == "KP_Add" || key == "=") {
    s.point_scale = std::min(s.point_scale * 1.25, 16.0);
    return true;
  }
  if (key == "-" || key == "minus" || key == "KP_Subtract") {
    s.point_scale = std::max(s.point_scale / 1.25, 0.1);
    return true;
  }
  return false;
}

void
ViewerScene::setCamera(const CameraChoice& choice)
{
  impl_->setCamera(choice);
}

CameraPose
ViewerScene::camera() const
{
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  CameraPose pose;
  cam->GetPosition(pose.position.data());
  cam->GetFocalPoint(pose.focal_point.data());
  cam->GetViewUp(pose.view_up.data());
  return pose;
}

const ScalarRange&
ViewerScene::alphaRange() const
{
  return mapRange(Layer::Alpha);
}

const ScalarRange&
ViewerScene::offsetRange() const
{
  return mapRange(Layer::Offset);
}

const ScalarRange&
ViewerScene::mapRange(Layer layer) const
{
  return impl_->ranges[int(layer)];
}

LabelMode
ViewerScene::labelMode() const
{
  return impl_->label_mode;
}

void
ViewerScene::setLabelMode(LabelMode mode)
{
  impl_->label_mode = mode;
  impl_->applyLabels();
}

std::vector<int>
ViewerScene::labelledCavities() const
{
  std::vector<int> ids;
  for (const Impl::Label& label : impl_->labels)
    if (label.actor->GetVisibility())
      ids.push_back(label.cavity->report.id);
  return ids;
}

void
ViewerScene::render()
{
  impl_->renderer->ResetCameraClippingRange();
  impl_->window->Render();
}

void
ViewerScene::writeScreenshot(const std::string& path)
{
  render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(impl_->window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkNew<vtkPNGWriter> png;
  png->SetCompressionLevel(9);
  png->WriteToMemoryOn();
  png->SetInputConnection(grab->GetOutputPort());
  png->Write();
  vtkUnsignedCharArray* bytes = png->GetResult();
  if (!bytes || bytes->GetNumberOfTuples() == 0)
    throw IoError(path, "the PNG could not be encoded");
  const char* begin = reinterpret_cast<const char*>(bytes->GetPointer(0));
  const std::streamsize size = static_cast<std::streamsize>(bytes->GetNumberOfTuples() *
                                                            bytes->GetNumberOfComponents());
  writeFileAtomically(path, [&](std::ostream& out) { out.write(begin, size); });
}

PickResult
ViewerScene::pick(int x, int y)
{
  return impl_->pick(x, y);
}

Eigen::Vector3d
ViewerScene::worldToDisplay(const Eigen::Vector3d& world) const
{
  vtkRenderer* r = impl_->renderer;
  r->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
  r->WorldToDisplay();
  const double* d = r->GetDisplayPoint();
  return {d[0], d[1], d[2]};
}

void
ViewerScene::interact()
{
  if (impl_->options.offscreen)
    throw std::logic_error("crass::ViewerScene::interact: the scene renders offscreen");
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<ViewerStyle> style;
  style->scene = this;
  style->impl = impl_.get();
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(impl_->window);
  interactor->Initialize();
  render();
  interactor->Start();
}

} // namespace crass
