#include <crass/io/atomic_file.h>
#include <crass/io/ply_writer.h>

#include <pcl/type_traits.h>
#include <pcl/point_types.h>

#include <cstring>
#include <sstream>

namespace crass {

template <typename PointT>
void
writePly(const std::string& path, const pcl::PointCloud<PointT>& cloud, const std::vector<int>* cavity_labels)
{
  constexpr bool has_normal = pcl::traits::has_normal_v<PointT>;
  constexpr bool has_colour = pcl::traits::has_color_v<PointT>;
  if (cavity_labels && cavity_labels->size() != cloud.size())
    throw IoError(path + ": " + std::to_string(cavity_labels->size()) + " cavity labels for " +
                  std::to_string(cloud.size()) + " points");
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment written by crass\nelement vertex "
         << cloud.size() << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (has_normal)
    header << "property float nx\nproperty float ny\nproperty float nz\n";
  if (has_colour)
    header << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (cavity_labels)
    header << "property int cavity\n";
  header << "end_header\n";

  writeFileAtomically(path, [&](std::ostream& out) {
    const std::string text = header.str();
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    // Records are packed into one buffer per block of points: no per-point stream call.
    constexpr std::size_t record = 12 + (has_normal ? 12 : 0) + (has_colour ? 3 : 0);
    const std::size_t width = record + (cavity_labels ? 4 : 0);
    constexpr std::size_t block = 65536;
    std::vector<char> buffer(block * width);
    for (std::size_t first = 0; first < cloud.size(); first += block) {
      const std::size_t count = std::min(block, cloud.size() - first);
      char* w = buffer.data();
      for (std::size_t i = first; i < first + count; ++i) {
        const PointT& p = cloud[i];
        std::memcpy(w, &p.x, 4);
        std::memcpy(w + 4, &p.y, 4);
        std::memcpy(w + 8, &p.z, 4);
        w += 12;
        if constexpr (has_normal) {
          std::memcpy(w, &p.normal_x, 4);
          std::memcpy(w + 4, &p.normal_y, 4);
          std::memcpy(w + 8, &p.normal_z, 4);
          w += 12;
        }
        if constexpr (has_colour) {
          w[0] = static_cast<char>(p.r);
          w[1] = static_cast<char>(p.g);
          w[2] = static_cast<char>(p.b);
          w += 3;
        }
        if (cavity_labels) {
          std::memcpy(w, &(*cavity_labels)[i], 4);
          w += 4;
        }
      }
      out.write(buffer.data(), static_cast<std::streamsize>(count * width));
    }
  });
}

template void writePly(const std::string&, const pcl::PointCloud<pcl::PointXYZ>&, const std::vector<int>*);
template void writePly(const std::string&, const pcl::PointCloud<pcl::PointNormal>&, const std::vector<int>*);
template void writePly(const std::string&, const pcl::PointCloud<pcl::PointXYZRGBNormal>&, const std::vector<int>*);

} // namespace crass
