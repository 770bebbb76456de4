// The maps of a run: what the last boundary selection left in the run state, as
// the maps file holds them (crass/pipeline/maps_file.h).

#include "report.h"

#include <crass/io/atomic_file.h>
#include <crass/pipeline/maps_file.h>
#include <crass/pipeline/run_state.h>

#include <algorithm>
#include <limits>

namespace crass {

namespace {

/// The first `n` values of `map`, NaN where it has none.
std::vector<float>
perPoint(const std::vector<float>& map, std::size_t n)
{
  std::vector<float> values(n, std::numeric_limits<float>::quiet_NaN());
  std::copy_n(map.begin(), std::min(n, map.size()), values.begin());
  return values;
}

} // namespace

MapsValues
mapsOf(const RunState& state)
{
  MapsValues values;
  if (!state.selection)
    return values;
  const SelectionResult& selection = *state.selection;
  const std::size_t n = selection.cloud->size();
  values.alpha_max = perPoint(selection.wedge_angles, n);
  values.centroid_offset = perPoint(selection.centroid_offsets, n);
  values.boundary.assign(n, 0);
  for (pcl::index_t i : selection.boundary)
    values.boundary[static_cast<std::size_t>(i)] = 1;
  values.cavity.assign(n, -1);
  for (const Cavity& c : selection.loops)
    for (pcl::index_t i : c.boundary)
      values.cavity[static_cast<std::size_t>(i)] = c.id;
  if (selection.rim_maps && selection.rim_maps->size() == n) {
    values.empty_circle = selection.rim_maps->empty_circle;
    values.local_spacing = selection.rim_maps->local_spacing;
    values.strength = selection.rim_maps->strength;
  }
  return values;
}

void
detail::writeMaps(const std::string& path, const RunState& state)
{
  if (!state.selection)
    throw IoError(path, "no boundary selection ran, so there are no maps to write");
  saveMaps(path, *state.selection->cloud, mapsOf(state));
}

} // namespace crass
