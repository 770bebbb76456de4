#pragma once

// numpy arrays in and out of the pipeline's point layout, for the Python module.

#include <crass/pipeline/run_state.h>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

namespace crass::python {

namespace nb = nanobind;

/// Any array on the CPU, of any dtype, shape and strides: toCloud checks it, so a
/// caller's array is never converted (copied) by nanobind on the way in.
using InputArray = nb::ndarray<nb::ro, nb::device::cpu>;

/// "float32" or "float64" for an (N, 3) array of those; throws std::invalid_argument
/// naming `name` ("points", "normals") and what is wrong otherwise.
std::string
checkRows(const InputArray& array, const char* name);

/// Copies `points` and, when given, `normals` (each (N, 3), float32 or float64, any
/// strides) into the pipeline's layout: the one copy the data makes on the way in.
/// Fields without an array take the values loadCloud gives a file without them
/// (normals NaN, colour white, curvature 0), so a cloud from numpy runs exactly like
/// the same cloud read from a file. Throws std::invalid_argument naming the array
/// and the first row that is not finite in float32. Needs no GIL.
PipelineCloud::Ptr
toCloud(const InputArray& points, const InputArray* normals);

/// Copies a 1-D integer array of `size` values (the `cavity` labels) into ints;
/// throws std::invalid_argument naming `name` otherwise.
std::vector<int>
toLabels(const InputArray& labels, std::size_t size, const char* name);

/// A numpy array over `data` (no copy) that keeps `owner` alive; strides in
/// elements. `T` const gives a read-only array.
template <typename T>
nb::object
arrayView(T* data,
          std::initializer_list<std::size_t> shape,
          std::initializer_list<std::int64_t> strides,
          std::shared_ptr<const void> owner)
{
  static T empty[3] = {};
  auto* keep = new std::shared_ptr<const void>(std::move(owner));
  nb::capsule capsule(keep, [](void* p) noexcept { delete static_cast<std::shared_ptr<const void>*>(p); });
  return nb::ndarray<nb::numpy, T>(data ? data : empty, shape, capsule, strides).cast();
}

/// A numpy array that takes `values` over (no copy).
template <typename T>
nb::object
vectorArray(std::vector<T> values)
{
  auto owned = std::make_shared<std::vector<T>>(std::move(values));
  return arrayView(owned->data(), {owned->size()}, {1}, owned);
}

/// The (N, 3) positions or normals of `cloud` as a strided float32 view (no copy).
template <typename Cloud>
nb::object
cloudRows(const std::shared_ptr<Cloud>& cloud, bool normals)
{
  static_assert(sizeof(PipelinePoint) % sizeof(float) == 0, "points must be a whole number of floats");
  constexpr std::int64_t stride = sizeof(PipelinePoint) / sizeof(float);
  auto* first = cloud->empty() ? nullptr : (normals ? &cloud->front().normal_x : &cloud->front().x);
  return arrayView(first, {cloud->size(), 3}, {stride, 1}, cloud);
}

} // namespace crass::python
