#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace crass::detail {

/// The numeric types that PLY and PCD files store.
enum class ScalarType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

constexpr std::size_t
scalarSize(ScalarType type)
{
  switch (type) {
  case ScalarType::Int8:
  case ScalarType::UInt8: return 1;
  case ScalarType::Int16:
  case ScalarType::UInt16: return 2;
  case ScalarType::Int32:
  case ScalarType::UInt32:
  case ScalarType::Float32: return 4;
  case ScalarType::Int64:
  case ScalarType::UInt64:
  case ScalarType::Float64: return 8;
  }
  return 1;
}

constexpr bool
isFloating(ScalarType type)
{
  return type == ScalarType::Float32 || type == ScalarType::Float64;
}

constexpr bool host_is_little_endian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

/// Reads one T from unaligned memory, reversing its bytes when `swap` is set.
template <typename T>
inline T
loadRaw(const char* at, bool swap)
{
  T value;
  if (!swap) {
    std::memcpy(&value, at, sizeof(T));
    return value;
  }
  char reversed[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i)
    reversed[i] = at[sizeof(T) - 1 - i];
  std::memcpy(&value, reversed, sizeof(T));
  return value;
}

/// The value at `at` as a double (exact for every type but 64-bit integers > 2^53).
inline double
loadDouble(const char* at, ScalarType type, bool swap)
{
  switch (type) {
  case ScalarType::Int8: return loadRaw<std::int8_t>(at, false);
  case ScalarType::UInt8: return loadRaw<std::uint8_t>(at, false);
  case ScalarType::Int16: return loadRaw<std::int16_t>(at, swap);
  case ScalarType::UInt16: return loadRaw<std::uint16_t>(at, swap);
  case ScalarType::Int32: return loadRaw<std::int32_t>(at, swap);
  case ScalarType::UInt32: return loadRaw<std::uint32_t>(at, swap);
  case ScalarType::Int64: return static_cast<double>(loadRaw<std::int64_t>(at, swap));
  case ScalarType::UInt64: return static_cast<double>(loadRaw<std::uint64_t>(at, swap));
  case ScalarType::Float32: return loadRaw<float>(at, swap);
  case ScalarType::Float64: return loadRaw<double>(at, swap);
  }
  return 0.0;
}

/// The value at `at` as a float; float32 is copied bit for bit (NaN payloads kept).
inline float
loadFloat(const char* at, ScalarType type, bool swap)
{
  if (type == ScalarType::Float32)
    return loadRaw<float>(at, swap);
  return static_cast<float>(loadDouble(at, type, swap));
}

/// The value at `at` as an integer; false when it is a float that is not a whole
/// number or an unsigned 64-bit value above INT64_MAX.
inline bool
loadInteger(const char* at, ScalarType type, bool swap, long long& value)
{
  switch (type) {
  case ScalarType::Int64: value = loadRaw<std::int64_t>(at, swap); return true;
  case ScalarType::UInt64: {
    const std::uint64_t wide = loadRaw<std::uint64_t>(at, swap);
    value = static_cast<long long>(wide);
    return wide <= static_cast<std::uint64_t>(INT64_MAX);
  }
  case ScalarType::Float32:
  case ScalarType::Float64: {
    const double wide = loadDouble(at, type, swap);
    if (!std::isfinite(wide) || wide != std::floor(wide) || std::fabs(wide) > 9.0e15)
      return false;
    value = static_cast<long long>(wide);
    return true;
  }
  default: value = static_cast<long long>(loadDouble(at, type, swap)); return true;
  }
}

} // namespace crass::detail
