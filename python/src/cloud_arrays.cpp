#include "cloud_arrays.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace crass::python {

namespace {

std::string
shapeOf(const InputArray& array)
{
  std::string text = "(";
  for (std::size_t k = 0; k < array.ndim(); ++k)
    text += (k ? ", " : "") + std::to_string(array.shape(k));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

/// Calls `store(i, x, y, z)` for every row of an (N, 3) array of Scalar, converted to
/// float; throws on the first row that is not finite in float.
template <typename Scalar, typename Store>
void
readRows(const InputArray& array, const char* name, Store store)
{
  const auto* base = static_cast<const Scalar*>(array.data());
  const std::int64_t row = array.stride(0), column = array.stride(1);
  for (std::size_t i = 0; i < array.shape(0); ++i) {
    const Scalar* r = base + static_cast<std::int64_t>(i) * row;
    const float x = static_cast<float>(r[0]), y = static_cast<float>(r[column]), z = static_cast<float>(r[2 * column]);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      char text[160];
      std::snprintf(text, sizeof text, "%s[%zu] = (%g, %g, %g) is not finite%s", name, i, double(r[0]),
                    double(r[column]), double(r[2 * column]),
                    std::isfinite(double(r[0]) + double(r[column]) + double(r[2 * column])) ? " in float32" : "");
      throw std::invalid_argument(text);
    }
    store(i, x, y, z);
  }
}

template <typename Store>
void
readRows(const InputArray& array, const char* name, Store store)
{
  if (checkRows(array, name) == "float32")
    readRows<float>(array, name, store);
  else
    readRows<double>(array, name, store);
}

} // namespace

std::string
checkRows(const InputArray& array, const char* name)
{
  if (array.ndim() != 2 || array.shape(1) != 3)
    throw std::invalid_argument(std::string(name) + " must have shape (N, 3), got " + shapeOf(array));
  if (array.dtype() == nb::dtype<float>())
    return "float32";
  if (array.dtype() == nb::dtype<double>())
    return "float64";
  throw std::invalid_argument(std::string(name) + " must be float32 or float64");
}

PipelineCloud::Ptr
toCloud(const InputArray& points, const InputArray* normals)
{
  checkRows(points, "points");
  const std::size_t n = points.shape(0);
  if (normals) {
    checkRows(*normals, "normals");
    if (normals->shape(0) != n)
      throw std::invalid_argument("normals must have as many rows as points (" + std::to_string(n) + "), got " +
                                  std::to_string(normals->shape(0)));
  }
  // The values crass's readers give the fields a file does not have.
  PipelinePoint blank;
  blank.x = blank.y = blank.z = 0.0f;
  blank.normal_x = blank.normal_y = blank.normal_z = std::numeric_limits<float>::quiet_NaN();
  blank.curvature = 0.0f;
  blank.r = blank.g = blank.b = blank.a = 255;
  auto cloud = std::make_shared<PipelineCloud>(static_cast<std::uint32_t>(n), 1, blank);
  readRows(points, "points", [&](std::size_t i, float x, float y, float z) {
    PipelinePoint& p = (*cloud)[i];
    p.x = x;
    p.y = y;
    p.z = z;
  });
  if (normals)
    readRows(*normals, "normals", [&](std::size_t i, float x, float y, float z) {
      PipelinePoint& p = (*cloud)[i];
      p.normal_x = x;
      p.normal_y = y;
      p.normal_z = z;
    });
  return cloud;
}

std::vector<int>
toLabels(const InputArray& labels, std::size_t size, const char* name)
{
  if (labels.ndim() != 1 || labels.shape(0) != size)
    throw std::invalid_argument(std::string(name) + " must have shape (" + std::to_string(size) + ",), got " +
                                shapeOf(labels));
  const auto read = [&](auto tag) {
    using T = decltype(tag);
    const auto* base = static_cast<const T*>(labels.data());
    std::vector<int> out(size);
    for (std::size_t i = 0; i < size; ++i) {
      const T v = base[static_cast<std::int64_t>(i) * labels.stride(0)];
      if constexpr (sizeof(T) > sizeof(int))
        if (v < T(std::numeric_limits<int>::min()) || v > T(std::numeric_limits<int>::max()))
          throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) + "] does not fit in int32");
      out[i] = static_cast<int>(v);
    }
    return out;
  };
  if (labels.dtype() == nb::dtype<std::int32_t>())
    return read(std::int32_t());
  if (labels.dtype() == nb::dtype<std::int64_t>())
    return read(std::int64_t());
  throw std::invalid_argument(std::string(name) + " must be int32 or int64");
}

} // namespace crass::python
