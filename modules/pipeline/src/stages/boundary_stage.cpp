#include "stages.h"

#include <crass/filters/boundary_selection.h>
#include <crass/filters/robust_boundary_selection.h>

namespace crass::stages {

const std::vector<std::pair<std::string, BoundaryMethod>>&
boundaryMethods()
{
  static const std::vector<std::pair<std::string, BoundaryMethod>> names{{"robust", BoundaryMethod::Robust},
                                                                         {"paper", BoundaryMethod::Paper}};
  return names;
}

namespace {

constexpr double kPi = EIGEN_PI;

/// The boundary stage sets both selections' parameters; `method` picks one.
struct BoundaryStageParameters {
  BoundaryMethod method = BoundaryMethod::Robust;
  BoundarySelectionParameters paper;
  RobustBoundaryParameters robust;
};

using P = BoundaryStageParameters;

const ParameterTable<P>&
boundaryTable()
{
  static const ParameterTable<P> rows{
      bindEnum<P>(KeySpec{"method", KeyType::Enum, "robust",
                          "robust (k nearest neighbours in the tangent plane, local spacing, hysteresis) or paper"},
                  "", boundaryMethods(), &P::method),
      bindField<P>(KeySpec{"neighbours", KeyType::Integer, "24", "robust: k nearest neighbours"}
                       .in(Range::closed(3, 256))
                       .ref("16-32 (fewer flag the interior, more lose small holes)"),
                   "RobustBoundaryParameters::neighbours", &P::robust, &RobustBoundaryParameters::neighbours),
      bindField<P>(
          KeySpec{"spacing_neighbours", KeyType::Integer, "6", "robust: neighbours whose spacings give the median h"}
              .in(Range::closed(0, 64)),
          "RobustBoundaryParameters::spacing_neighbours", &P::robust, &RobustBoundaryParameters::spacing_neighbours),
      bindField<P>(KeySpec{"strong_gap_angle", KeyType::Angle, "0.5 pi", "robust: gap angle of a strong point"}
                       .in(Range::above(0, 2 * kPi))
                       .ref("0.45-0.6 pi (interior points: 0.15-0.45 pi)"),
                   "RobustBoundaryParameters::strong_gap_angle", &P::robust,
                   &RobustBoundaryParameters::strong_gap_angle),
      bindField<P>(
          KeySpec{"strong_empty_circle", KeyType::Number, "1.25", "robust: empty-circle radius of a strong point, in h"}
              .in(Range::above(0, 100))
              .ref("1.1-1.6 (interior of blue noise 0.55-0.9; rims 0.9-5)"),
          "RobustBoundaryParameters::strong_empty_circle", &P::robust, &RobustBoundaryParameters::strong_empty_circle),
      bindField<P>(KeySpec{"weak_gap_angle", KeyType::Angle, "0.4 pi", "robust: gap angle of a weak point"}.in(
                       Range::above(0, 2 * kPi)),
                   "RobustBoundaryParameters::weak_gap_angle", &P::robust, &RobustBoundaryParameters::weak_gap_angle),
      bindField<P>(
          KeySpec{"weak_empty_circle", KeyType::Number, "0.9", "robust: empty-circle radius of a weak point, in h"}.in(
              Range::above(0, 100)),
          "RobustBoundaryParameters::weak_empty_circle", &P::robust, &RobustBoundaryParameters::weak_empty_circle),
      bindField<P>(KeySpec{"hysteresis_radius", KeyType::Number, "2.0",
                           "robust: weak points within this many h of a kept point are kept"}
                       .in(Range::above(0, 20)),
                   "RobustBoundaryParameters::hysteresis_radius", &P::robust,
                   &RobustBoundaryParameters::hysteresis_radius),
      bindField<P>(KeySpec{"distance_radius", KeyType::Length, "1.5 amd", "paper: neighbourhood of the centroid test"}
                       .in(Range::above(0, 20))
                       .paper("r_dist")
                       .ref("1.25-1.75 amd"),
                   "BoundarySelectionParameters::distance_radius", &P::paper,
                   &BoundarySelectionParameters::distance_radius),
      bindField<P>(KeySpec{"distance_threshold", KeyType::Length, "0.3 amd",
                           "paper: minimum offset from the neighbourhood centroid"}
                       .in(Range::above(0, 20))
                       .paper("eps_dist")
                       .ref("0.2-0.6 amd"),
                   "BoundarySelectionParameters::distance_threshold", &P::paper,
                   &BoundarySelectionParameters::distance_threshold),
      bindField<P>(KeySpec{"angle_radius", KeyType::Length, "1.5 amd", "paper: neighbourhood of the wedge-angle test"}
                       .in(Range::above(0, 20))
                       .paper("r_ang")
                       .ref("1.25-1.75 amd"),
                   "BoundarySelectionParameters::angle_radius", &P::paper, &BoundarySelectionParameters::angle_radius),
      bindField<P>(KeySpec{"wedge_angle_threshold", KeyType::Angle, "0.48 pi",
                           "paper: minimum alpha_max of a boundary point"}
                       .in(Range::above(0, 2 * kPi))
                       .paper("eps_bangle")
                       .ref("0.4-0.9 pi"),
                   "BoundarySelectionParameters::wedge_angle_threshold", &P::paper,
                   &BoundarySelectionParameters::wedge_angle_threshold),
      bindField<P>(KeySpec{"all_wedge_angles", KeyType::Boolean, "false",
                           "paper: compute alpha_max for every point (the full map for the viewer), not only the "
                           "distance-test survivors"},
                   "BoundarySelectionParameters::compute_all_wedge_angles", &P::paper,
                   &BoundarySelectionParameters::compute_all_wedge_angles)};
  return rows;
}

/// Boundary-point selection, robust (default) or the paper's (Sec. 3.5); a
/// following fill uses its boundary and maps.
class BoundaryStage : public Stage {
public:
  explicit BoundaryStage(const StageConfig& config) : p_(build(boundaryTable(), config)) {}

  void
  run(RunState& state) const override
  {
    SelectionResult result;
    result.cloud = state.cloud;
    result.method = p_.method;
    if (p_.method == BoundaryMethod::Robust) {
      RobustBoundarySelection<PipelinePoint> select;
      select.setParameters(p_.robust);
      configureFromState(select, state);
      if (state.neighbours && state.neighbours_cloud == state.cloud)
        select.setNeighbourTable(state.neighbours);
      select.filter(result.boundary);
      state.neighbours.reset(); // its memory (k indices per point) is not needed again
      result.rim_maps = select.getMaps();
      result.wedge_angles = result.rim_maps->gap_angle;
    }
    else {
      BoundarySelection<PipelinePoint> select;
      select.setParameters(p_.paper);
      configureFromState(select, state);
      select.filter(result.boundary);
      result.wedge_angles = select.getWedgeAngles();
      result.centroid_offsets = select.getCentroidOffsets();
    }
    state.selection = std::move(result);
  }

private:
  BoundaryStageParameters p_;
};

} // namespace

StageInfo
boundarySelection()
{
  return {"boundary_selection",
          "boundary points: the robust tangent-plane test (default) or the paper's centroid-distance "
          "and wedge-angle tests (3.5); maps for the viewer",
          specsOf(boundaryTable()), [](const StageConfig& c) { return std::make_unique<BoundaryStage>(c); }};
}

} // namespace crass::stages
