#include <crass/assess/assessment_plots.h>
#include <crass/assess/x_display.h>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlotBar.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace crass {

namespace {

// Blue (small error) to red (large), ColorBrewer RdYlBu reversed.
constexpr std::array<std::array<unsigned char, 3>, 6> kPalette{
    {{49, 54, 149}, {69, 117, 180}, {116, 173, 209}, {253, 174, 97}, {244, 109, 67}, {165, 0, 38}}};

std::array<unsigned char, 3>
colourOf(int k, int classes)
{
  const int n = static_cast<int>(kPalette.size());
  const int i = classes <= 1 ? 0 : static_cast<int>(std::lround(double(k) * (n - 1) / double(classes - 1)));
  return kPalette[static_cast<std::size_t>(std::clamp(i, 0, n - 1))];
}

void
render(vtkChartXY* chart, int width, int height, const std::string& path)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetScene()->AddItem(chart);
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> png;
  png->SetFileName(path.c_str());
  png->SetInputConnection(grab->GetOutputPort());
  png->Write();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) || std::filesystem::file_size(path, ec) == 0)
    throw std::runtime_error("cannot write plot " + path);
}

void
styleAxes(vtkChartXY* chart, const std::string& x, const std::string& y)
{
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(x);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(y);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->GetTitleProperties()->BoldOn();
}

std::string
describe(const Statistics& s)
{
  char text[160];
  std::snprintf(text, sizeof text, "min %.3f  max %.3f  mean %.3f  median %.3f", s.min, s.max, s.mean, s.median);
  return text;
}

std::vector<double>
finite(std::vector<double> v)
{
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  return v;
}

void
histogram(const std::vector<const NewPointError*>& points,
          const CavityAssessment& c,
          const std::string& name,
          const PlotParameters& p,
          const std::string& path)
{
  std::vector<double> paper, shape;
  for (const NewPointError* e : points) {
    paper.push_back(e->paper_error);
    shape.push_back(e->shape_error);
  }
  paper = finite(paper);
  shape = finite(shape);
  std::vector<double> both(paper);
  both.insert(both.end(), shape.begin(), shape.end());
  std::sort(both.begin(), both.end());
  double top = 1.0;
  if (!both.empty())
    top = both[std::min(both.size() - 1, static_cast<std::size_t>(0.995 * double(both.size())))];
  if (!(top > 1e-9))
    top = both.empty() || !(both.back() > 1e-9) ? 1.0 : both.back();
  const int bins = std::max(5, p.bins);
  const double width = top / bins;

  vtkNew<vtkTable> table;
  vtkNew<vtkFloatArray> centre;
  centre->SetName("error (AMD)");
  vtkNew<vtkFloatArray> paper_count;
  paper_count->SetName("relative error (paper)");
  vtkNew<vtkFloatArray> shape_count;
  shape_count->SetName("shape error");
  table->AddColumn(centre);
  table->AddColumn(paper_count);
  table->AddColumn(shape_count);
  table->SetNumberOfRows(bins);
  std::vector<double> pc(static_cast<std::size_t>(bins), 0.0), sc(static_cast<std::size_t>(bins), 0.0);
  const auto binOf = [&](double e) { return static_cast<std::size_t>(std::clamp(int(e / width), 0, bins - 1)); };
  for (double e : paper)
    pc[binOf(e)] += 1.0;
  for (double e : shape)
    sc[binOf(e)] += 1.0;
  for (int b = 0; b < bins; ++b) {
    table->SetValue(b, 0, (b + 0.5) * width);
    table->SetValue(b, 1, pc[static_cast<std::size_t>(b)]);
    table->SetValue(b, 2, sc[static_cast<std::size_t>(b)]);
  }

  vtkNew<vtkChartXY> chart;
  vtkPlot* bars = chart->AddPlot(vtkChart::BAR);
  bars->SetInputData(table, 0, 1);
  bars->SetColor(69, 117, 180, 255);
  bars->SetLabel("relative error, paper Sec. 4.1");
  vtkPlot* bars2 = chart->AddPlot(vtkChart::BAR);
  bars2->SetInputData(table, 0, 2);
  bars2->SetColor(244, 109, 67, 255);
  bars2->SetLabel("shape error");
  chart->SetBarWidthFraction(0.9f);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  char title[400];
  std::snprintf(title, sizeof title,
                "%s: error histogram, %zu new points, bin %.3g AMD (last bin: >= %.3g)\n"
                "relative: %s\nshape: %s",
                name.c_str(), points.size(), width, top - width, describe(c.paper_error).c_str(),
                describe(c.shape_error).c_str());
  chart->SetTitle(title);
  styleAxes(chart, "error (AMD)", "new points");
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(0.0, top);
  render(chart, p.width, p.height, path);
}

void
errorMap(const std::vector<const NewPointError*>& points,
         double amd,
         bool global,
         const CavityAssessment& c,
         const std::string& name,
         const PlotParameters& p,
         const std::string& path)
{
  double top = 0.0;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const NewPointError* e : points) {
    if (std::isfinite(e->paper_error))
      top = std::max(top, e->paper_error);
    const Eigen::Vector2d xy = global ? e->global : e->local;
    lo = lo.cwiseMin(xy);
    hi = hi.cwiseMax(xy);
  }
  if (!(top > 0.0))
    top = 1.0;
  // Equal scales on both axes: pad the shorter extent to the image's aspect.
  if (!lo.allFinite())
    lo = hi = Eigen::Vector2d::Zero();
  Eigen::Vector2d mid = 0.5 * (lo + hi);
  Eigen::Vector2d half = 0.5 * (hi - lo) * 1.08 + Eigen::Vector2d::Constant(1e-6);
  const double aspect = double(p.width - 260) / double(p.height - 150); // plot area, legend and title out
  if (half.x() / half.y() < aspect)
    half.x() = half.y() * aspect;
  else
    half.y() = half.x() / aspect;
  // Blobs no wider than the points' spacing on screen, so neighbours do not hide
  // each other (the overall map shows whole cavities at a small scale).
  const double pixels_per_unit = double(p.width - 260) / (2.0 * half.x());
  const float largest = float(std::clamp(1.3 * amd * pixels_per_unit, 3.0, 18.0));
  const int classes = std::clamp(p.classes, 1, 12);
  vtkNew<vtkChartXY> chart;
  for (int k = 0; k < classes; ++k) {
    const double from = top * k / classes;
    const double to = top * (k + 1) / classes;
    vtkNew<vtkTable> table;
    vtkNew<vtkFloatArray> x;
    x->SetName("x");
    vtkNew<vtkFloatArray> y;
    y->SetName("y");
    table->AddColumn(x);
    table->AddColumn(y);
    std::vector<Eigen::Vector2d> in;
    for (const NewPointError* e : points) {
      const double v = std::isfinite(e->paper_error) ? e->paper_error : top;
      const int cls = std::min(classes - 1, static_cast<int>(v / top * classes));
      if (cls == k)
        in.push_back(global ? e->global : e->local);
    }
    if (in.empty())
      continue;
    table->SetNumberOfRows(static_cast<vtkIdType>(in.size()));
    for (std::size_t i = 0; i < in.size(); ++i) {
      table->SetValue(static_cast<vtkIdType>(i), 0, in[i].x());
      table->SetValue(static_cast<vtkIdType>(i), 1, in[i].y());
    }
    auto* dots = vtkPlotPoints::SafeDownCast(chart->AddPlot(vtkChart::POINTS));
    dots->SetInputData(table, 0, 1);
    const auto rgb = colourOf(k, classes);
    dots->SetColor(rgb[0], rgb[1], rgb[2], 255);
    dots->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    dots->SetMarkerSize(std::max(3.0f, largest * float(k + 1) / float(classes)));
    char label[64];
    std::snprintf(label, sizeof label, "%.2f-%.2f AMD", from, to);
    dots->SetLabel(label);
  }
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  char title[400];
  std::snprintf(title, sizeof title,
                "%s: relative error (paper Sec. 4.1) over %s\nblob size and colour: error, %zu new points; %s",
                name.c_str(), global ? "the unrolled cloud" : "the cavity's local xy", points.size(),
                describe(c.paper_error).c_str());
  chart->SetTitle(title);
  styleAxes(chart, global ? "around the main axis (cloud units)" : "local x (cloud units)",
            global ? "along the main axis (cloud units)" : "local y (cloud units)");

  for (int axis : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    const int d = axis == vtkAxis::BOTTOM ? 0 : 1;
    chart->GetAxis(axis)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(axis)->SetRange(mid(d) - half(d), mid(d) + half(d));
  }
  render(chart, p.width, p.height, path);
}

} // namespace

std::vector<std::string>
writeAssessmentPlots(const Assessment& assessment, const std::string& directory, const PlotParameters& parameters)
{
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (!std::filesystem::is_directory(directory))
    throw std::runtime_error("cannot create the plot directory " + directory);
  const detail::XDisplay display;
  std::vector<std::string> written;
  const auto out = [&](const std::string& name) {
    written.push_back((std::filesystem::path(directory) / name).string());
    return written.back();
  };
  std::vector<const NewPointError*> all;
  std::vector<std::vector<const NewPointError*>> per(assessment.cavities.size());
  for (const NewPointError& e : assessment.points) {
    all.push_back(&e);
    if (e.cavity >= 0 && static_cast<std::size_t>(e.cavity) < per.size())
      per[static_cast<std::size_t>(e.cavity)].push_back(&e);
  }
  histogram(all, assessment.overall, "all cavities", parameters, out("overall_histogram.png"));
  errorMap(all, assessment.amd, true, assessment.overall, "all cavities", parameters, out("overall_map.png"));
  for (std::size_t k = 0; k < assessment.cavities.size(); ++k) {
    if (per[k].empty())
      continue;
    const CavityAssessment& c = assessment.cavities[k];
    const std::string name = "cavity " + std::to_string(c.id) + (c.shape.empty() ? "" : " (" + c.shape + ")");
    const std::string stem = "cavity_" + std::to_string(c.id);
    histogram(per[k], c, name, parameters, out(stem + "_histogram.png"));
    errorMap(per[k], assessment.amd, false, c, name, parameters, out(stem + "_map.png"));
  }
  return written;
}

} // namespace crass
