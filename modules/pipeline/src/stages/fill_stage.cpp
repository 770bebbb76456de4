#include "stages.h"

#include <crass/filters/cavity_extraction.h>
#include <crass/filters/cavity_filling.h>
#include <crass/pipeline/cavity_override.h>

namespace crass::stages {

namespace {
constexpr double kPi = EIGEN_PI;
} // namespace

const std::vector<std::pair<std::string, FitMethod>>&
fitMethods()
{
  static const std::vector<std::pair<std::string, FitMethod>> names{{"band", FitMethod::Band},
                                                                    {"paper", FitMethod::Paper}};
  return names;
}

const ParameterTable<PatchParameters>&
patchTable()
{
  using Q = PatchParameters;
  static const ParameterTable<Q> rows{
      custom<Q>(
          KeySpec{"degree", KeyType::Degree, "auto",
                  "Bezier degrees [N, M] (1-6), or auto: N = M chosen per cavity by cross-validation on the "
                  "rim (band fit: degree 1..max_degree and the smoothing; paper fit: "
                  "chooseDegreeByCrossValidation)"}
              .paper("N, M")
              .ref("paper: 2 or 3"),
          "PatchParameters::degree_u, degree_v",
          [](Q& p, const Value& v) {
            p.degree_u = v.degree[0];
            p.degree_v = v.degree[1];
          },
          [](const Q& p) {
            Value v;
            v.type = KeyType::Degree;
            v.degree = {{p.degree_u, p.degree_v}};
            return v;
          }),
      bindField<Q>(KeySpec{"max_degree", KeyType::Integer, "6", "auto: the highest degree tried"}.in(
                       Range::closed(1, 6)),
                   "PatchParameters::max_auto_degree", &Q::max_auto_degree),
      bindField<Q>(KeySpec{"boundary_weight", KeyType::Number, "1.5", "weight of the boundary points in the fit"}
                       .in(Range::closed(0, 1e6))
                       .paper("mu_b"),
                   "PatchParameters::boundary_weight", &Q::boundary_weight),
      bindField<Q>(KeySpec{"rim_band", KeyType::Length, "4 amd",
                           "band fit: width of the band of measured points round the rim the patch is fitted to "
                           "(at least 3 h)"}
                       .in(Range::above(0, 20))
                       .ref("3-6 amd"),
                   "PatchParameters::rim_band", &Q::rim_band),
      bindField<Q>(KeySpec{"normal_weight", KeyType::Number, "1.0",
                           "band fit: weight of the band's normals against its positions, in h^2 (0: positions only)"}
                       .in(Range::closed(0, 1e6))
                       .ref("0-4"),
                   "PatchParameters::normal_weight", &Q::normal_weight),
      bindField<Q>(KeySpec{"robust_iterations", KeyType::Integer, "4",
                           "band fit: rounds of Huber reweighting (0: plain least squares)"}
                       .in(Range::closed(0, 100)),
                   "PatchParameters::robust_iterations", &Q::robust_iterations),
      bindField<Q>(KeySpec{"sampling_spacing", KeyType::Number, "1.0",
                           "band fit: spacing of the patch samples in local spacings h of the rim; with "
                           "max_cavity_diameter and rim_band it may give at most 4000000 samples per cavity (h taken "
                           "as the AMD)"}
                       .in(Range::above(0, 10))
                       .ref("0.8-1.2"),
                   "PatchParameters::sampling_spacing", &Q::sampling_spacing),
      bindField<Q>(KeySpec{"surrounding_weight", KeyType::Number, "1.0", "paper fit: weight of the surrounding points"}
                       .in(Range::closed(0, 1e6))
                       .paper("mu_r"),
                   "PatchParameters::surrounding_weight", &Q::surrounding_weight),
      bindField<Q>(KeySpec{"uv_margin", KeyType::Number, "0.1",
                           "paper fit: enlargement of the bounding rectangle, a fraction of each side (the paper's "
                           "10 %)"}
                       .in(Range::closed(0, 2)),
                   "PatchParameters::uv_margin", &Q::uv_margin),
      bindField<Q>(KeySpec{"sampling_step", KeyType::Length, "1 amd",
                           "paper fit: spacing of the patch samples in the cavity plane; with max_cavity_diameter and "
                           "uv_margin it may give at most 4000000 samples per cavity"}
                       .in(Range::above(0, 100)),
                   "PatchParameters::sampling_step", &Q::sampling_step)};
  return rows;
}

namespace {

using P = CavityFillingParameters;
using L = LoopExtractionParameters;
using X = CavityExtractionParameters;

const ParameterTable<P>&
fillTable()
{
  static const ParameterTable<P> rows = [] {
    ParameterTable<P> t{
        bindEnum<P>(KeySpec{"method", KeyType::Enum, "robust",
                            "robust (loops as classified components) or paper (polyline growth); a preceding "
                            "boundary_selection's method wins"},
                    "CavityFillingParameters::method", boundaryMethods(), &P::method),
        bindEnum<P>(KeySpec{"fit", KeyType::Enum, "band",
                            "band (height field fitted to the rim band: bending energy, Huber weights, normals, "
                            "degree and smoothing by cross-validation) or paper (boundary and surrounding points, "
                            "Sec. 3.7)"},
                    "CavityFillingParameters::fit", fitMethods(), &P::fit),
        bindField<P>(KeySpec{"link_radius", KeyType::Number, "4.0",
                             "robust, in h: boundary points this close join one loop (scan lines need about 4)"}
                         .in(Range::above(0, 20))
                         .ref("3-5"),
                     "LoopExtractionParameters::link_radius", &P::loops, &L::link_radius),
        bindField<P>(
            KeySpec{"max_void_turn", KeyType::Angle, "0.6 pi",
                    "robust: linked points' void directions differ by less (the two sides of a thin strip stay "
                    "apart)"}
                .in(Range::above(0, kPi)),
            "LoopExtractionParameters::max_void_turn", &P::loops, &L::max_void_turn),
        bindField<P>(KeySpec{"min_loop_points", KeyType::Integer, "6", "robust: smaller loops are noise"}.in(
                         Range::closed(3, 1e6)),
                     "LoopExtractionParameters::min_loop_points", &P::loops, &L::min_loop_points),
        bindField<P>(KeySpec{"max_centroid_gap", KeyType::Angle, "0.35 pi",
                             "robust: a loop leaving no wider gap around its centre, with void directions covering the "
                             "circle, is closed even when its walk broke"}
                         .in(Range::above(0, 2 * kPi)),
                     "LoopExtractionParameters::max_centroid_gap", &P::loops, &L::max_centroid_gap),
        bindField<P>(KeySpec{"max_void_gap", KeyType::Angle, "0.5 pi", "robust: see max_centroid_gap"}.in(
                         Range::above(0, 2 * kPi)),
                     "LoopExtractionParameters::max_void_gap", &P::loops, &L::max_void_gap),
        bindField<P>(KeySpec{"sampling_gap_diameter", KeyType::Number, "4",
                             "robust, in h: holes at most this wide are reported as sampling gaps (filled)"}
                         .in(Range::above(0, 1000)),
                     "LoopExtractionParameters::sampling_gap_diameter", &P::loops, &L::sampling_gap_diameter),
        bindField<P>(KeySpec{"min_facing_away", KeyType::Number, "0.2",
                             "robust: rim normals spread past max_boundary_normal_angle face away from the rim's "
                             "centre (no opening: a convex part) when their mean cosine to it is at most minus this"}
                         .in(Range::closed(0, 1)),
                     "LoopExtractionParameters::min_facing_away", &P::loops, &L::min_facing_away),
        bindField<P>(KeySpec{"max_wrap_gap", KeyType::Angle, "0.5 pi",
                             "robust: such normals leaving no wider gap round their axis mark the open end of a limb "
                             "or a tube (outer rim); a wider gap, a hole wrapped round a limb"}
                         .in(Range::above(0, 2 * kPi)),
                     "LoopExtractionParameters::max_wrap_gap", &P::loops, &L::max_wrap_gap),
        bindField<P>(KeySpec{"fill_openings", KeyType::Boolean, "false",
                             "robust: fill openings (the surface curls inward: mouths) too"},
                     "CavityFillingParameters::fill_openings", &P::fill_openings),
        bindField<P>(
            KeySpec{"min_sample_clearance", KeyType::Number, "0.5",
                    "robust: patch samples closer than this many spacings to a measured point are dropped, and "
                    "so are those within 2 spacings with measured points all around"}
                .in(Range::closed(0, 10)),
            "CavityFillingParameters::min_sample_clearance", &P::min_sample_clearance),
        bindField<P>(KeySpec{"max_fit_residual", KeyType::Length, "1.5 amd",
                             "robust: a cavity whose patch misses its fitting points (RMS) by more is not filled "
                             "(fit_failed)"}
                         .in(Range::above(0, 1000)),
                     "CavityFillingParameters::max_fit_residual", &P::max_fit_residual),
        bindField<P>(KeySpec{"max_extension_distance", KeyType::Length, "10 amd",
                             "paper: longest polyline step; largest end gap of a closed loop"}
                         .in(Range::above(0, 100))
                         .paper("d_maxExtnd")
                         .ref("> 2.95 amd"),
                     "CavityExtractionParameters::max_extension_distance", &P::extraction, &X::max_extension_distance),
        bindField<P>(KeySpec{"forbidden_direction_angle", KeyType::Angle, "0.048 pi",
                             "paper: smallest admissible turn angle at a polyline end"}
                         .in(Range::closed(0, kPi))
                         .paper("phi_forbidDir")
                         .ref("0-0.17 pi"),
                     "CavityExtractionParameters::forbidden_direction_angle", &P::extraction,
                     &X::forbidden_direction_angle),
        bindField<P>(KeySpec{"absorb_distance", KeyType::Length, "2 amd",
                             "paper: boundary strip points this close join their cavity"}
                         .in(Range::closed(0, 100)),
                     "CavityExtractionParameters::absorb_distance", &P::extraction, &X::absorb_distance),
        bindField<P>(KeySpec{"min_cavity_points", KeyType::Integer, "10", "paper: smaller cavities are noise"}.in(
                         Range::closed(1, 1e6)),
                     "CavityExtractionParameters::min_cavity_points", &P::extraction, &X::min_cavity_points),
        bindField<P>(KeySpec{"max_closure_gap", KeyType::Angle, "0.25 pi",
                             "paper: a cavity whose polyline ends did not meet is closed when its rim band leaves no "
                             "wider angular gap around its centroid"}
                         .in(Range::above(0, 2 * kPi)),
                     "CavityExtractionParameters::max_closure_gap", &P::extraction, &X::max_closure_gap),
        bindField<P>(KeySpec{"max_cavity_diameter", KeyType::Length, "150 amd",
                             "gate: wider rims (a partial scan's edge) are not filled"}
                         .in(Range::above(0, 100000)),
                     "CavityFillingParameters::max_cavity_diameter", &P::max_cavity_diameter),
        custom<P>(
            KeySpec{"max_boundary_normal_angle", KeyType::Angle, "80 deg",
                    "gate: 90 % of the rim normals within this of the cavity plane's normal (robust: fewer "
                    "mark an opening, unless they face away from the rim's centre: see min_facing_away)"}
                .in(Range::closed(0, kPi)),
            "CavityFillingParameters::max_boundary_normal_angle, LoopExtractionParameters::max_normal_angle",
            [](P& p, const Value& v) { p.max_boundary_normal_angle = p.loops.max_normal_angle = v.number; },
            [](const P& p) {
              Value v;
              v.type = KeyType::Angle;
              // Both fields must agree for the default to be one value.
              v.number = p.max_boundary_normal_angle == p.loops.max_normal_angle ? p.max_boundary_normal_angle : -1.0;
              return v;
            }),
        bindField<P>(KeySpec{"min_empty_fraction", KeyType::Number, "0.1",
                             "gate: share of patch samples with no measured point within 1 amd"}
                         .in(Range::closed(0, 1)),
                     "CavityFillingParameters::min_empty_fraction", &P::min_empty_fraction),
        bindField<P>(
            KeySpec{"max_rim_tilt", KeyType::Angle, "30 deg",
                    "band fit gate: largest median angle of the rim normals to the cavity plane's normal; above "
                    "it the patch is a height field over the cylinder the band wraps round, else over a steep "
                    "plane or a dome (max_height_field_tilt)"}
                .in(Range::closed(0, kPi)),
            "CavityFillingParameters::max_rim_tilt", &P::max_rim_tilt),
        bindField<P>(KeySpec{"max_height_field_tilt", KeyType::Angle, "45 deg",
                             "band fit gate, past max_rim_tilt with no cylinder: largest angle of 90 % of the rim "
                             "normals to the axis of the narrowest cone round them (within it the patch is a height "
                             "field over the plane normal to that axis), else to the directions from the point their "
                             "normal lines meet nearest (a height field over those directions: a dome or a bowl); "
                             "above both the cavity is not filled"}
                         .in(Range::closed(0, 0.5 * kPi)),
                     "CavityFillingParameters::max_height_field_tilt", &P::max_height_field_tilt),
        bindField<P>(KeySpec{"small_cavity_diameter", KeyType::Length, "40 amd",
                             "band fit, a cavity no chart above serves: at most this wide, it is still a height "
                             "field over the narrowest cone's plane within max_small_cavity_tilt (0: never)"}
                         .in(Range::closed(0, 100000)),
                     "CavityFillingParameters::small_cavity_diameter", &P::small_cavity_diameter),
        bindField<P>(KeySpec{"max_small_cavity_tilt", KeyType::Angle, "65 deg",
                             "band fit, a cavity within small_cavity_diameter: largest angle of 90 % of the rim "
                             "normals to the axis of the narrowest cone round them (a rim round a ridge or a fold)"}
                         .in(Range::closed(0, 0.5 * kPi)),
                     "CavityFillingParameters::max_small_cavity_tilt", &P::max_small_cavity_tilt)};
    const ParameterTable<P> patch = nested(patchTable(), &P::patch);
    t.insert(t.end(), patch.begin(), patch.end());
    return t;
  }();
  return rows;
}

/// Cavity extraction and filling (paper Sec. 3.6, 3.7). Uses the boundary (and the
/// method) of a preceding boundary_selection stage, or runs the selection of its own
/// `method` at its defaults.
class FillStage : public Stage {
public:
  explicit FillStage(const StageConfig& config) : parameters_(build(fillTable(), config)) {}

  void
  run(RunState& state) const override
  {
    CavityFilling<PipelinePoint> fill;
    fill.setParameters(parameters_);
    configureFromState(fill, state);
    fill.setProgressCallback([&state](std::size_t done, std::size_t total) {
      reportProgress(state, "fill", total ? double(done) / double(total) : 1.0);
    });
    const SelectionResult* current = state.currentSelection();
    if (current) {
      CavityFillingParameters p = parameters_;
      p.method = current->method;
      fill.setParameters(p);
      fill.setBoundaryIndices(current->boundary, current->rim_maps);
    }
    const std::vector<CavityOverride>* overrides = &state.overrides;
    const double amd = state.amd;
    fill.setPatchOverride(
        [overrides, amd](const Cavity& cavity, const Eigen::Vector3d& centroid, PatchParameters& patch) {
          for (const CavityOverride& o : *overrides) // later entries win
            if (o.selects(cavity, centroid, amd))
              o.apply(patch, amd);
        });

    const std::size_t before = state.cloud->size();
    auto out = std::make_shared<PipelineCloud>();
    fill.filter(*out);
    if (!current)
      state.selection = ownSelection(fill, state.cloud);
    state.selection->loops = fill.getCavities();
    state.labels.resize(before, -1);
    const auto& labels = fill.getCavityLabels();
    state.labels.insert(state.labels.end(), labels.begin() + static_cast<std::ptrdiff_t>(before), labels.end());
    state.cloud = out;
    state.cavity_reports = fill.getReport();
  }

private:
  /// The selection the fill ran itself on `cloud` (no current one was given).
  SelectionResult
  ownSelection(const CavityFilling<PipelinePoint>& fill, const PipelineCloud::ConstPtr& cloud) const
  {
    SelectionResult result;
    result.cloud = cloud;
    result.method = parameters_.method;
    result.boundary = fill.getBoundaryIndices();
    result.wedge_angles = fill.getWedgeAngles();
    result.centroid_offsets = fill.getCentroidOffsets();
    result.rim_maps = fill.getRimMaps();
    return result;
  }

  CavityFillingParameters parameters_;
};

} // namespace

StageInfo
fill()
{
  return {"fill",
          "cavity extraction and Bezier patch filling with the gate (paper 3.6, 3.7); per-cavity overrides apply",
          specsOf(fillTable()), [](const StageConfig& c) { return std::make_unique<FillStage>(c); }};
}

} // namespace crass::stages
