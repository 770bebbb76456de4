#pragma once

// The samplers behind crass::makeBody. Each returns parameters (t, v) of
// crass::BodySurface, so that every point is evaluated on the analytic surface and its
// normal is exact; makeBody turns them into points.

#include <crass/assess/synthetic_body.h>
#include <crass/core/random.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <vector>

namespace crass::detail {

/// Surface points with the parameters they were evaluated at.
struct BodySamples {
  std::vector<Eigen::Vector2d> param; // (t, v)
  std::vector<Eigen::Vector3d> pos;
};

/// The area of each cell of a 1024 x 1024 grid over (t, v), optionally times a
/// weight of the cell centre's position, cumulated, to draw parameters with probability
/// proportional to area x weight.
class ParameterTable {
public:
  using Weight = std::function<double(const Eigen::Vector3d&)>;

  /// Without `weight`, cells are drawn by area alone.
  ParameterTable(const BodySurface& body, int threads, const Weight& weight = Weight());

  /// The surface area (mm^2).
  double
  area() const
  {
    return area_;
  }
  /// The integral of the weight over the surface (the area when unweighted).
  double
  weightedArea() const
  {
    return cumulative_.back();
  }
  /// A random parameter, drawn with three uniforms of `random`.
  Eigen::Vector2d
  draw(SplitMix64& random) const;

private:
  std::vector<double> cumulative_;
  double area_ = 0.0;
};

/// The spacing of a hexagonal lattice of `points` points on `area`.
double
hexSpacing(double area, double points);

/// Dart throwing: candidates drawn from `table`, each kept when no kept point is
/// closer than the mean of the two points' exclusion radii. `radius` gives a point's
/// radius, at most `max_radius`. Stops at `wanted` points or after 12 x `wanted`
/// candidates.
BodySamples
throwDarts(const BodySurface& body,
           const ParameterTable& table,
           std::size_t wanted,
           std::uint64_t seed,
           double max_radius,
           const std::function<double(const Eigen::Vector3d&)>& radius);

/// `wanted` independent draws from `table`.
BodySamples
drawIndependent(const BodySurface& body, const ParameterTable& table, std::size_t wanted, std::uint64_t seed);

/// Reorders the samples along a coarse grid (z in steps of 4 `spacing`, then angle) so
/// that neighbours are near in memory.
void
sortForLocality(BodySamples& samples, double spacing);

/// Tangential repulsion (a soft kernel over 2.5 `spacing`), every point moving in
/// (t, v) so it stays on the surface; independent of the thread count.
void
relax(const BodySurface& body, BodySamples& samples, double spacing, int iterations, int threads);

/// Dart throwing at a spacing varying smoothly over the body, the density `contrast`
/// times higher at its densest than at its sparsest (see crass::BodySampling::Adaptive),
/// sorted for locality.
BodySamples
throwAdaptiveDarts(const BodySurface& body, std::size_t wanted, double contrast, std::uint64_t seed, int threads);

/// Closed scan lines around the body with `line_ratio` x farther apart than the points
/// along them, `wanted` points in all (see crass::BodySampling::Scanlines).
BodySamples
traceScanlines(
    const BodySurface& body, double area, std::size_t wanted, double line_ratio, std::uint64_t seed, int threads);

} // namespace crass::detail
