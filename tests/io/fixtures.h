#pragma once

#include "../support/shared_data.h"
#include "../support/temp_dir.h"

#include <crass/io/cloud_io.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace test_io {

using Cloud = pcl::PointCloud<pcl::PointXYZRGBNormal>;

/// A cloud whose every field varies: coordinates over several magnitudes (and
/// negative), unit normals, all colour values, alpha 255.
inline Cloud
makeCloud(std::size_t n, std::uint32_t seed = 7)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<int> byte(0, 255);
  Cloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    pcl::PointXYZRGBNormal p;
    const float scale = std::pow(10.0f, float(int(i % 7) - 3));
    p.x = unit(random) * scale;
    p.y = unit(random) * 1000.0f;
    p.z = unit(random) * 1e-3f + float(i);
    float nx = unit(random), ny = unit(random), nz = unit(random) + 2.0f;
    const float length = std::sqrt(nx * nx + ny * ny + nz * nz);
    p.normal_x = nx / length;
    p.normal_y = ny / length;
    p.normal_z = nz / length;
    p.curvature = 0.0f;
    p.r = static_cast<std::uint8_t>(byte(random));
    p.g = static_cast<std::uint8_t>(i % 256);
    p.b = static_cast<std::uint8_t>(255 - i % 256);
    p.a = 255;
    cloud.push_back(p);
  }
  return cloud;
}

/// Labels -1 (original point) and 0..5 (cavity ids), plus the int extremes.
inline std::vector<int>
makeLabels(std::size_t n)
{
  std::vector<int> labels(n);
  for (std::size_t i = 0; i < n; ++i)
    labels[i] = int(i % 7) - 1;
  if (n > 2) {
    labels[1] = std::numeric_limits<int>::max();
    labels[2] = std::numeric_limits<int>::min();
  }
  return labels;
}

/// Equal bit for bit, or both NaN (ascii text keeps NaN, not its payload).
inline bool
sameFloat(float a, float b)
{
  if (std::isnan(a) || std::isnan(b))
    return std::isnan(a) && std::isnan(b);
  std::uint32_t ua, ub;
  std::memcpy(&ua, &a, 4);
  std::memcpy(&ub, &b, 4);
  return ua == ub;
}

/// Checks that `loaded` holds `expected`'s coordinates exactly, and its normals and
/// colour when asked; else that they have the documented defaults.
inline void
checkSameCloud(const Cloud& expected, const Cloud& loaded, bool normals, bool colour)
{
  REQUIRE(loaded.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& e = expected[i];
    const auto& l = loaded[i];
    INFO("point " << i);
    REQUIRE(sameFloat(e.x, l.x));
    REQUIRE(sameFloat(e.y, l.y));
    REQUIRE(sameFloat(e.z, l.z));
    if (normals) {
      REQUIRE(sameFloat(e.normal_x, l.normal_x));
      REQUIRE(sameFloat(e.normal_y, l.normal_y));
      REQUIRE(sameFloat(e.normal_z, l.normal_z));
    }
    else {
      REQUIRE(std::isnan(l.normal_x));
      REQUIRE(std::isnan(l.normal_y));
      REQUIRE(std::isnan(l.normal_z));
    }
    if (colour) {
      REQUIRE(int(e.r) == int(l.r));
      REQUIRE(int(e.g) == int(l.g));
      REQUIRE(int(e.b) == int(l.b));
    }
    else {
      REQUIRE(int(l.r) == 255);
      REQUIRE(int(l.g) == 255);
      REQUIRE(int(l.b) == 255);
    }
  }
}

using TempDir = crass::test::TempDir;
using crass::test::sharedDataDir;

inline void
writeBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out.good());
}

inline std::string
readBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Builds binary payloads value by value, in either byte order.
class Bytes {
public:
  explicit Bytes(bool big_endian = false) : big_(big_endian) {}

  template <typename T>
  Bytes&
  put(T value)
  {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    const bool host_big = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
    if (big_ != host_big)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
        std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    data_.append(raw, sizeof(T));
    return *this;
  }

  const std::string&
  str() const
  {
    return data_;
  }

private:
  bool big_;
  std::string data_;
};

/// The IoError message of `function`, failing the test if it throws nothing or
/// anything else. Messages are one line.
template <typename Function>
std::string
ioErrorOf(Function&& function)
{
  try {
    function();
  }
  catch (const crass::IoError& error) {
    const std::string message = error.what();
    CHECK(message.find('\n') == std::string::npos);
    return message;
  }
  catch (const std::exception& error) {
    FAIL("not an IoError: " << error.what());
  }
  FAIL("no IoError thrown");
  return {};
}

/// A small LZF compressor (greedy, brute-force match search), so that tests can
/// make binary_compressed PCD files that use back references.
inline std::string
lzfCompress(const std::string& in)
{
  std::string out, literal;
  const auto flush = [&] {
    for (std::size_t k = 0; k < literal.size(); k += 32) {
      const std::size_t n = std::min<std::size_t>(32, literal.size() - k);
      out += char(n - 1);
      out.append(literal, k, n);
    }
    literal.clear();
  };
  std::size_t i = 0;
  while (i < in.size()) {
    std::size_t best = 0, distance = 0;
    for (std::size_t d = 1; d <= std::min<std::size_t>(i, 2048); ++d) {
      std::size_t length = 0;
      while (length < 264 && i + length < in.size() && in[i + length] == in[i - d + length])
        ++length;
      if (length > best)
        best = length, distance = d;
    }
    if (best < 3) {
      literal += in[i++];
      continue;
    }
    flush();
    const std::size_t length = best - 2, offset = distance - 1;
    if (length < 7)
      out += char((length << 5) | (offset >> 8));
    else {
      out += char((7 << 5) | (offset >> 8));
      out += char(length - 7);
    }
    out += char(offset & 0xff);
    i += best;
  }
  flush();
  return out;
}

} // namespace test_io
