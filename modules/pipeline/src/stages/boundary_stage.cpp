#include "stages.h"

#include <crass/filters/boundary_selection.h>
#include <crass/filters/robust_boundary_selection.h>
#include <crass/pipeline/errors.h>

#include <cmath>

namespace crass::stages {

BoundaryMethod
boundaryMethod(const StageConfig& c)
{
  const std::string& m = c.get("method").text;
  if (m == "robust")
    return BoundaryMethod::Robust;
  if (m == "paper")
    return BoundaryMethod::Paper;
  throw ConfigError(c.where() + ": key 'method': expected robust or paper, got '" + m + "'");
}

std::size_t
count(const StageConfig& c, const std::string& key, double min)
{
  const double x = c.number(key);
  if (!(x >= min) || x > 1e6)
    throw ConfigError(c.where() + ": key '" + key + "': expected a whole number from " +
                      std::to_string(static_cast<long>(min)) + " to 1000000, got " + std::to_string(x));
  return static_cast<std::size_t>(x);
}

double
positive(const StageConfig& c, const std::string& key)
{
  const double x = c.number(key);
  if (!(x > 0.0) || !std::isfinite(x))
    throw ConfigError(c.where() + ": key '" + key + "': expected a positive number, got " + std::to_string(x));
  return x;
}

namespace {

BoundarySelectionParameters
paperParameters(const StageConfig& c)
{
  BoundarySelectionParameters p;
  p.distance_radius = c.length("distance_radius");
  p.distance_threshold = c.length("distance_threshold");
  p.angle_radius = c.length("angle_radius");
  p.wedge_angle_threshold = c.number("wedge_angle_threshold");
  p.compute_all_wedge_angles = c.boolean("all_wedge_angles");
  return p;
}

RobustBoundaryParameters
robustParameters(const StageConfig& c)
{
  RobustBoundaryParameters p;
  p.neighbours = static_cast<int>(count(c, "neighbours", 3));
  p.spacing_neighbours = static_cast<int>(count(c, "spacing_neighbours", 0));
  p.strong_gap_angle = positive(c, "strong_gap_angle");
  p.strong_empty_circle = positive(c, "strong_empty_circle");
  p.weak_gap_angle = positive(c, "weak_gap_angle");
  p.weak_empty_circle = positive(c, "weak_empty_circle");
  p.hysteresis_radius = positive(c, "hysteresis_radius");
  return p;
}

/// Boundary-point selection, robust (default) or the paper's (Sec. 3.5); a
/// following fill uses its boundary and maps.
class BoundaryStage : public Stage {
public:
  explicit BoundaryStage(const StageConfig& config)
  : method_(boundaryMethod(config)), paper_(paperParameters(config)), robust_(robustParameters(config))
  {}

  void
  run(RunState& state) const override
  {
    state.rim_maps.reset();
    state.wedge_angles.clear();
    state.centroid_offsets.clear();
    if (method_ == BoundaryMethod::Robust) {
      RobustBoundarySelection<PipelinePoint> select;
      select.setParameters(robust_);
      select.setNumberOfThreads(state.threads);
      select.setInputCloud(state.cloud);
      select.setSearchMethod(state.search());
      select.filter(state.boundary);
      state.rim_maps = select.getMaps();
      state.wedge_angles = state.rim_maps->gap_angle;
    }
    else {
      BoundarySelection<PipelinePoint> select;
      select.setParameters(paper_);
      select.setAmd(state.amd);
      select.setNumberOfThreads(state.threads);
      select.setInputCloud(state.cloud);
      select.setSearchMethod(state.search());
      select.filter(state.boundary);
      state.wedge_angles = select.getWedgeAngles();
      state.centroid_offsets = select.getCentroidOffsets();
    }
    state.boundary_method = method_;
    state.maps_cloud = state.cloud;
    state.boundary_current = true;
  }

private:
  BoundaryMethod method_;
  BoundarySelectionParameters paper_;
  RobustBoundaryParameters robust_;
};

} // namespace

StageInfo
boundarySelection()
{
  return {"boundary_selection",
          "boundary points: the robust tangent-plane test (default) or the paper's centroid-distance "
          "and wedge-angle tests (3.5); maps for the viewer",
          {{"method", KeyType::Text, "robust",
            "robust (k nearest neighbours in the tangent plane, local spacing, hysteresis) or paper"},
           {"neighbours", KeyType::Integer, "24", "robust: k nearest neighbours; reference 16-32"},
           {"spacing_neighbours", KeyType::Integer, "6",
            "robust: neighbours averaged into the local spacing h"},
           {"strong_gap_angle", KeyType::Angle, "0.5 pi", "robust: gap angle of a strong point; reference 0.45-0.6 pi"},
           {"strong_empty_circle", KeyType::Number, "1.25",
            "robust: empty-circle radius of a strong point, in h; reference 1.1-1.6"},
           {"weak_gap_angle", KeyType::Angle, "0.4 pi", "robust: gap angle of a weak point"},
           {"weak_empty_circle", KeyType::Number, "0.9", "robust: empty-circle radius of a weak point, in h"},
           {"hysteresis_radius", KeyType::Number, "2.0",
            "robust: weak points within this many h of a kept point are kept"},
           {"distance_radius", KeyType::Length, "1.5 amd", "paper: r_dist; reference 1.25-1.75 amd"},
           {"distance_threshold", KeyType::Length, "0.3 amd", "paper: eps_dist; reference 0.2-0.6 amd"},
           {"angle_radius", KeyType::Length, "1.5 amd", "paper: r_ang; reference 1.25-1.75 amd"},
           {"wedge_angle_threshold", KeyType::Angle, "0.48 pi", "paper: eps_bangle; reference 0.4-0.9 pi"},
           {"all_wedge_angles", KeyType::Boolean, "false",
            "paper: compute alpha_max for every point (full wedge-angle map), not only the distance-test survivors"}},
          [](const StageConfig& c) { return std::make_unique<BoundaryStage>(c); }};
}

} // namespace crass::stages
