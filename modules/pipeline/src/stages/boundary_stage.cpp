#include "stages.h"

#include <crass/filters/boundary_selection.h>

namespace crass::stages {

namespace {

BoundarySelectionParameters
boundaryParameters(const StageConfig& c)
{
  BoundarySelectionParameters p;
  p.distance_radius = c.length("distance_radius");
  p.distance_threshold = c.length("distance_threshold");
  p.angle_radius = c.length("angle_radius");
  p.wedge_angle_threshold = c.number("wedge_angle_threshold");
  p.compute_all_wedge_angles = c.boolean("all_wedge_angles");
  return p;
}

/// Boundary-point selection (paper Sec. 3.5); a following fill uses its boundary.
class BoundaryStage : public Stage {
public:
  explicit BoundaryStage(const StageConfig& config) : parameters_(boundaryParameters(config)) {}

  void
  run(RunState& state) const override
  {
    BoundarySelection<PipelinePoint> select;
    select.setParameters(parameters_);
    select.setAmd(state.amd);
    select.setNumberOfThreads(state.threads);
    select.setInputCloud(state.cloud);
    select.setSearchMethod(state.search());
    select.filter(state.boundary);
    state.wedge_angles = select.getWedgeAngles();
    state.centroid_offsets = select.getCentroidOffsets();
    state.maps_cloud = state.cloud;
    state.boundary_current = true;
  }

private:
  BoundarySelectionParameters parameters_;
};

} // namespace

StageInfo
boundarySelection()
{
  return {"boundary_selection",
          "boundary points by the centroid-distance and wedge-angle tests (paper 3.5); maps for the viewer",
          {{"distance_radius", KeyType::Length, "1.5 amd", "r_dist; reference 1.25-1.75 amd"},
           {"distance_threshold", KeyType::Length, "0.3 amd", "eps_dist; reference 0.2-0.6 amd"},
           {"angle_radius", KeyType::Length, "1.5 amd", "r_ang; reference 1.25-1.75 amd"},
           {"wedge_angle_threshold", KeyType::Angle, "0.48 pi", "eps_bangle; reference 0.4-0.9 pi"},
           {"all_wedge_angles", KeyType::Boolean, "false",
            "compute alpha_max for every point (full wedge-angle map), not only the distance-test survivors"}},
          [](const StageConfig& c) { return std::make_unique<BoundaryStage>(c); }};
}

} // namespace crass::stages
