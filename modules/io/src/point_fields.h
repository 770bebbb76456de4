#pragma once

#include "scalar_type.h"
#include "text_scan.h"

#include <crass/io/atomic_file.h>
#include <crass/io/loaded_cloud.h>

#include <pcl/point_types.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace crass::detail {

using Point = pcl::PointXYZRGBNormal;

/// A point field that a file can fill; everything else in a file is skipped.
enum class Field : std::uint8_t {
  X,
  Y,
  Z,
  NormalX,
  NormalY,
  NormalZ,
  Curvature,
  Red,
  Green,
  Blue,
  Alpha,
  PackedRgb,  // PCD `rgb`: 0x00RRGGBB in a 4-byte word, alpha ignored
  PackedRgba, // PCD `rgba`: 0xAARRGGBB
  Cavity
};

/// Which fields of a file (PLY vertex properties, PCD fields) feed which point
/// fields, and what the file therefore has.
struct FieldLayout {
  std::vector<std::optional<Field>> field_of; // per file field
  bool has_normals = false;
  bool has_colour = false;
  bool has_cavity = false;
};

/// Records `field` for file field `i` unless an earlier spelling of it (nx and
/// normal_x, rgb and rgba) was already taken; `seen` is indexed by Field.
inline void
takeField(FieldLayout& layout, std::vector<bool>& seen, std::size_t i, Field field)
{
  const Field key = field == Field::PackedRgba ? Field::PackedRgb : field;
  if (seen[static_cast<std::size_t>(key)])
    return; // the first of two spellings wins
  seen[static_cast<std::size_t>(key)] = true;
  layout.field_of[i] = field;
}

/// Completes a layout filled by `takeField`: x, y and z must be there (else an
/// IoError "PATH: the WHAT has no 'x' UNIT"), and a partial normal or colour set (a
/// lone nx or red) is dropped rather than read as half a normal.
inline void
completeLayout(FieldLayout& layout,
               const std::vector<bool>& seen,
               const std::string& path,
               const std::string& what,
               const std::string& unit)
{
  const auto has = [&](Field f) { return bool(seen[static_cast<std::size_t>(f)]); };
  for (const auto& [field, name] : {std::pair{Field::X, "x"}, {Field::Y, "y"}, {Field::Z, "z"}})
    if (!has(field))
      throw IoError(path, "the " + what + " has no '" + name + "' " + unit);
  layout.has_normals = has(Field::NormalX) && has(Field::NormalY) && has(Field::NormalZ);
  const bool rgb = has(Field::Red) && has(Field::Green) && has(Field::Blue);
  layout.has_colour = rgb || has(Field::PackedRgb);
  layout.has_cavity = has(Field::Cavity);
  for (auto& field : layout.field_of) {
    if (!field)
      continue;
    const bool normal = *field == Field::NormalX || *field == Field::NormalY || *field == Field::NormalZ;
    const bool colour = *field == Field::Red || *field == Field::Green || *field == Field::Blue;
    if ((normal && !layout.has_normals) || (colour && !rgb))
      field.reset();
  }
}

/// The point a reader starts from: the values of the fields a file does not have.
inline Point
defaultPoint()
{
  Point p;
  p.x = p.y = p.z = 0.0f;
  p.normal_x = p.normal_y = p.normal_z = std::numeric_limits<float>::quiet_NaN();
  p.curvature = 0.0f;
  p.r = p.g = p.b = 255;
  p.a = 255;
  return p;
}

/// A colour channel from a stored value: floating types are 0-1, integers 0-255;
/// both are clamped (NaN gives 0).
inline std::uint8_t
colourChannel(double value, bool floating)
{
  if (floating)
    value *= 255.0;
  if (!(value > 0.0))
    return 0;
  if (value >= 255.0)
    return 255;
  return static_cast<std::uint8_t>(std::lround(value));
}

inline void
setPacked(Point& p, std::uint32_t packed, bool with_alpha)
{
  p.r = static_cast<std::uint8_t>(packed >> 16);
  p.g = static_cast<std::uint8_t>(packed >> 8);
  p.b = static_cast<std::uint8_t>(packed);
  p.a = with_alpha ? static_cast<std::uint8_t>(packed >> 24) : 255;
}

inline bool
fitsInt(long long value)
{
  return value >= INT_MIN && value <= INT_MAX;
}

/// Where one wanted field sits in a binary record.
struct BinarySlot {
  Field field;
  ScalarType type;
  std::size_t offset;
};

/// Decodes one field of a binary record into `p` (or `cavity`); false only when a
/// cavity value is not an integer that fits an int.
inline bool
decodeBinary(const char* record, const BinarySlot& slot, bool swap, Point& p, int& cavity)
{
  const char* at = record + slot.offset;
  switch (slot.field) {
  case Field::X: p.x = loadFloat(at, slot.type, swap); return true;
  case Field::Y: p.y = loadFloat(at, slot.type, swap); return true;
  case Field::Z: p.z = loadFloat(at, slot.type, swap); return true;
  case Field::NormalX: p.normal_x = loadFloat(at, slot.type, swap); return true;
  case Field::NormalY: p.normal_y = loadFloat(at, slot.type, swap); return true;
  case Field::NormalZ: p.normal_z = loadFloat(at, slot.type, swap); return true;
  case Field::Curvature: p.curvature = loadFloat(at, slot.type, swap); return true;
  case Field::Red:
    p.r = slot.type == ScalarType::UInt8 ? static_cast<std::uint8_t>(*at)
                                         : colourChannel(loadDouble(at, slot.type, swap), isFloating(slot.type));
    return true;
  case Field::Green:
    p.g = slot.type == ScalarType::UInt8 ? static_cast<std::uint8_t>(*at)
                                         : colourChannel(loadDouble(at, slot.type, swap), isFloating(slot.type));
    return true;
  case Field::Blue:
    p.b = slot.type == ScalarType::UInt8 ? static_cast<std::uint8_t>(*at)
                                         : colourChannel(loadDouble(at, slot.type, swap), isFloating(slot.type));
    return true;
  case Field::Alpha:
    p.a = slot.type == ScalarType::UInt8 ? static_cast<std::uint8_t>(*at)
                                         : colourChannel(loadDouble(at, slot.type, swap), isFloating(slot.type));
    return true;
  case Field::PackedRgb:
  case Field::PackedRgba: setPacked(p, loadRaw<std::uint32_t>(at, swap), slot.field == Field::PackedRgba); return true;
  case Field::Cavity: {
    long long value = 0;
    if (!loadInteger(at, slot.type, swap, value) || !fitsInt(value))
      return false;
    cavity = static_cast<int>(value);
    return true;
  }
  }
  return true;
}

/// Decodes whole fixed-layout records. Fields stored exactly as the point holds them
/// (float32 coordinates and normals, uchar colour, host byte order) are copied with
/// fixed-size memcpy; only the others go through decodeBinary's conversions.
class RecordDecoder {
public:
  RecordDecoder(const std::vector<BinarySlot>& slots, bool swap) : swap_(swap)
  {
    Point probe;
    const char* base = reinterpret_cast<const char*>(&probe);
    const auto at = [&](const void* member) {
      return static_cast<std::size_t>(static_cast<const char*>(member) - base);
    };
    for (const BinarySlot& slot : slots) {
      const void* member = nullptr;
      bool is_float = true;
      switch (slot.field) {
      case Field::X: member = &probe.x; break;
      case Field::Y: member = &probe.y; break;
      case Field::Z: member = &probe.z; break;
      case Field::NormalX: member = &probe.normal_x; break;
      case Field::NormalY: member = &probe.normal_y; break;
      case Field::NormalZ: member = &probe.normal_z; break;
      case Field::Curvature: member = &probe.curvature; break;
      case Field::Red: member = &probe.r, is_float = false; break;
      case Field::Green: member = &probe.g, is_float = false; break;
      case Field::Blue: member = &probe.b, is_float = false; break;
      case Field::Alpha: member = &probe.a, is_float = false; break;
      default: break;
      }
      if (member && is_float && slot.type == ScalarType::Float32 && !swap)
        floats_.push_back({slot.offset, at(member)});
      else if (member && !is_float && slot.type == ScalarType::UInt8)
        bytes_.push_back({slot.offset, at(member)});
      else
        general_.push_back(slot);
    }
  }

  /// False only when a cavity value is not an integer that fits an int.
  bool
  decode(const char* record, Point& p, int& cavity) const
  {
    char* out = reinterpret_cast<char*>(&p);
    for (const Copy& copy : floats_)
      std::memcpy(out + copy.to, record + copy.from, 4);
    for (const Copy& copy : bytes_)
      out[copy.to] = record[copy.from];
    for (const BinarySlot& slot : general_)
      if (!decodeBinary(record, slot, swap_, p, cavity))
        return false;
    return true;
  }

private:
  struct Copy {
    std::size_t from; // in the record
    std::size_t to;   // in the point
  };
  std::vector<Copy> floats_, bytes_;
  std::vector<BinarySlot> general_;
  bool swap_;
};

/// Decodes one text token into `p` (or `cavity`); false when it is not a number of
/// the right kind.
inline bool
decodeText(std::string_view token, Field field, ScalarType type, Point& p, int& cavity)
{
  switch (field) {
  case Field::X: return parseNumber(token, p.x);
  case Field::Y: return parseNumber(token, p.y);
  case Field::Z: return parseNumber(token, p.z);
  case Field::NormalX: return parseNumber(token, p.normal_x);
  case Field::NormalY: return parseNumber(token, p.normal_y);
  case Field::NormalZ: return parseNumber(token, p.normal_z);
  case Field::Curvature: return parseNumber(token, p.curvature);
  case Field::Red:
  case Field::Green:
  case Field::Blue:
  case Field::Alpha: {
    double value = 0.0;
    if (!parseNumber(token, value))
      return false;
    const std::uint8_t channel = colourChannel(value, isFloating(type));
    (field == Field::Red ? p.r : field == Field::Green ? p.g : field == Field::Blue ? p.b : p.a) = channel;
    return true;
  }
  case Field::PackedRgb:
  case Field::PackedRgba: {
    // PCL writes the packed word as an unsigned integer even for TYPE F (many opaque
    // colours are NaN as floats); older writers printed the float whose bits it is.
    std::uint64_t word = 0;
    if (parseCount(token, word) && word <= UINT32_MAX) {
      setPacked(p, static_cast<std::uint32_t>(word), field == Field::PackedRgba);
      return true;
    }
    long long negative = 0;
    if (!isFloating(type) && parseNumber(token, negative) && negative >= INT32_MIN && negative < 0) {
      setPacked(p, static_cast<std::uint32_t>(negative), field == Field::PackedRgba);
      return true;
    }
    float bits = 0.0f;
    if (!isFloating(type) || !parseNumber(token, bits))
      return false;
    std::uint32_t packed = 0;
    std::memcpy(&packed, &bits, 4);
    setPacked(p, packed, field == Field::PackedRgba);
    return true;
  }
  case Field::Cavity: {
    long long value = 0;
    if (!parseNumber(token, value) || !fitsInt(value))
      return false;
    cavity = static_cast<int>(value);
    return true;
  }
  }
  return true;
}

/// Sets the organisation and `is_dense` once all points are in.
inline void
finishCloud(pcl::PointCloud<Point>& cloud, std::uint32_t width, std::uint32_t height)
{
  cloud.width = width;
  cloud.height = height;
  bool dense = true;
  for (const Point& p : cloud.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      dense = false;
      break;
    }
  cloud.is_dense = dense;
}

/// Throws IoError naming `path` unless `cavity` (may be null: no labels) has one label
/// per point of a cloud of `points`. saveCloud and writePly check with it before any
/// writer runs; the format writers rely on it.
inline void
checkCavityLabels(const std::string& path, std::size_t points, const std::vector<int>* cavity)
{
  if (cavity && cavity->size() != points)
    throw IoError(path, std::to_string(cavity->size()) + " cavity labels for " + std::to_string(points) + " points");
}

/// Runs a reader or writer so that only IoError leaves it: allocation failures and
/// any other standard exception become an IoError naming the file.
template <typename Function>
inline auto
guarded(const std::string& path, Function&& function) -> decltype(function())
{
  try {
    return function();
  }
  catch (const IoError&) {
    throw;
  }
  catch (const std::bad_alloc&) {
    throw IoError(path, "out of memory");
  }
  catch (const std::exception& error) {
    throw IoError(path, error.what());
  }
  catch (...) {
    throw IoError(path, "unexpected error");
  }
}

} // namespace crass::detail
