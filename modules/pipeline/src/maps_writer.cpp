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
  const std::size_t n = state.maps_cloud ? state.maps_cloud->size() : 0;
  MapsValues values;
  values.alpha_max = perPoint(state.wedge_angles, n);
  values.centroid_offset = perPoint(state.centroid_offsets, n);
  values.boundary.assign(n, 0);
  for (pcl::index_t i : state.boundary)
    values.boundary[static_cast<std::size_t>(i)] = 1;
  values.cavity.assign(n, -1);
  for (const Cavity& c : state.cavity_sets)
    for (pcl::index_t i : c.boundary)
      values.cavity[static_cast<std::size_t>(i)] = c.id;
  if (state.rim_maps && state.rim_maps->size() == n) {
    values.empty_circle = state.rim_maps->empty_circle;
    values.local_spacing = state.rim_maps->local_spacing;
    values.strength = state.rim_maps->strength;
  }
  return values;
}

void
detail::writeMaps(const std::string& path, const RunState& state)
{
  if (!state.maps_cloud)
    throw IoError(path + ": no boundary selection ran, so there are no maps to write");
  saveMaps(path, *state.maps_cloud, mapsOf(state));
}

} // namespace crass
