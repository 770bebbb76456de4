#include "cloud_writers.h"
#include "point_fields.h"
#include "text_scan.h"

#include <crass/io/atomic_file.h>
#include <crass/io/cloud_io.h>
#include <crass/io/pcd_writer.h>

#include <algorithm>
#include <cstring>
#include <sstream>

namespace crass {

namespace {

constexpr std::size_t block_points = 65536;

std::uint32_t
packedColour(const pcl::PointXYZRGBNormal& p)
{
  return (std::uint32_t(p.a) << 24) | (std::uint32_t(p.r) << 16) | (std::uint32_t(p.g) << 8) | std::uint32_t(p.b);
}

void
writePcdFile(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options)
{
  const std::vector<int>* cavity = options.cavity; // checked by saveCloud
  const bool organised = !cloud.empty() && std::size_t(cloud.width) * cloud.height == cloud.size();
  std::ostringstream header;
  header << "# .PCD v0.7 - Point Cloud Data file format (written by crass)\nVERSION "
            "0.7\nFIELDS x y z";
  if (options.normals)
    header << " normal_x normal_y normal_z";
  if (options.colour)
    header << " rgb";
  if (cavity)
    header << " cavity";
  const int fields = 3 + (options.normals ? 3 : 0) + (options.colour ? 1 : 0) + (cavity ? 1 : 0);
  header << "\nSIZE";
  for (int i = 0; i < fields; ++i)
    header << " 4";
  header << "\nTYPE F F F" << (options.normals ? " F F F" : "") << (options.colour ? " U" : "") << (cavity ? " I" : "")
         << "\nCOUNT";
  for (int i = 0; i < fields; ++i)
    header << " 1";
  header << "\nWIDTH " << (organised ? cloud.width : cloud.size()) << "\nHEIGHT " << (organised ? cloud.height : 1u)
         << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << cloud.size() << "\nDATA " << (options.binary ? "binary" : "ascii")
         << "\n";

  writeFileAtomically(path, [&](std::ostream& out) {
    const std::string text = header.str();
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (options.binary) {
      // PCD binary is host order: little endian on every host crass supports.
      const std::size_t width = std::size_t(fields) * 4;
      std::vector<char> buffer(std::min(block_points, cloud.size()) * width);
      for (std::size_t first = 0; first < cloud.size(); first += block_points) {
        const std::size_t count = std::min(block_points, cloud.size() - first);
        char* w = buffer.data();
        for (std::size_t i = first; i < first + count; ++i) {
          const pcl::PointXYZRGBNormal& p = cloud[i];
          std::memcpy(w, &p.x, 4);
          std::memcpy(w + 4, &p.y, 4);
          std::memcpy(w + 8, &p.z, 4);
          w += 12;
          if (options.normals) {
            std::memcpy(w, &p.normal_x, 4);
            std::memcpy(w + 4, &p.normal_y, 4);
            std::memcpy(w + 8, &p.normal_z, 4);
            w += 12;
          }
          if (options.colour) {
            const std::uint32_t packed = packedColour(p);
            std::memcpy(w, &packed, 4);
            w += 4;
          }
          if (cavity) {
            std::memcpy(w, &(*cavity)[i], 4);
            w += 4;
          }
        }
        out.write(buffer.data(), static_cast<std::streamsize>(count * width));
      }
      return;
    }
    std::string lines;
    for (std::size_t first = 0; first < cloud.size(); first += block_points) {
      lines.clear();
      const std::size_t count = std::min(block_points, cloud.size() - first);
      for (std::size_t i = first; i < first + count; ++i) {
        const pcl::PointXYZRGBNormal& p = cloud[i];
        for (float v : {p.x, p.y, p.z}) {
          detail::appendNumber(lines, v);
          lines += ' ';
        }
        if (options.normals)
          for (float v : {p.normal_x, p.normal_y, p.normal_z}) {
            detail::appendNumber(lines, v);
            lines += ' ';
          }
        if (options.colour) {
          detail::appendNumber(lines, static_cast<long long>(packedColour(p)));
          lines += ' ';
        }
        if (cavity) {
          detail::appendNumber(lines, static_cast<long long>((*cavity)[i]));
          lines += ' ';
        }
        lines.back() = '\n';
      }
      out.write(lines.data(), static_cast<std::streamsize>(lines.size()));
    }
  });
}

} // namespace

void
detail::writePcdCloud(const std::string& path,
                      const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
                      const SaveOptions& options)
{
  writePcdFile(path, cloud, options);
}

void
savePcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options)
{
  saveCloud(path, cloud, options, CloudFormat::Pcd);
}

} // namespace crass
