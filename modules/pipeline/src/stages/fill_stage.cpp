#include "stages.h"

#include <crass/filters/cavity_extraction.h>
#include <crass/filters/cavity_filling.h>
#include <crass/pipeline/cavity_override.h>
#include <crass/pipeline/errors.h>

namespace crass::stages {

std::vector<KeySpec>
patchKeys()
{
  return {{"degree", KeyType::Degree, "auto",
           "N, M: Bezier degrees, 1-6 (paper: 2 or 3), or auto: chosen per cavity by cross-validation on the rim"},
          {"max_degree", KeyType::Integer, "6", "auto: the highest degree tried (1-6)"},
          {"boundary_weight", KeyType::Number, "1.5", "mu_b: weight of the boundary points"},
          {"rim_band", KeyType::Length, "4 amd",
           "band fit: width of the band of measured points round the rim the patch is fitted to (at least 3 h); reference 3-6 amd"},
          {"normal_weight", KeyType::Number, "1.0",
           "band fit: weight of the band's normals against its positions, in h^2 (0: positions only); reference 0-4"},
          {"robust_iterations", KeyType::Integer, "4", "band fit: rounds of Huber reweighting (0: plain least squares)"},
          {"sampling_spacing", KeyType::Number, "1.0",
           "band fit: spacing of the patch samples in local spacings h of the rim; reference 0.8-1.2"},
          {"surrounding_weight", KeyType::Number, "1.0", "paper fit: mu_r, weight of the surrounding points"},
          {"uv_margin", KeyType::Number, "0.1", "paper fit: enlargement of the bounding rectangle (paper: 10 %)"},
          {"sampling_step", KeyType::Length, "1 amd", "paper fit: spacing of the patch samples"}};
}

FitMethod
fitMethod(const StageConfig& c)
{
  const std::string& m = c.get("fit").text;
  if (m == "band")
    return FitMethod::Band;
  if (m == "paper")
    return FitMethod::Paper;
  throw ConfigError(c.where() + ": key 'fit': expected band or paper, got '" + m + "'");
}

namespace {

CavityFillingParameters
fillParameters(const StageConfig& c)
{
  CavityFillingParameters p;
  p.method = boundaryMethod(c);
  p.fit = fitMethod(c);
  p.loops.link_radius = positive(c, "link_radius");
  p.loops.max_void_turn = positive(c, "max_void_turn");
  p.loops.min_loop_points = count(c, "min_loop_points", 3);
  p.loops.max_centroid_gap = positive(c, "max_centroid_gap");
  p.loops.max_void_gap = positive(c, "max_void_gap");
  p.loops.sampling_gap_diameter = positive(c, "sampling_gap_diameter");
  p.fill_openings = c.boolean("fill_openings");
  p.min_sample_clearance = c.number("min_sample_clearance");
  p.max_fit_residual = c.length("max_fit_residual");
  p.extraction.max_extension_distance = c.length("max_extension_distance");
  p.extraction.forbidden_direction_angle = c.number("forbidden_direction_angle");
  p.extraction.absorb_distance = c.length("absorb_distance");
  p.extraction.min_cavity_points = static_cast<std::size_t>(c.number("min_cavity_points"));
  p.extraction.max_closure_gap = c.number("max_closure_gap");
  p.patch.degree_u = c.get("degree").degree[0];
  p.patch.degree_v = c.get("degree").degree[1];
  p.patch.max_auto_degree = static_cast<int>(count(c, "max_degree", 1));
  if (p.patch.max_auto_degree > 6)
    throw ConfigError(c.where() + ": key 'max_degree': expected a whole number from 1 to 6, got " +
                      std::to_string(p.patch.max_auto_degree));
  p.patch.boundary_weight = c.number("boundary_weight");
  p.patch.surrounding_weight = c.number("surrounding_weight");
  p.patch.uv_margin = c.number("uv_margin");
  p.patch.sampling_step = c.length("sampling_step");
  p.patch.rim_band = c.length("rim_band");
  p.patch.normal_weight = c.number("normal_weight");
  if (!(p.patch.normal_weight >= 0.0) || p.patch.normal_weight > 1e6)
    throw ConfigError(c.where() + ": key 'normal_weight': expected a number from 0 to 1e6");
  p.patch.robust_iterations = static_cast<int>(count(c, "robust_iterations", 0));
  p.patch.sampling_spacing = positive(c, "sampling_spacing");
  p.max_cavity_diameter = c.length("max_cavity_diameter");
  p.max_boundary_normal_angle = c.number("max_boundary_normal_angle");
  p.loops.max_normal_angle = p.max_boundary_normal_angle;
  p.min_empty_fraction = c.number("min_empty_fraction");
  p.max_rim_tilt = positive(c, "max_rim_tilt");
  return p;
}

/// Cavity extraction and filling (paper Sec. 3.6, 3.7). Uses the boundary (and the
/// method) of a preceding boundary_selection stage, or runs the selection of its own
/// `method` at its defaults.
class FillStage : public Stage {
public:
  explicit FillStage(const StageConfig& config) : parameters_(fillParameters(config)) {}

  void
  run(RunState& state) const override
  {
    CavityFilling<PipelinePoint> fill;
    fill.setParameters(parameters_);
    fill.setAmd(state.amd);
    fill.setNumberOfThreads(state.threads);
    fill.setInputCloud(state.cloud);
    fill.setSearchMethod(state.search());
    fill.setProgressCallback([&state](std::size_t done, std::size_t total) {
      reportProgress(state, "fill", total ? double(done) / double(total) : 1.0);
    });
    if (state.boundary_current) {
      CavityFillingParameters p = parameters_;
      p.method = state.boundary_method;
      fill.setParameters(p);
      fill.setBoundaryIndices(state.boundary, state.rim_maps);
    }
    const std::vector<CavityOverride>* overrides = &state.overrides;
    const double amd = state.amd;
    fill.setPatchOverride([overrides, amd](const Cavity& cavity, const Eigen::Vector3d& centroid,
                                           PatchParameters& patch) {
      for (const CavityOverride& o : *overrides) // later entries win
        if (o.selects(cavity, centroid, amd))
          o.apply(patch, amd);
    });

    const std::size_t before = state.cloud->size();
    auto out = std::make_shared<PipelineCloud>();
    fill.filter(*out);
    if (!state.boundary_current) {
      state.wedge_angles = fill.getWedgeAngles();
      state.centroid_offsets = fill.getCentroidOffsets();
      state.rim_maps = fill.getRimMaps();
      state.boundary_method = parameters_.method;
      state.boundary = fill.getBoundaryIndices();
      state.maps_cloud = state.cloud;
    }
    state.cavity_sets = fill.getCavities();
    state.labels.resize(before, -1);
    const auto& labels = fill.getCavityLabels();
    state.labels.insert(state.labels.end(), labels.begin() + static_cast<std::ptrdiff_t>(before), labels.end());
    state.cloud = out;
    state.cavities = fill.getReport();
    state.boundary_current = false;
  }

private:
  CavityFillingParameters parameters_;
};

} // namespace

StageInfo
fill()
{
  std::vector<KeySpec> keys{
      {"method", KeyType::Text, "robust",
       "robust (loops as classified components) or paper (polyline growth); a preceding "
       "boundary_selection's method wins"},
      {"fit", KeyType::Text, "band",
       "band (height field fitted to the rim band: bending energy, Huber weights, normals, degree and smoothing by "
       "cross-validation) or paper (boundary and surrounding points, Sec. 3.7)"},
      {"link_radius", KeyType::Number, "4.0", "robust: boundary points this many h apart join one loop; reference 3-5"},
      {"max_void_turn", KeyType::Angle, "0.6 pi", "robust: linked points' void directions differ by less"},
      {"min_loop_points", KeyType::Integer, "6", "robust: smaller loops are dropped as noise"},
      {"max_centroid_gap", KeyType::Angle, "0.35 pi",
       "robust: a loop leaving no wider gap around its centre (and void directions covering the circle) is closed"},
      {"max_void_gap", KeyType::Angle, "0.5 pi", "robust: see max_centroid_gap"},
      {"sampling_gap_diameter", KeyType::Number, "4", "robust: holes at most this many h across are sampling gaps"},
      {"fill_openings", KeyType::Boolean, "false", "robust: fill openings (the surface curls inward: mouths) too"},
      {"min_sample_clearance", KeyType::Number, "0.5",
       "robust: samples closer than this many spacings to a measured point are dropped (and those surrounded by measured points within 2 spacings)"},
      {"max_fit_residual", KeyType::Length, "1.5 amd",
       "robust: cavities whose patch misses its fitting points by a larger RMS are not filled"},
      {"max_extension_distance", KeyType::Length, "10 amd", "paper: d_maxExtnd; reference > 2.95 amd"},
      {"forbidden_direction_angle", KeyType::Angle, "0.048 pi", "paper: phi_forbidDir; reference 0-0.17 pi"},
      {"absorb_distance", KeyType::Length, "2 amd", "paper: boundary strip points this close join the cavity"},
      {"min_cavity_points", KeyType::Integer, "10", "paper: smaller cavities are dropped as noise"},
      {"max_closure_gap", KeyType::Angle, "0.25 pi",
       "paper: a rim band leaving no wider angular gap around its centroid is closed"},
      {"max_cavity_diameter", KeyType::Length, "150 amd", "gate: wider rims (a partial scan's edge) are not filled"},
      {"max_boundary_normal_angle", KeyType::Angle, "80 deg", "gate: 90 % of rim normals within this of the plane normal"},
      {"min_empty_fraction", KeyType::Number, "0.1", "gate: share of patch samples with no measured point within 1 amd"},
      {"max_rim_tilt", KeyType::Angle, "30 deg",
       "band fit gate: largest median angle of the rim normals to the cavity plane's normal (the surface curves away)"}};
  const std::vector<KeySpec> patch = patchKeys();
  keys.insert(keys.end(), patch.begin(), patch.end());
  return {"fill",
          "cavity extraction and Bezier patch filling with the gate (paper 3.6, 3.7); per-cavity overrides apply",
          keys, [](const StageConfig& c) { return std::make_unique<FillStage>(c); }};
}

} // namespace crass::stages
