#include "file_buffer.h"
#include "point_fields.h"
#include "read_error.h"
#include "scalar_type.h"
#include "text_scan.h"

#include <crass/io/atomic_file.h>
#include <crass/io/lzf.h>
#include <crass/io/pcd_reader.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crass {

namespace {

using detail::BinarySlot;
using detail::Field;
using detail::FieldLayout;
using detail::LineCursor;
using detail::Point;
using detail::ScalarType;
using detail::Tokens;

enum class Encoding { Ascii, Binary, BinaryCompressed };

struct PcdField {
  std::string name;
  ScalarType type = ScalarType::Float32;
  std::size_t count = 1;
  std::size_t offset = 0; // within a point record
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0;
  std::uint64_t height = 1;
  std::uint64_t points = 0;
  std::size_t point_size = 0;
  Encoding encoding = Encoding::Ascii;
  std::size_t data_offset = 0;
  std::size_t data_line = 0;
};

using detail::fail;
using detail::failAt;

std::optional<ScalarType>
pcdType(std::string_view type, std::uint64_t size)
{
  if (type == "F")
    return size == 4   ? std::optional(ScalarType::Float32)
           : size == 8 ? std::optional(ScalarType::Float64)
                       : std::nullopt;
  const bool is_signed = type == "I";
  if (!is_signed && type != "U")
    return std::nullopt;
  switch (size) {
  case 1: return is_signed ? ScalarType::Int8 : ScalarType::UInt8;
  case 2: return is_signed ? ScalarType::Int16 : ScalarType::UInt16;
  case 4: return is_signed ? ScalarType::Int32 : ScalarType::UInt32;
  case 8: return is_signed ? ScalarType::Int64 : ScalarType::UInt64;
  default: return std::nullopt;
  }
}

std::optional<Field>
pcdField(std::string_view name)
{
  if (name == "x")
    return Field::X;
  if (name == "y")
    return Field::Y;
  if (name == "z")
    return Field::Z;
  if (name == "normal_x" || name == "nx")
    return Field::NormalX;
  if (name == "normal_y" || name == "ny")
    return Field::NormalY;
  if (name == "normal_z" || name == "nz")
    return Field::NormalZ;
  if (name == "curvature")
    return Field::Curvature;
  if (name == "rgb")
    return Field::PackedRgb;
  if (name == "rgba")
    return Field::PackedRgba;
  if (name == "cavity")
    return Field::Cavity;
  return std::nullopt;
}

std::vector<std::string_view>
rest(Tokens& tokens)
{
  std::vector<std::string_view> values;
  std::string_view token;
  while (tokens.next(token))
    values.push_back(token);
  return values;
}

PcdHeader
parseHeader(std::string_view data, const std::string& path)
{
  if (data.empty())
    fail(path, "empty file");
  LineCursor lines(data);
  std::string_view line;
  std::vector<std::string_view> names, sizes, types, counts;
  std::size_t names_line = 0, sizes_line = 0, types_line = 0, counts_line = 0;
  bool have_width = false, have_points = false, ended = false;
  PcdHeader header;
  while (lines.next(line)) {
    const std::size_t number = lines.lineNumber();
    Tokens tokens(line);
    std::string_view key;
    if (!tokens.next(key) || key[0] == '#')
      continue;
    const auto single = [&](std::uint64_t& value) {
      std::string_view token;
      if (!tokens.next(token) || !detail::parseCount(token, value))
        failAt(path, number, std::string(key) + " needs a non-negative integer");
    };
    if (key == "VERSION" || key == "VIEWPOINT")
      continue;
    if (key == "FIELDS" || key == "COLUMNS")
      names = rest(tokens), names_line = number;
    else if (key == "SIZE")
      sizes = rest(tokens), sizes_line = number;
    else if (key == "TYPE")
      types = rest(tokens), types_line = number;
    else if (key == "COUNT")
      counts = rest(tokens), counts_line = number;
    else if (key == "WIDTH")
      single(header.width), have_width = true;
    else if (key == "HEIGHT")
      single(header.height);
    else if (key == "POINTS")
      single(header.points), have_points = true;
    else if (key == "DATA") {
      std::string_view encoding;
      tokens.next(encoding);
      if (encoding == "ascii")
        header.encoding = Encoding::Ascii;
      else if (encoding == "binary")
        header.encoding = Encoding::Binary;
      else if (encoding == "binary_compressed")
        header.encoding = Encoding::BinaryCompressed;
      else
        failAt(path, number, "unknown PCD DATA encoding " + detail::quoted(encoding));
      ended = true;
      break;
    }
    else
      failAt(path, number,
             "unknown PCD header keyword " + detail::quoted(key) + (number == 1 ? " (not a PCD file?)" : ""));
  }
  if (!ended)
    fail(path, "the PCD header has no DATA line (truncated or not a PCD file)");
  if (names.empty())
    fail(path, "the PCD header has no FIELDS line");
  if (sizes.size() != names.size())
    failAt(path, sizes_line ? sizes_line : names_line,
           "SIZE has " + std::to_string(sizes.size()) + " entries for " + std::to_string(names.size()) + " fields");
  if (types.size() != names.size())
    failAt(path, types_line ? types_line : names_line,
           "TYPE has " + std::to_string(types.size()) + " entries for " + std::to_string(names.size()) + " fields");
  if (!counts.empty() && counts.size() != names.size())
    failAt(path, counts_line,
           "COUNT has " + std::to_string(counts.size()) + " entries for " + std::to_string(names.size()) + " fields");
  if (!have_width)
    fail(path, "the PCD header has no WIDTH line");
  if (header.height == 0 && header.width != 0)
    fail(path, "HEIGHT is 0");
  if (header.width > UINT32_MAX || header.height > UINT32_MAX)
    fail(path, "WIDTH or HEIGHT is too large");
  const std::uint64_t cells = header.width * header.height;
  if (!have_points)
    header.points = cells;
  else if (header.points != cells)
    fail(path, "POINTS " + std::to_string(header.points) + " is not WIDTH x HEIGHT = " + std::to_string(header.width) +
                   " x " + std::to_string(header.height));

  for (std::size_t i = 0; i < names.size(); ++i) {
    PcdField field;
    field.name = std::string(names[i]);
    std::uint64_t size = 0, count = 1;
    if (!detail::parseCount(sizes[i], size))
      failAt(path, sizes_line, "bad SIZE " + detail::quoted(sizes[i]));
    const auto type = pcdType(types[i], size);
    if (!type)
      failAt(path, types_line,
             "field '" + field.name + "': TYPE " + std::string(types[i]) + " with SIZE " + std::string(sizes[i]) +
                 " is not a PCD type");
    if (!counts.empty() && (!detail::parseCount(counts[i], count) || count == 0 || count > 1000000))
      failAt(path, counts_line, "bad COUNT " + detail::quoted(counts[i]) + " for field '" + field.name + "'");
    field.type = *type;
    field.count = static_cast<std::size_t>(count);
    field.offset = header.point_size;
    header.point_size += static_cast<std::size_t>(size * count);
    header.fields.push_back(std::move(field));
  }
  header.data_offset = lines.offset();
  header.data_line = lines.lineNumber() + 1;
  return header;
}

FieldLayout
fieldLayout(const PcdHeader& header, const std::string& path)
{
  FieldLayout layout;
  layout.field_of.resize(header.fields.size());
  std::vector<bool> seen(static_cast<std::size_t>(Field::Cavity) + 1, false);
  for (std::size_t i = 0; i < header.fields.size(); ++i) {
    const auto field = pcdField(header.fields[i].name);
    if (!field)
      continue;
    const bool packed = *field == Field::PackedRgb || *field == Field::PackedRgba;
    if (packed && detail::scalarSize(header.fields[i].type) != 4)
      fail(path, "field '" + header.fields[i].name + "' must have SIZE 4");
    detail::takeField(layout, seen, i, *field);
  }
  detail::completeLayout(layout, seen, path, "PCD file", "field");
  return layout;
}

/// Decodes `points` records; `record(i, s)` gives where slot s of point i starts.
template <typename RecordOf>
void
decodeRecords(const std::vector<BinarySlot>& slots,
              std::size_t points,
              bool has_cavity,
              RecordOf record,
              LoadedCloud& out,
              const std::string& path)
{
  auto& cloud = out.cloud->points;
  cloud.reserve(points);
  if (has_cavity)
    out.cavity.reserve(points);
  const Point start = detail::defaultPoint();
  const bool swap = !detail::host_is_little_endian;
  for (std::size_t i = 0; i < points; ++i) {
    Point p = start;
    int cavity = 0;
    for (std::size_t s = 0; s < slots.size(); ++s)
      if (!detail::decodeBinary(record(i, s), slots[s], swap, p, cavity))
        fail(path, "point " + std::to_string(i) + ": the cavity value is not an integer that fits an int");
    cloud.push_back(p);
    if (has_cavity)
      out.cavity.push_back(cavity);
  }
}

void
readBinary(std::string_view data,
           const PcdHeader& header,
           const FieldLayout& layout,
           LoadedCloud& out,
           const std::string& path)
{
  const std::size_t left = data.size() - header.data_offset;
  if (header.points > left / header.point_size)
    fail(path, "truncated: " + std::to_string(header.points) + " points of " + std::to_string(header.point_size) +
                   " bytes declared, but only " + std::to_string(left) + " bytes follow the header");
  std::vector<BinarySlot> slots;
  for (std::size_t f = 0; f < header.fields.size(); ++f)
    if (layout.field_of[f])
      slots.push_back({*layout.field_of[f], header.fields[f].type, header.fields[f].offset});
  const detail::RecordDecoder decoder(slots, !detail::host_is_little_endian);
  const std::size_t points = static_cast<std::size_t>(header.points);
  auto& cloud = out.cloud->points;
  cloud.reserve(points);
  if (layout.has_cavity)
    out.cavity.reserve(points);
  const Point start = detail::defaultPoint();
  const char* record = data.data() + header.data_offset;
  for (std::size_t i = 0; i < points; ++i, record += header.point_size) {
    Point p = start;
    int cavity = 0;
    if (!decoder.decode(record, p, cavity))
      fail(path, "point " + std::to_string(i) + ": the cavity value is not an integer that fits an int");
    cloud.push_back(p);
    if (layout.has_cavity)
      out.cavity.push_back(cavity);
  }
}

void
readCompressed(std::string_view data,
               const PcdHeader& header,
               const FieldLayout& layout,
               LoadedCloud& out,
               const std::string& path)
{
  const std::size_t left = data.size() - header.data_offset;
  if (left < 8)
    fail(path, "truncated: binary_compressed data needs an 8-byte size header");
  const char* at = data.data() + header.data_offset;
  const std::uint32_t compressed = detail::loadRaw<std::uint32_t>(at, !detail::host_is_little_endian);
  const std::uint32_t expanded = detail::loadRaw<std::uint32_t>(at + 4, !detail::host_is_little_endian);
  if (header.points > UINT32_MAX / header.point_size)
    fail(path, std::to_string(header.points) + " points of " + std::to_string(header.point_size) +
                   " bytes are too many for binary_compressed (4 GB at most)");
  const std::uint64_t expected = header.points * header.point_size;
  if (expanded != expected)
    fail(path, "binary_compressed data expands to " + std::to_string(expanded) + " bytes, but " +
                   std::to_string(header.points) + " points of " + std::to_string(header.point_size) + " bytes need " +
                   std::to_string(expected));
  if (compressed > left - 8)
    fail(path, "truncated: " + std::to_string(compressed) + " bytes of compressed data declared, " +
                   std::to_string(left - 8) + " present");
  // One LZF chunk of at most 3 bytes yields at most 264: a size above that ratio is a
  // lie.
  if (expected > std::uint64_t(compressed) * 88)
    fail(path, "binary_compressed sizes are inconsistent (" + std::to_string(compressed) + " bytes cannot expand to " +
                   std::to_string(expected) + ")");
  std::unique_ptr<char[]> buffer(new char[expected == 0 ? 1 : expected]);
  const LzfResult result = lzfDecompress(at + 8, compressed, buffer.get(), expected);
  if (result.error)
    fail(path, std::string("bad binary_compressed data: ") + result.error);
  if (result.size != expected)
    fail(path, "binary_compressed data expands to " + std::to_string(result.size) + " bytes, not " +
                   std::to_string(expected));
  // Decompressed, the fields are stored one after the other: all x, then all y, ...
  const std::size_t points = static_cast<std::size_t>(header.points);
  std::vector<BinarySlot> slots;
  std::vector<std::size_t> strides;
  for (std::size_t f = 0; f < header.fields.size(); ++f)
    if (layout.field_of[f]) {
      slots.push_back({*layout.field_of[f], header.fields[f].type, 0});
      strides.push_back(detail::scalarSize(header.fields[f].type) * header.fields[f].count);
      slots.back().offset = points * header.fields[f].offset;
    }
  const char* base = buffer.get();
  decodeRecords(
      slots, points, layout.has_cavity, [&](std::size_t i, std::size_t s) { return base + i * strides[s]; }, out, path);
}

void
readAscii(std::string_view data,
          const PcdHeader& header,
          const FieldLayout& layout,
          LoadedCloud& out,
          const std::string& path)
{
  LineCursor lines(data.substr(header.data_offset), header.data_line);
  std::size_t values = 0;
  for (const PcdField& field : header.fields)
    values += field.count;
  auto& cloud = out.cloud->points;
  // Each point takes at least two characters, so a lying count cannot reserve more.
  const std::size_t left = data.size() - header.data_offset;
  cloud.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(header.points, left / 2 + 1)));
  const Point start = detail::defaultPoint();
  std::string_view line, token;
  for (std::uint64_t i = 0; i < header.points; ++i) {
    do {
      if (!lines.next(line))
        fail(path, "unexpected end of file: point " + std::to_string(i) + " of " + std::to_string(header.points) +
                       " is missing");
    } while (detail::isBlankLine(line));
    const std::size_t number = lines.lineNumber();
    Tokens tokens(line);
    Point p = start;
    int cavity = 0;
    for (std::size_t f = 0; f < header.fields.size(); ++f) {
      const PcdField& field = header.fields[f];
      for (std::size_t c = 0; c < field.count; ++c) {
        if (!tokens.next(token))
          failAt(path, number,
                 "point " + std::to_string(i) + " has fewer than the header's " + std::to_string(values) + " values");
        if (c == 0 && layout.field_of[f] && !detail::decodeText(token, *layout.field_of[f], field.type, p, cavity))
          failAt(path, number, "bad value " + detail::quoted(token) + " for field '" + field.name + "'");
      }
    }
    if (tokens.next(token))
      failAt(path, number,
             "point " + std::to_string(i) + " has more than the header's " + std::to_string(values) + " values");
    cloud.push_back(p);
    if (layout.has_cavity)
      out.cavity.push_back(cavity);
  }
  while (lines.next(line))
    if (!detail::isBlankLine(line))
      failAt(path, lines.lineNumber(), "data after the header's " + std::to_string(header.points) + " points");
}

LoadedCloud
readPcd(const std::string& path)
{
  const detail::FileBuffer file(path);
  const std::string_view data = file.view();
  const PcdHeader header = parseHeader(data, path);
  const FieldLayout layout = fieldLayout(header, path);

  LoadedCloud out;
  out.cloud.reset(new pcl::PointCloud<Point>);
  out.has_normals = layout.has_normals;
  out.has_colour = layout.has_colour;
  switch (header.encoding) {
  case Encoding::Ascii:
    out.format = "pcd ascii";
    readAscii(data, header, layout, out, path);
    break;
  case Encoding::Binary:
    out.format = "pcd binary";
    readBinary(data, header, layout, out, path);
    break;
  case Encoding::BinaryCompressed:
    out.format = "pcd binary_compressed";
    readCompressed(data, header, layout, out, path);
    break;
  }
  if (header.points == 0)
    detail::finishCloud(*out.cloud, 0, 1);
  else
    detail::finishCloud(*out.cloud, static_cast<std::uint32_t>(header.width),
                        static_cast<std::uint32_t>(header.height));
  return out;
}

} // namespace

LoadedCloud
loadPcd(const std::string& path)
{
  return detail::guarded(path, [&] { return readPcd(path); });
}

} // namespace crass
