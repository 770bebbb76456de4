#include "cloud_writers.h"
#include "point_fields.h"
#include "scalar_type.h"
#include "text_scan.h"

#include <crass/io/atomic_file.h>
#include <crass/io/cloud_io.h>
#include <crass/io/ply_columns.h>
#include <crass/io/ply_writer.h>

#include <pcl/type_traits.h>

#include <algorithm>
#include <cstring>
#include <sstream>

namespace crass {

namespace {

// Vertices are packed into a buffer per block: no per-vertex stream call.
constexpr std::size_t block_points = 65536;

detail::ScalarType
scalarOf(PlyType type)
{
  switch (type) {
  case PlyType::Int8: return detail::ScalarType::Int8;
  case PlyType::UInt8: return detail::ScalarType::UInt8;
  case PlyType::Int16: return detail::ScalarType::Int16;
  case PlyType::UInt16: return detail::ScalarType::UInt16;
  case PlyType::Int32: return detail::ScalarType::Int32;
  case PlyType::UInt32: return detail::ScalarType::UInt32;
  case PlyType::Float32: return detail::ScalarType::Float32;
  case PlyType::Float64: return detail::ScalarType::Float64;
  }
  return detail::ScalarType::Float32;
}

std::size_t
sizeOf(PlyType type)
{
  return detail::scalarSize(scalarOf(type));
}

const char*
typeName(PlyType type)
{
  switch (type) {
  case PlyType::Int8: return "char";
  case PlyType::UInt8: return "uchar";
  case PlyType::Int16: return "short";
  case PlyType::UInt16: return "ushort";
  case PlyType::Int32: return "int";
  case PlyType::UInt32: return "uint";
  case PlyType::Float32: return "float";
  case PlyType::Float64: return "double";
  }
  return "float";
}

/// Appends value `i` of `column` as the shortest text that reads back to it.
void
appendValue(std::string& text, const PlyColumn& column, std::size_t i)
{
  const char* at = static_cast<const char*>(column.data) + i * column.stride;
  if (column.type == PlyType::Float32)
    return detail::appendNumber(text, detail::loadRaw<float>(at, false));
  if (column.type == PlyType::Float64)
    return detail::appendNumber(text, detail::loadRaw<double>(at, false));
  long long value = 0;
  detail::loadInteger(at, scalarOf(column.type), false, value);
  detail::appendNumber(text, value);
}

void
writeBinaryBody(std::ostream& out, std::size_t count, const std::vector<PlyColumn>& columns)
{
  std::size_t width = 0;
  for (const PlyColumn& column : columns)
    width += sizeOf(column.type);
  std::vector<char> buffer(std::min(block_points, count) * width);
  for (std::size_t first = 0; first < count; first += block_points) {
    const std::size_t rows = std::min(block_points, count - first);
    char* w = buffer.data();
    for (std::size_t i = first; i < first + rows; ++i)
      for (const PlyColumn& column : columns) {
        const std::size_t size = sizeOf(column.type);
        std::memcpy(w, static_cast<const char*>(column.data) + i * column.stride, size);
        w += size;
      }
    out.write(buffer.data(), static_cast<std::streamsize>(rows * width));
  }
}

void
writeAsciiBody(std::ostream& out, std::size_t count, const std::vector<PlyColumn>& columns)
{
  std::string text;
  for (std::size_t first = 0; first < count; first += block_points) {
    text.clear();
    const std::size_t rows = std::min(block_points, count - first);
    for (std::size_t i = first; i < first + rows; ++i) {
      for (const PlyColumn& column : columns) {
        appendValue(text, column, i);
        text += ' ';
      }
      if (columns.empty())
        text += '\n';
      else
        text.back() = '\n';
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
}

void
writeColumns(const std::string& path,
             std::size_t count,
             const std::vector<PlyColumn>& columns,
             const PlyWriteOptions& options)
{
  for (const PlyColumn& column : columns)
    if (count > 0 && !column.data)
      throw IoError(path, "the property '" + column.name + "' has no values");
  // Binary data go out in host order, which the format line then names (little
  // endian on every host crass supports).
  const char* encoding = !options.binary                 ? "ascii"
                         : detail::host_is_little_endian ? "binary_little_endian"
                                                         : "binary_big_endian";
  std::ostringstream header;
  header << "ply\nformat " << encoding << " 1.0\ncomment " << options.comment << "\nelement vertex " << count << "\n";
  for (const PlyColumn& column : columns)
    header << "property " << typeName(column.type) << " " << column.name << "\n";
  header << "end_header\n";

  writeFileAtomically(path, [&](std::ostream& out) {
    const std::string text = header.str();
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (options.binary)
      writeBinaryBody(out, count, columns);
    else
      writeAsciiBody(out, count, columns);
  });
}

/// What goes into a cloud's file; `normals` and `colour` are only honoured when the
/// point type has them.
struct PlyLayout {
  bool normals = false;
  bool colour = false;
  const std::vector<int>* cavity = nullptr;
  bool binary = true;
};

template <typename PointT>
void
writePlyFile(const std::string& path, const pcl::PointCloud<PointT>& cloud, const PlyLayout& layout)
{
  std::vector<PlyColumn> columns = {plyColumn("x", cloud, &PointT::x), plyColumn("y", cloud, &PointT::y),
                                    plyColumn("z", cloud, &PointT::z)};
  if constexpr (pcl::traits::has_normal_v<PointT>) {
    if (layout.normals) {
      columns.push_back(plyColumn("nx", cloud, &PointT::normal_x));
      columns.push_back(plyColumn("ny", cloud, &PointT::normal_y));
      columns.push_back(plyColumn("nz", cloud, &PointT::normal_z));
    }
  }
  if constexpr (pcl::traits::has_color_v<PointT>) {
    if (layout.colour) {
      columns.push_back(plyColumn("red", cloud, &PointT::r));
      columns.push_back(plyColumn("green", cloud, &PointT::g));
      columns.push_back(plyColumn("blue", cloud, &PointT::b));
    }
  }
  if (layout.cavity)
    columns.push_back(plyColumn("cavity", *layout.cavity));
  PlyWriteOptions options;
  options.binary = layout.binary;
  writeColumns(path, cloud.size(), columns, options);
}

} // namespace

void
writePlyColumns(const std::string& path,
                std::size_t count,
                const std::vector<PlyColumn>& columns,
                const PlyWriteOptions& options)
{
  detail::guarded(path, [&] { writeColumns(path, count, columns, options); });
}

template <typename PointT>
void
writePly(const std::string& path, const pcl::PointCloud<PointT>& cloud, const std::vector<int>* cavity_labels)
{
  detail::guarded(path, [&] {
    detail::checkCavityLabels(path, cloud.size(), cavity_labels);
    writePlyFile(path, cloud, {true, true, cavity_labels, true});
  });
}

void
savePly(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options)
{
  saveCloud(path, cloud, options, CloudFormat::Ply);
}

void
detail::writePlyCloud(const std::string& path,
                      const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
                      const SaveOptions& options)
{
  writePlyFile(path, cloud, {options.normals, options.colour, options.cavity, options.binary});
}

template void
writePly(const std::string&, const pcl::PointCloud<pcl::PointXYZ>&, const std::vector<int>*);
template void
writePly(const std::string&, const pcl::PointCloud<pcl::PointNormal>&, const std::vector<int>*);
template void
writePly(const std::string&, const pcl::PointCloud<pcl::PointXYZRGBNormal>&, const std::vector<int>*);

} // namespace crass
