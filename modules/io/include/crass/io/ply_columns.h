#pragma once

#include <pcl/point_cloud.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace crass {

/// The scalar types of PLY properties, named in a header as char, uchar, short,
/// ushort, int, uint, float and double.
enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

/// One vertex property to write, borrowed: its name, its type, and where its values
/// are (value i at `data + i * stride`, already of that type, in host order). A
/// vector is a column of stride `sizeof(T)`; a member of the points of a cloud is a
/// column of stride `sizeof(PointT)`, with no copy.
struct PlyColumn {
  std::string name;
  PlyType type = PlyType::Float32;
  const void* data = nullptr;
  std::size_t stride = 0;
};

/// The PlyType of a C++ scalar type (float, double, std::int8_t ... std::uint32_t).
template <typename T>
constexpr PlyType
plyTypeOf()
{
  if constexpr (std::is_same_v<T, float>)
    return PlyType::Float32;
  else if constexpr (std::is_same_v<T, double>)
    return PlyType::Float64;
  else {
    static_assert(std::is_integral_v<T> && sizeof(T) <= 4, "no PLY type for T");
    constexpr bool is_signed = std::is_signed_v<T>;
    if constexpr (sizeof(T) == 1)
      return is_signed ? PlyType::Int8 : PlyType::UInt8;
    else if constexpr (sizeof(T) == 2)
      return is_signed ? PlyType::Int16 : PlyType::UInt16;
    else
      return is_signed ? PlyType::Int32 : PlyType::UInt32;
  }
}

/// The column `name` of `values`.
template <typename T>
PlyColumn
plyColumn(std::string name, const std::vector<T>& values)
{
  return {std::move(name), plyTypeOf<T>(), values.data(), sizeof(T)};
}

/// The column `name` of one member of the points of `cloud`, e.g.
/// `plyColumn("nx", cloud, &pcl::PointNormal::normal_x)`.
template <typename PointT, typename Member>
PlyColumn
plyColumn(std::string name, const pcl::PointCloud<PointT>& cloud, Member member)
{
  using T = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<const PointT&>().*member)>>;
  const void* first = cloud.empty() ? nullptr : &(cloud.points.front().*member);
  return {std::move(name), plyTypeOf<T>(), first, sizeof(PointT)};
}

/// How writePlyColumns writes.
struct PlyWriteOptions {
  /// binary (in host order, which the format line names) or ascii, with the shortest
  /// decimal text that reads back to the same value.
  bool binary = true;
  /// The header's comment line.
  std::string comment = "written by crass";
};

/// Writes a PLY of one `vertex` element of `count` vertices whose properties are
/// `columns`, in that order. Atomic (temporary file, then rename); throws IoError
/// naming the file on failure.
///
/// \code
/// crass::writePlyColumns("maps.ply", alpha.size(),
///                        {crass::plyColumn("alpha_max", alpha), crass::plyColumn("boundary", flags)});
/// \endcode
void
writePlyColumns(const std::string& path,
                std::size_t count,
                const std::vector<PlyColumn>& columns,
                const PlyWriteOptions& options = {});

/// The vertex properties of a PLY file that a caller asked for, as doubles (exact for
/// every PLY type).
struct PlyColumns {
  /// Vertices in the file.
  std::size_t count = 0;
  /// One per name asked for, in that order: its `count` values, or nullopt when the
  /// vertex element has no property of that name.
  std::vector<std::optional<std::vector<double>>> values;
};

/// Reads the vertex properties `names` of a PLY file, with the header, encodings and
/// errors of loadPly (ply_reader.h): ascii, binary_little_endian or binary_big_endian,
/// any scalar type, other properties (lists too) and elements skipped. Throws IoError,
/// one line naming the file, for what loadPly refuses and for a property asked for
/// that is a list; a property the file does not have is not an error (nullopt).
///
/// \code
/// crass::PlyColumns c = crass::readPlyColumns("maps.ply", {"x", "alpha_max"});
/// if (c.values[1]) { /* c.values[1]->at(i) is the alpha_max of vertex i */ }
/// \endcode
PlyColumns
readPlyColumns(const std::string& path, const std::vector<std::string>& names);

} // namespace crass
