#include "point_fields.h"
#include "scalar_type.h"
#include "text_scan.h"

#include <crass/io/atomic_file.h>
#include <crass/io/ply_writer.h>

#include <pcl/type_traits.h>

#include <algorithm>
#include <cstring>
#include <sstream>

namespace crass {

namespace {

/// What goes into the file; `normals` and `colour` are only honoured when the point
/// type has them.
struct PlyLayout {
  bool normals = false;
  bool colour = false;
  const std::vector<int>* cavity = nullptr;
  bool binary = true;
};

// Points are packed into a buffer per block: no per-point stream call.
constexpr std::size_t block_points = 65536;

template <typename PointT>
void
writeBinaryBody(std::ostream& out,
                const pcl::PointCloud<PointT>& cloud,
                const PlyLayout& layout)
{
  const std::size_t width = 12 + (layout.normals ? 12 : 0) + (layout.colour ? 3 : 0) +
                            (layout.cavity ? 4 : 0);
  std::vector<char> buffer(std::min(block_points, cloud.size()) * width);
  for (std::size_t first = 0; first < cloud.size(); first += block_points) {
    const std::size_t count = std::min(block_points, cloud.size() - first);
    char* w = buffer.data();
    for (std::size_t i = first; i < first + count; ++i) {
      const PointT& p = cloud[i];
      std::memcpy(w, &p.x, 4);
      std::memcpy(w + 4, &p.y, 4);
      std::memcpy(w + 8, &p.z, 4);
      w += 12;
      if constexpr (pcl::traits::has_normal_v<PointT>) {
        if (layout.normals) {
          std::memcpy(w, &p.normal_x, 4);
          std::memcpy(w + 4, &p.normal_y, 4);
          std::memcpy(w + 8, &p.normal_z, 4);
          w += 12;
        }
      }
      if constexpr (pcl::traits::has_color_v<PointT>) {
        if (layout.colour) {
          w[0] = static_cast<char>(p.r);
          w[1] = static_cast<char>(p.g);
          w[2] = static_cast<char>(p.b);
          w += 3;
        }
      }
      if (layout.cavity) {
        std::memcpy(w, &(*layout.cavity)[i], 4);
        w += 4;
      }
    }
    out.write(buffer.data(), static_cast<std::streamsize>(count * width));
  }
}

template <typename PointT>
void
writeAsciiBody(std::ostream& out,
               const pcl::PointCloud<PointT>& cloud,
               const PlyLayout& layout)
{
  std::string text;
  for (std::size_t first = 0; first < cloud.size(); first += block_points) {
    text.clear();
    const std::size_t count = std::min(block_points, cloud.size() - first);
    for (std::size_t i = first; i < first + count; ++i) {
      const PointT& p = cloud[i];
      for (float v : {p.x, p.y, p.z}) {
        detail::appendNumber(text, v);
        text += ' ';
      }
      if constexpr (pcl::traits::has_normal_v<PointT>) {
        if (layout.normals)
          for (float v : {p.normal_x, p.normal_y, p.normal_z}) {
            detail::appendNumber(text, v);
            text += ' ';
          }
      }
      if constexpr (pcl::traits::has_color_v<PointT>) {
        if (layout.colour)
          for (std::uint8_t v : {p.r, p.g, p.b}) {
            detail::appendNumber(text, static_cast<long long>(v));
            text += ' ';
          }
      }
      if (layout.cavity) {
        detail::appendNumber(text, static_cast<long long>((*layout.cavity)[i]));
        text += ' ';
      }
      text.back() = '\n';
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
}

template <typename PointT>
void
writePlyFile(const std::string& path,
             const pcl::PointCloud<PointT>& cloud,
             PlyLayout layout)
{
  layout.normals = layout.normals && pcl::traits::has_normal_v<PointT>;
  layout.colour = layout.colour && pcl::traits::has_color_v<PointT>;
  if (layout.cavity && layout.cavity->size() != cloud.size())
    throw IoError(path + ": " + std::to_string(layout.cavity->size()) +
                  " cavity labels for " + std::to_string(cloud.size()) + " points");
  // Binary data go out in host order, which the format line then names (little
  // endian on every host crass supports).
  const char* encoding = !layout.binary                  ? "ascii"
                         : detail::host_is_little_endian ? "binary_little_endian"
                                                         : "binary_big_endian";
  std::ostringstream header;
  header << "ply\nformat " << encoding
         << " 1.0\ncomment written by crass\nelement vertex " << cloud.size()
         << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (layout.normals)
    header << "property float nx\nproperty float ny\nproperty float nz\n";
  if (layout.colour)
    header << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (layout.cavity)
    header << "property int cavity\n";
  header << "end_header\n";

  writeFileAtomically(path, [&](std::ostream& out) {
    const std::string text = header.str();
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (layout.binary)
      writeBinaryBody(out, cloud, layout);
    else
      writeAsciiBody(out, cloud, layout);
  });
}

} // namespace

template <typename PointT>
void
writePly(const std::string& path,
         const pcl::PointCloud<PointT>& cloud,
         const std::vector<int>* cavity_labels)
{
  detail::guarded(path, [&] {
    writePlyFile(path, cloud, {true, true, cavity_labels, true});
  });
}

void
savePly(const std::string& path,
        const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
        const SaveOptions& options)
{
  detail::guarded(path, [&] {
    writePlyFile(
        path, cloud, {options.normals, options.colour, options.cavity, options.binary});
  });
}

template void
writePly(const std::string&,
         const pcl::PointCloud<pcl::PointXYZ>&,
         const std::vector<int>*);
template void
writePly(const std::string&,
         const pcl::PointCloud<pcl::PointNormal>&,
         const std::vector<int>*);
template void
writePly(const std::string&,
         const pcl::PointCloud<pcl::PointXYZRGBNormal>&,
         const std::vector<int>*);

} // namespace crass
