#include "file_buffer.h"
#include "mesh_readers.h"
#include "point_fields.h"
#include "read_error.h"
#include "scalar_type.h"
#include "text_scan.h"

#include <crass/io/atomic_file.h>
#include <crass/io/ply_columns.h>
#include <crass/io/ply_reader.h>

#include <algorithm>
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

enum class Encoding { Ascii, BinaryLittle, BinaryBig };

struct PlyProperty {
  std::string name;
  bool is_list = false;
  ScalarType type = ScalarType::Float32; // the item type of a list
  ScalarType count_type = ScalarType::UInt8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  Encoding encoding = Encoding::Ascii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0; // first byte after the end_header line
  std::size_t data_line = 0;   // number of the first line after end_header
  /// The text after each `obj_info` keyword (range images give their grid size there).
  std::vector<std::string> obj_info;
};

using detail::fail;
using detail::failAt;

std::optional<ScalarType>
plyType(std::string_view name)
{
  if (name == "char" || name == "int8")
    return ScalarType::Int8;
  if (name == "uchar" || name == "uint8")
    return ScalarType::UInt8;
  if (name == "short" || name == "int16")
    return ScalarType::Int16;
  if (name == "ushort" || name == "uint16")
    return ScalarType::UInt16;
  if (name == "int" || name == "int32")
    return ScalarType::Int32;
  if (name == "uint" || name == "uint32")
    return ScalarType::UInt32;
  if (name == "float" || name == "float32")
    return ScalarType::Float32;
  if (name == "double" || name == "float64")
    return ScalarType::Float64;
  return std::nullopt;
}

std::optional<Field>
plyField(std::string_view name)
{
  if (name == "x")
    return Field::X;
  if (name == "y")
    return Field::Y;
  if (name == "z")
    return Field::Z;
  if (name == "nx" || name == "normal_x")
    return Field::NormalX;
  if (name == "ny" || name == "normal_y")
    return Field::NormalY;
  if (name == "nz" || name == "normal_z")
    return Field::NormalZ;
  if (name == "red" || name == "r" || name == "diffuse_red")
    return Field::Red;
  if (name == "green" || name == "g" || name == "diffuse_green")
    return Field::Green;
  if (name == "blue" || name == "b" || name == "diffuse_blue")
    return Field::Blue;
  if (name == "alpha")
    return Field::Alpha;
  if (name == "curvature")
    return Field::Curvature;
  if (name == "cavity")
    return Field::Cavity;
  return std::nullopt;
}

PlyHeader
parseHeader(std::string_view data, const std::string& path)
{
  if (data.empty())
    fail(path, "empty file");
  LineCursor lines(data);
  std::string_view line;
  lines.next(line);
  {
    Tokens tokens(line);
    std::string_view magic;
    if (!tokens.next(magic) || magic != "ply" || tokens.remaining() != 0)
      fail(path, "not a PLY file (the first line is not 'ply')");
  }
  PlyHeader header;
  bool have_format = false;
  bool ended = false;
  while (lines.next(line)) {
    const std::size_t number = lines.lineNumber();
    Tokens tokens(line);
    std::string_view key;
    if (!tokens.next(key))
      continue;
    if (key == "comment")
      continue;
    if (key == "obj_info") {
      const std::size_t start = line.find("obj_info") + 8;
      std::string_view info = line.substr(start);
      while (!info.empty() && detail::isBlank(info.front()))
        info.remove_prefix(1);
      header.obj_info.emplace_back(info);
      continue;
    }
    if (key == "end_header") {
      ended = true;
      break;
    }
    if (key == "format") {
      std::string_view encoding, version;
      if (!tokens.next(encoding) || !tokens.next(version))
        failAt(path, number, "format line needs an encoding and a version");
      if (encoding == "ascii")
        header.encoding = Encoding::Ascii;
      else if (encoding == "binary_little_endian")
        header.encoding = Encoding::BinaryLittle;
      else if (encoding == "binary_big_endian")
        header.encoding = Encoding::BinaryBig;
      else
        failAt(path, number, "unknown PLY encoding " + detail::quoted(encoding));
      have_format = true;
    }
    else if (key == "element") {
      std::string_view name, count;
      PlyElement element;
      if (!tokens.next(name) || !tokens.next(count) || !detail::parseCount(count, element.count))
        failAt(path, number, "element line needs a name and a non-negative count");
      element.name = std::string(name);
      header.elements.push_back(std::move(element));
    }
    else if (key == "property") {
      if (header.elements.empty())
        failAt(path, number, "property before any element");
      PlyProperty property;
      std::string_view type, name;
      if (!tokens.next(type))
        failAt(path, number, "property line needs a type and a name");
      if (type == "list") {
        std::string_view count_type, item_type;
        if (!tokens.next(count_type) || !tokens.next(item_type) || !tokens.next(name))
          failAt(path, number, "list property needs a count type, an item type and a name");
        const auto count = plyType(count_type);
        const auto item = plyType(item_type);
        if (!count || detail::isFloating(*count))
          failAt(path, number, "bad list count type " + detail::quoted(count_type));
        if (!item)
          failAt(path, number, "unknown property type " + detail::quoted(item_type));
        property.is_list = true;
        property.count_type = *count;
        property.type = *item;
      }
      else {
        const auto scalar = plyType(type);
        if (!scalar)
          failAt(path, number, "unknown property type " + detail::quoted(type));
        if (!tokens.next(name))
          failAt(path, number, "property line needs a type and a name");
        property.type = *scalar;
      }
      property.name = std::string(name);
      header.elements.back().properties.push_back(std::move(property));
    }
    else {
      failAt(path, number, "unknown PLY header keyword " + detail::quoted(key));
    }
  }
  if (!ended)
    fail(path, "the PLY header has no end_header line (truncated or not a PLY file)");
  if (!have_format)
    fail(path, "the PLY header has no format line");
  header.data_offset = lines.offset();
  header.data_line = lines.lineNumber() + 1;
  return header;
}

/// Which vertex properties feed which point fields, and what the file therefore has.
FieldLayout
vertexLayout(const PlyElement& vertex, const std::string& path)
{
  FieldLayout layout;
  layout.field_of.resize(vertex.properties.size());
  std::vector<bool> seen(static_cast<std::size_t>(Field::Cavity) + 1, false);
  for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
    const PlyProperty& property = vertex.properties[i];
    const auto field = plyField(property.name);
    if (!field)
      continue;
    if (property.is_list)
      fail(path, "vertex property '" + property.name + "' is a list, not a scalar");
    detail::takeField(layout, seen, i, *field);
  }
  detail::completeLayout(layout, seen, path, "vertex element", "property");
  return layout;
}

// --- binary ----------------------------------------------------------------------

class BinaryData {
public:
  BinaryData(std::string_view data, bool swap, const std::string& path) : data_(data), swap_(swap), path_(path) {}

  /// Bytes from `pos` to the end.
  std::size_t
  left(std::size_t pos) const
  {
    return pos <= data_.size() ? data_.size() - pos : 0;
  }

  const char*
  at(std::size_t pos) const
  {
    return data_.data() + pos;
  }

  bool
  swap() const
  {
    return swap_;
  }

  /// Walks one instance of an element from `pos`; returns its size in bytes.
  std::size_t
  instanceSize(const PlyElement& element, std::size_t pos, std::uint64_t index, std::size_t* property_offsets) const
  {
    std::size_t size = 0;
    for (std::size_t k = 0; k < element.properties.size(); ++k) {
      const PlyProperty& property = element.properties[k];
      if (property_offsets)
        property_offsets[k] = size;
      if (!property.is_list) {
        size += detail::scalarSize(property.type);
        continue;
      }
      const std::size_t count_size = detail::scalarSize(property.count_type);
      if (left(pos + size) < count_size)
        truncated(element, index);
      long long count = 0;
      detail::loadInteger(at(pos + size), property.count_type, swap_, count);
      if (count < 0)
        fail(path_,
             "negative list length " + std::to_string(count) + " in " + element.name + " " + std::to_string(index));
      size += count_size;
      const std::size_t item = detail::scalarSize(property.type);
      if (static_cast<unsigned long long>(count) > left(pos + size) / item)
        truncated(element, index);
      size += static_cast<std::size_t>(count) * item;
    }
    if (left(pos) < size)
      truncated(element, index);
    return size;
  }

  /// Skips a whole element from `pos`; returns the position after it.
  std::size_t
  skip(const PlyElement& element, std::size_t pos) const
  {
    if (element.properties.empty())
      return pos; // instances of nothing take no bytes
    if (const std::size_t fixed = fixedSize(element)) {
      if (element.count > left(pos) / fixed)
        truncated(element, left(pos) / fixed);
      return pos + static_cast<std::size_t>(element.count) * fixed;
    }
    for (std::uint64_t i = 0; i < element.count; ++i)
      pos += instanceSize(element, pos, i, nullptr);
    return pos;
  }

  /// The record size of an element without list properties, else 0.
  static std::size_t
  fixedSize(const PlyElement& element)
  {
    std::size_t size = 0;
    for (const PlyProperty& property : element.properties) {
      if (property.is_list)
        return 0;
      size += detail::scalarSize(property.type);
    }
    return size;
  }

  [[noreturn]] void
  truncated(const PlyElement& element, std::uint64_t index) const
  {
    fail(path_, "truncated: the data ends in " + element.name + " " + std::to_string(index) + " of " +
                    std::to_string(element.count) + " (the file has " + std::to_string(data_.size()) + " bytes)");
  }

private:
  std::string_view data_;
  bool swap_;
  const std::string& path_;
};

/// Walks the vertex records from `pos`: `visit(i, record, offsets)` gets vertex i's
/// first byte and the offset of each property in it. Returns the position just after
/// the vertex element.
template <typename Visit>
std::size_t
forEachBinaryVertex(
    const BinaryData& data, std::size_t pos, const PlyElement& vertex, const std::string& path, Visit&& visit)
{
  std::vector<std::size_t> offsets(vertex.properties.size());
  const std::size_t count = static_cast<std::size_t>(vertex.count);
  if (const std::size_t fixed = BinaryData::fixedSize(vertex)) {
    if (vertex.count > data.left(pos) / fixed)
      fail(path, "truncated: the header declares " + std::to_string(vertex.count) + " vertices of " +
                     std::to_string(fixed) + " bytes, but only " + std::to_string(data.left(pos)) + " bytes follow it");
    for (std::size_t k = 1; k < offsets.size(); ++k)
      offsets[k] = offsets[k - 1] + detail::scalarSize(vertex.properties[k - 1].type);
    const char* record = data.at(pos);
    for (std::size_t i = 0; i < count; ++i, record += fixed)
      visit(i, record, offsets);
    return pos + count * fixed;
  }
  // Vertices with list properties: each record's layout is found by walking it.
  for (std::size_t i = 0; i < count; ++i) {
    const char* record = data.at(pos);
    pos += data.instanceSize(vertex, pos, i, offsets.data());
    visit(i, record, offsets);
  }
  return pos;
}

/// Returns the position just after the vertex element.
std::size_t
readBinaryVertices(const BinaryData& data,
                   std::size_t pos,
                   const PlyElement& vertex,
                   const FieldLayout& layout,
                   LoadedCloud& out,
                   const std::string& path)
{
  std::vector<BinarySlot> slots;
  std::vector<std::size_t> slot_property;
  std::size_t offset = 0;
  for (std::size_t k = 0; k < vertex.properties.size(); ++k) {
    if (layout.field_of[k]) {
      slots.push_back({*layout.field_of[k], vertex.properties[k].type, offset});
      slot_property.push_back(k);
    }
    offset += detail::scalarSize(vertex.properties[k].type); // only used when fixed
  }
  const std::size_t fixed = BinaryData::fixedSize(vertex);
  auto& points = out.cloud->points;
  // A lying count cannot reserve more than the data can hold.
  points.reserve(
      std::min<std::size_t>(static_cast<std::size_t>(vertex.count), data.left(pos) / std::max<std::size_t>(fixed, 1)));
  if (layout.has_cavity)
    out.cavity.reserve(points.capacity());
  const Point start = detail::defaultPoint();
  const bool swap = data.swap();
  const detail::RecordDecoder decoder(slots, swap); // fixed records only
  return forEachBinaryVertex(
      data, pos, vertex, path, [&](std::size_t i, const char* record, const std::vector<std::size_t>& offsets) {
        Point p = start;
        int cavity = 0;
        bool ok = true;
        if (fixed != 0)
          ok = decoder.decode(record, p, cavity);
        else
          for (std::size_t s = 0; s < slots.size() && ok; ++s) {
            slots[s].offset = offsets[slot_property[s]];
            ok = detail::decodeBinary(record, slots[s], swap, p, cavity);
          }
        if (!ok)
          fail(path, "vertex " + std::to_string(i) + ": the cavity value is not an integer that fits an int");
        points.push_back(p);
        if (layout.has_cavity)
          out.cavity.push_back(cavity);
      });
}

// --- ascii -----------------------------------------------------------------------

class AsciiData {
public:
  AsciiData(std::string_view text, std::size_t first_line, const std::string& path)
  : lines_(text, first_line), path_(path)
  {}

  /// The next non-blank line; fails naming the element when the text ends.
  std::string_view
  next(const PlyElement& element, std::uint64_t index)
  {
    std::string_view line;
    while (lines_.next(line))
      if (!detail::isBlankLine(line))
        return line;
    fail(path_, "unexpected end of file: " + element.name + " " + std::to_string(index) + " of " +
                    std::to_string(element.count) + " is missing");
  }

  /// Fails when anything but blank lines is left.
  void
  expectEnd(const PlyElement& last)
  {
    std::string_view line;
    while (lines_.next(line))
      if (!detail::isBlankLine(line))
        failAt(path_, lines_.lineNumber(),
               "data after the last element (the header declares " + std::to_string(last.count) + " " + last.name +
                   ")");
  }

  std::size_t
  lineNumber() const
  {
    return lines_.lineNumber();
  }

private:
  LineCursor lines_;
  const std::string& path_;
};

/// Walks the vertex lines: `take(k, token)` gets the text of each scalar property k
/// (false: not a valid value), `done(i)` follows the last property of vertex i.
template <typename Take, typename Done>
void
forEachAsciiVertex(AsciiData& text, const PlyElement& vertex, const std::string& path, Take&& take, Done&& done)
{
  for (std::uint64_t i = 0; i < vertex.count; ++i) {
    Tokens tokens(text.next(vertex, i));
    const std::size_t line = text.lineNumber();
    std::string_view token;
    for (std::size_t k = 0; k < vertex.properties.size(); ++k) {
      const PlyProperty& property = vertex.properties[k];
      if (!tokens.next(token))
        failAt(path, line,
               "vertex " + std::to_string(i) + " has fewer values than the header's " +
                   std::to_string(vertex.properties.size()) + " properties");
      if (property.is_list) {
        std::uint64_t length = 0;
        if (!detail::parseCount(token, length))
          failAt(path, line, "bad list length " + detail::quoted(token) + " for property '" + property.name + "'");
        for (std::uint64_t j = 0; j < length; ++j)
          if (!tokens.next(token))
            failAt(path, line, "list '" + property.name + "' is shorter than its length");
        continue;
      }
      if (!take(k, token))
        failAt(path, line, "bad value " + detail::quoted(token) + " for property '" + property.name + "'");
    }
    if (tokens.next(token))
      failAt(path, line,
             "vertex " + std::to_string(i) + " has more values than the header's " +
                 std::to_string(vertex.properties.size()) + " properties");
    done(static_cast<std::size_t>(i));
  }
}

void
readAsciiVertices(AsciiData& text,
                  const PlyElement& vertex,
                  const FieldLayout& layout,
                  LoadedCloud& out,
                  std::size_t bytes_left,
                  const std::string& path)
{
  auto& points = out.cloud->points;
  // Each vertex takes at least two characters, so a lying count cannot reserve more.
  points.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(vertex.count, bytes_left / 2 + 1)));
  const Point start = detail::defaultPoint();
  Point p = start;
  int cavity = 0;
  forEachAsciiVertex(
      text, vertex, path,
      [&](std::size_t k, std::string_view token) {
        return !layout.field_of[k] ||
               detail::decodeText(token, *layout.field_of[k], vertex.properties[k].type, p, cavity);
      },
      [&](std::size_t) {
        points.push_back(p);
        if (layout.has_cavity)
          out.cavity.push_back(cavity);
        p = start;
        cavity = 0;
      });
}

// --- faces (loadMesh) -----------------------------------------------------------

/// What an element's index list means to loadMesh.
enum class ListRole { None, Polygon, Strip, GridCell };

struct ListTarget {
  ListRole role = ListRole::None;
  std::size_t property = 0;
};

/// The index list loadMesh reads from `element`, if any.
ListTarget
listTarget(const PlyElement& element)
{
  ListTarget target;
  std::vector<std::string_view> names;
  if (element.name == "face") {
    target.role = ListRole::Polygon;
    names = {"vertex_indices", "vertex_index"};
  }
  else if (element.name == "tristrips") {
    target.role = ListRole::Strip;
    names = {"vertex_indices", "vertex_index"};
  }
  else if (element.name == "range_grid") {
    target.role = ListRole::GridCell;
    names = {"vertex_indices", "vertex_ind", "vertex_index"};
  }
  for (std::size_t k = 0; k < element.properties.size(); ++k)
    for (std::string_view name : names)
      if (element.properties[k].is_list && element.properties[k].name == name) {
        target.property = k;
        return target;
      }
  target.role = ListRole::None;
  return target;
}

/// Collects the index lists of one file and turns them into the mesh at the end,
/// when the vertex count is known.
class MeshLists {
public:
  explicit MeshLists(const std::string& path) : path_(path) {}

  void
  add(ListRole role, std::uint64_t instance, const std::vector<long long>& items)
  {
    switch (role) {
    case ListRole::Polygon:
      if (items.size() < 3)
        fail(path_, "face " + std::to_string(instance) + " has " + std::to_string(items.size()) +
                        " corners (at least 3 needed)");
      detail::appendPolygon(items, triangles_);
      break;
    case ListRole::Strip: detail::appendStrips(items, triangles_); break;
    case ListRole::GridCell:
      if (items.size() > 1)
        fail(path_, "range_grid cell " + std::to_string(instance) + " has " + std::to_string(items.size()) +
                        " vertex indices (0 or 1 expected)");
      grid_.push_back(items.empty() ? -1 : items[0]);
      has_grid_ = true;
      break;
    case ListRole::None: break;
    }
  }

  void
  finish(const PlyHeader& header, LoadedMesh& mesh) const
  {
    const std::size_t count = mesh.vertices.cloud->size();
    mesh.triangles.reserve(triangles_.size());
    for (const auto& t : triangles_) {
      for (long long v : t)
        if (v < 0 || static_cast<unsigned long long>(v) >= count)
          fail(path_,
               "face vertex index " + std::to_string(v) + " out of range (" + std::to_string(count) + " vertices)");
      mesh.triangles.push_back(
          {static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]), static_cast<std::uint32_t>(t[2])});
    }
    if (!has_grid_)
      return;
    std::uint64_t columns = 0, rows = 0;
    for (const std::string& info : header.obj_info) {
      Tokens tokens(info);
      std::string_view key, value;
      if (!tokens.next(key) || !tokens.next(value))
        continue;
      if (key == "num_cols")
        detail::parseCount(value, columns);
      else if (key == "num_rows")
        detail::parseCount(value, rows);
    }
    if (columns == 0 || rows == 0)
      fail(path_, "range_grid without 'obj_info num_cols' and 'obj_info num_rows'");
    if (columns * rows != grid_.size())
      fail(path_, "range_grid has " + std::to_string(grid_.size()) +
                      " cells, not num_cols x "
                      "num_rows = " +
                      std::to_string(columns * rows));
    mesh.grid.reserve(grid_.size());
    for (long long v : grid_) {
      if (v >= 0 && static_cast<unsigned long long>(v) >= count)
        fail(path_,
             "range_grid vertex index " + std::to_string(v) + " out of range (" + std::to_string(count) + " vertices)");
      mesh.grid.push_back(v < 0 ? -1 : static_cast<std::int32_t>(v));
    }
    mesh.grid_columns = static_cast<std::size_t>(columns);
    mesh.grid_rows = static_cast<std::size_t>(rows);
  }

private:
  const std::string& path_;
  std::vector<std::array<long long, 3>> triangles_;
  std::vector<long long> grid_;
  bool has_grid_ = false;
};

/// Reads every instance of a non-vertex ascii element, keeping its index list.
void
readAsciiLists(AsciiData& text, const PlyElement& element, MeshLists* lists, const std::string& path)
{
  if (element.properties.empty())
    return; // its instances have no line
  const ListTarget target = lists ? listTarget(element) : ListTarget();
  std::vector<long long> items;
  for (std::uint64_t i = 0; i < element.count; ++i) {
    const std::string_view line = text.next(element, i);
    if (target.role == ListRole::None)
      continue;
    Tokens tokens(line);
    std::string_view token;
    for (std::size_t k = 0; k < element.properties.size(); ++k) {
      const PlyProperty& property = element.properties[k];
      if (!tokens.next(token))
        failAt(path, text.lineNumber(),
               element.name + " " + std::to_string(i) + " has fewer values than its properties");
      if (!property.is_list)
        continue;
      std::uint64_t length = 0;
      if (!detail::parseCount(token, length))
        failAt(path, text.lineNumber(),
               "bad list length " + detail::quoted(token) + " for property '" + property.name + "'");
      if (k == target.property)
        items.clear();
      for (std::uint64_t j = 0; j < length; ++j) {
        long long value = 0;
        if (!tokens.next(token))
          failAt(path, text.lineNumber(), "list '" + property.name + "' is shorter than its length");
        if (k != target.property)
          continue;
        if (!detail::parseNumber(token, value))
          failAt(path, text.lineNumber(), "bad vertex index " + detail::quoted(token) + " in '" + property.name + "'");
        items.push_back(value);
      }
    }
    lists->add(target.role, i, items);
  }
}

/// Walks a non-vertex binary element from `pos`, keeping its index list; returns the
/// position after it.
std::size_t
readBinaryLists(
    const BinaryData& data, std::size_t pos, const PlyElement& element, MeshLists* lists, const std::string& path)
{
  const ListTarget target = lists ? listTarget(element) : ListTarget();
  if (target.role == ListRole::None)
    return data.skip(element, pos);
  const PlyProperty& property = element.properties[target.property];
  std::vector<std::size_t> offsets(element.properties.size());
  std::vector<long long> items;
  for (std::uint64_t i = 0; i < element.count; ++i) {
    const std::size_t size = data.instanceSize(element, pos, i, offsets.data());
    const char* at = data.at(pos + offsets[target.property]);
    long long length = 0;
    detail::loadInteger(at, property.count_type, data.swap(), length);
    at += detail::scalarSize(property.count_type);
    items.resize(static_cast<std::size_t>(length));
    for (long long& item : items) {
      if (!detail::loadInteger(at, property.type, data.swap(), item))
        fail(path, element.name + " " + std::to_string(i) + ": a vertex index is not an integer");
      at += detail::scalarSize(property.type);
    }
    lists->add(target.role, i, items);
    pos += size;
  }
  return pos;
}

/// The index of the vertex element; fails when there is none.
std::size_t
vertexElement(const PlyHeader& header, const std::string& path)
{
  const auto vertex_it = std::find_if(header.elements.begin(), header.elements.end(),
                                      [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex_it == header.elements.end())
    fail(path, "the PLY header has no vertex element");
  return static_cast<std::size_t>(vertex_it - header.elements.begin());
}

/// Walks the elements before `last` in file order: the vertex element through
/// `ascii_vertices(text)` or `binary_vertices(binary, pos)` (which returns the position
/// after it), the others through the list readers into `sink` (or skipped when null).
template <typename AsciiVertices, typename BinaryVertices>
void
walkElements(std::string_view data,
             const PlyHeader& header,
             std::size_t vertex_index,
             std::size_t last,
             MeshLists* sink,
             const std::string& path,
             AsciiVertices&& ascii_vertices,
             BinaryVertices&& binary_vertices)
{
  if (header.encoding == Encoding::Ascii) {
    AsciiData text(data.substr(header.data_offset), header.data_line, path);
    for (std::size_t e = 0; e < last; ++e) {
      if (e == vertex_index)
        ascii_vertices(text);
      else
        readAsciiLists(text, header.elements[e], sink, path);
    }
    if (last == header.elements.size())
      text.expectEnd(header.elements.back());
    return;
  }
  const bool little = header.encoding == Encoding::BinaryLittle;
  const BinaryData binary(data, little != detail::host_is_little_endian, path);
  std::size_t pos = header.data_offset;
  for (std::size_t e = 0; e < last; ++e) {
    if (e == vertex_index)
      pos = binary_vertices(binary, pos);
    else
      pos = readBinaryLists(binary, pos, header.elements[e], sink, path);
  }
}

/// Reads the vertices and, when `mesh` is given, the faces too.
LoadedCloud
readPly(const std::string& path, LoadedMesh* mesh = nullptr)
{
  const detail::FileBuffer file(path);
  const std::string_view data = file.view();
  const PlyHeader header = parseHeader(data, path);
  const std::size_t vertex_index = vertexElement(header, path);
  const PlyElement& vertex = header.elements[vertex_index];
  const FieldLayout layout = vertexLayout(vertex, path);
  std::optional<MeshLists> lists;
  if (mesh)
    lists.emplace(path);
  // Without a mesh wanted, the elements after the vertices are not read at all.
  const std::size_t last = mesh ? header.elements.size() : vertex_index + 1;

  LoadedCloud out;
  out.cloud.reset(new pcl::PointCloud<Point>);
  out.has_normals = layout.has_normals;
  out.has_colour = layout.has_colour;
  out.format = header.encoding == Encoding::Ascii          ? "ply ascii"
               : header.encoding == Encoding::BinaryLittle ? "ply binary_little_endian"
                                                           : "ply binary_big_endian";
  walkElements(
      data, header, vertex_index, last, lists ? &*lists : nullptr, path,
      [&](AsciiData& text) { readAsciiVertices(text, vertex, layout, out, data.size() - header.data_offset, path); },
      [&](const BinaryData& binary, std::size_t pos) {
        return readBinaryVertices(binary, pos, vertex, layout, out, path);
      });
  detail::finishCloud(*out.cloud, static_cast<std::uint32_t>(out.cloud->size()), 1);
  if (mesh) {
    mesh->vertices = out;
    lists->finish(header, *mesh);
  }
  return out;
}

/// readPlyColumns without the guard.
PlyColumns
readColumns(const std::string& path, const std::vector<std::string>& names)
{
  const detail::FileBuffer file(path);
  const std::string_view data = file.view();
  const PlyHeader header = parseHeader(data, path);
  const std::size_t vertex_index = vertexElement(header, path);
  const PlyElement& vertex = header.elements[vertex_index];

  // The column each property feeds, if it was asked for.
  std::vector<std::vector<double>*> column_of(vertex.properties.size(), nullptr);
  PlyColumns out;
  out.count = static_cast<std::size_t>(vertex.count);
  out.values.resize(names.size());
  for (std::size_t c = 0; c < names.size(); ++c)
    for (std::size_t k = 0; k < vertex.properties.size(); ++k) {
      const PlyProperty& property = vertex.properties[k];
      if (property.name != names[c] || column_of[k])
        continue;
      if (property.is_list)
        fail(path, "vertex property '" + property.name + "' is a list, not a scalar");
      out.values[c].emplace();
      column_of[k] = &*out.values[c];
      break;
    }
  // A lying count cannot reserve more than the data can hold (a value takes a byte).
  for (auto& column : out.values)
    if (column)
      column->reserve(std::min<std::size_t>(out.count, data.size() - header.data_offset));
  const auto keep = [&](std::size_t k, double value) { column_of[k]->push_back(value); };
  walkElements(
      data, header, vertex_index, vertex_index + 1, nullptr, path,
      [&](AsciiData& text) {
        forEachAsciiVertex(
            text, vertex, path,
            [&](std::size_t k, std::string_view token) {
              double value = 0.0;
              if (!column_of[k])
                return true;
              if (!detail::parseNumber(token, value))
                return false;
              keep(k, value);
              return true;
            },
            [](std::size_t) {});
      },
      [&](const BinaryData& binary, std::size_t pos) {
        return forEachBinaryVertex(
            binary, pos, vertex, path, [&](std::size_t, const char* record, const std::vector<std::size_t>& offsets) {
              for (std::size_t k = 0; k < column_of.size(); ++k)
                if (column_of[k])
                  keep(k, detail::loadDouble(record + offsets[k], vertex.properties[k].type, binary.swap()));
            });
      });
  return out;
}

} // namespace

LoadedCloud
loadPly(const std::string& path)
{
  return detail::guarded(path, [&] { return readPly(path); });
}

PlyColumns
readPlyColumns(const std::string& path, const std::vector<std::string>& names)
{
  return detail::guarded(path, [&] { return readColumns(path, names); });
}

LoadedMesh
detail::loadPlyMesh(const std::string& path)
{
  LoadedMesh mesh;
  readPly(path, &mesh);
  return mesh;
}

} // namespace crass
