#include "report.h"

#include <crass/io/atomic_file.h>

#include <cstring>
#include <sstream>

namespace crass::detail {

void
writeMaps(const std::string& path, const RunState& state)
{
  if (!state.maps_cloud)
    throw IoError(path + ": no boundary selection ran, so there are no maps to write");
  const PipelineCloud& cloud = *state.maps_cloud;
  const std::size_t n = cloud.size();
  std::vector<std::uint8_t> boundary(n, 0);
  for (pcl::index_t i : state.boundary)
    boundary[static_cast<std::size_t>(i)] = 1;
  std::vector<int> cavity(n, -1);
  for (const Cavity& c : state.cavity_sets)
    for (pcl::index_t i : c.boundary)
      cavity[static_cast<std::size_t>(i)] = c.id;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // The robust test's maps follow when it ran: empty_circle (in local spacings),
  // local_spacing (cloud units), strength (0 none, 1 weak, 2 strong).
  const RimMaps* rim = state.rim_maps && state.rim_maps->size() == n ? state.rim_maps.get() : nullptr;

  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment crass maps: alpha_max (radians), "
            "centroid_offset (cloud units), boundary (0/1), cavity (-1 or the cavity id of a "
            "boundary point)"
         << (rim ? ", empty_circle (local spacings), local_spacing (cloud units), strength (0 none, 1 "
                   "weak, 2 strong)"
                 : "")
         << "\nelement vertex " << n
         << "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty "
            "float ny\nproperty float nz\nproperty float alpha_max\nproperty float "
            "centroid_offset\nproperty uchar boundary\nproperty int cavity\n"
         << (rim ? "property float empty_circle\nproperty float local_spacing\nproperty uchar strength\n" : "")
         << "end_header\n";
  writeFileAtomically(path, [&](std::ostream& out) {
    const std::string text = header.str();
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    const std::size_t width = 8 * 4 + 1 + 4 + (rim ? 2 * 4 + 1 : 0);
    std::vector<char> buffer(width * 4096);
    for (std::size_t first = 0; first < n; first += 4096) {
      const std::size_t count = std::min<std::size_t>(4096, n - first);
      char* w = buffer.data();
      for (std::size_t i = first; i < first + count; ++i) {
        const auto& p = cloud[i];
        const float values[8] = {p.x, p.y, p.z, p.normal_x, p.normal_y, p.normal_z,
                                 i < state.wedge_angles.size() ? state.wedge_angles[i] : nan,
                                 i < state.centroid_offsets.size() ? state.centroid_offsets[i] : nan};
        std::memcpy(w, values, sizeof values);
        w += sizeof values;
        *w++ = static_cast<char>(boundary[i]);
        std::memcpy(w, &cavity[i], 4);
        w += 4;
        if (rim) {
          const float extra[2] = {rim->empty_circle[i], rim->local_spacing[i]};
          std::memcpy(w, extra, sizeof extra);
          w += sizeof extra;
          *w++ = static_cast<char>(rim->strength[i]);
        }
      }
      out.write(buffer.data(), static_cast<std::streamsize>(count * width));
    }
  });
}

} // namespace crass::detail
