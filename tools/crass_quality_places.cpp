#include "crass_quality_places.h"

#include <crass/assess/assessment_mesh.h>

#include <pcl/common/point_tests.h>

#include <map>
#include <stdexcept>
#include <string>

namespace crass::quality {

NewPointPlaces
placeNewPoints(const pcl::PointCloud<pcl::PointNormal>& filled,
               const std::vector<int>& labels,
               const std::vector<NewPointError>& assessed,
               const SurfaceMesh& mesh,
               bool closed,
               double amd,
               unsigned threads)
{
  NewPointPlaces out;
  out.closed = closed;
  pcl::PointCloud<pcl::PointNormal> with;
  std::vector<int> with_labels;
  const bool on_mesh = mesh.triangles && mesh.vertices;
  if (on_mesh) {
    with = *mesh.vertices;
    with_labels.assign(with.size(), -1);
  }
  for (std::size_t i = 0; i < filled.size() && i < labels.size(); ++i)
    if (labels[i] >= 0 && pcl::isFinite(filled[i])) {
      out.points.push_back({labels[i], false});
      if (on_mesh) {
        with.push_back(filled[i]);
        with_labels.push_back(labels[i]);
      }
    }
  if (on_mesh) {
    MeshAssessmentInput in;
    in.vertices = mesh.vertices;
    in.triangles = mesh.triangles;
    in.filled = &with;
    in.filled_labels = &with_labels;
    MeshAssessmentParameters p;
    p.amd = amd;
    p.threads = threads;
    const MeshAssessment m = assessMeshFill(in, p);
    if (m.places.size() != out.points.size())
      throw std::logic_error("placeNewPoints: the mesh placed " + std::to_string(m.places.size()) + " of " +
                             std::to_string(out.points.size()) + " new points");
    for (std::size_t s = 0; s < out.points.size(); ++s)
      out.points[s].stray = m.places[s] == MeshPointPlace::FalseFill || m.places[s] == MeshPointPlace::PastRim;
    out.past_rim = m.past_rim;
    out.closed = out.closed || m.loops.empty();
    return out;
  }
  if (assessed.size() != out.points.size())
    throw std::logic_error("placeNewPoints: " + std::to_string(assessed.size()) + " assessed points for " +
                           std::to_string(out.points.size()) + " new points");
  for (std::size_t s = 0; s < out.points.size(); ++s) {
    const bool past = !closed && assessed[s].past_rim;
    out.points[s].stray = assessed[s].off_surface || past;
    out.past_rim += past ? 1 : 0;
  }
  return out;
}

FillSplit
splitFalseFills(const MatchResult& match, const NewPointPlaces& places, double stray_share)
{
  std::map<int, std::pair<std::size_t, std::size_t>> counts; // loop id: (new points, strays)
  for (int id : match.unmatched_filled)
    counts[id] = {0, 0};
  for (const NewPointPlace& p : places.points) {
    const auto it = counts.find(p.loop);
    if (it == counts.end())
      continue;
    ++it->second.first;
    it->second.second += p.stray ? 1 : 0;
  }
  FillSplit split;
  for (const auto& [id, c] : counts) {
    if (c.first > 0 && double(c.second) <= stray_share * double(c.first))
      ++split.gap_fills;
    else
      ++split.false_fills;
  }
  return split;
}

} // namespace crass::quality
