#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace crass {

/// A closed, torso-like surface in millimetres, a stand-in for the paper's body scans
/// (Sec. 4.5): hips, waist and chest of elliptic section, shoulders rounding into a
/// neck, a navel-like dent (9 mm deep), low-amplitude muscle-like bumps (abdominal
/// muscles, pectorals, shoulder blades, buttocks, a spine groove, a 0.6 mm ripple),
/// closed by domes at the bottom and on top of the neck. z is up, +y is the front.
///
/// The surface is parametric: t in [0, 1] runs along a meridian from the bottom pole
/// (t = 0) to the top of the neck (t = 1), v in [0, 2 pi) around it (v = pi/2 faces
/// front). It is C1 everywhere, so its normal is continuous; normals are computed from
/// the exact partial derivatives (central differences at 1e-6 in parameter space, far
/// below float precision).
///
/// \code
/// crass::BodySurface body;
/// Eigen::Vector3d navel = body.pointAt(crass::BodySurface::kNavelHeight, 0.5 * EIGEN_PI);
/// \endcode
class BodySurface {
public:
  /// Height of the navel's centre (mm); it lies at v = pi/2.
  static constexpr double kNavelHeight = 300.0;
  /// Heights spanned: bottom pole at 0, top of the neck at 750.
  static constexpr double kHeight = 750.0;

  /// The surface point at (t, v).
  Eigen::Vector3d
  point(double t, double v) const;

  /// Partial derivatives with respect to t and v (columns 0 and 1).
  Eigen::Matrix<double, 3, 2>
  jacobian(double t, double v) const;

  /// The outward unit normal at (t, v).
  Eigen::Vector3d
  normal(double t, double v) const;

  /// The point of the torso wall (between the bottom dome and the shoulders, heights
  /// 70-560 mm) at height `z` and angle `v`, dent and bumps included.
  Eigen::Vector3d
  pointAt(double z, double v) const;

  /// Named places for placing cavities: navel, abdomen, chest, back, side, hip, neck
  /// (name, point) in that order.
  std::vector<std::pair<std::string, Eigen::Vector3d>>
  landmarks() const;
};

/// How `makeBody` places its points on `BodySurface`. Every mode puts each point
/// exactly on the analytic surface (it is evaluated at a parameter (t, v)) with the
/// exact outward normal there, and is deterministic for a seed whatever the thread
/// count. The figures are nearest-neighbour distances in AMD (their mean) on 1M points,
/// seed 1: their std / mean and their 1 % and 99 % quantiles (test_assess
/// "[.body_sampling_stats]" measures them).
enum class BodySampling {
  /// Dart throwing, then `relaxation_iterations` tangential repulsion steps: locally
  /// near-hexagonal, like a structured-light scanner's regular grid or a remeshed
  /// scan. std/mean 3.9 %, 0.91-1.09 AMD; AMD 0.755 mm. The default, and the only
  /// sampling before the modes existed (its output is unchanged).
  Relaxed,
  /// Area-weighted Poisson-disk dart throwing (no two points closer than 0.7 target
  /// spacings), not relaxed: blue noise, like a multi-view scan merged by a Poisson
  /// disk resampler (MeshLab, CloudCompare). std/mean 8.7 %, 0.90-1.29 AMD; AMD
  /// 0.656 mm. The same cloud as `Relaxed` with `relaxation_iterations` = 0.
  Poisson,
  /// Independent, uniformly area-weighted points: a cloud resampled at random or an
  /// unstructured photogrammetry cloud. The Rayleigh law of a Poisson process:
  /// std/mean 52 %, 0.11-2.42 AMD; AMD 0.394 mm.
  Random,
  /// Points on closed scan lines running around the body (rings at a fixed fraction of
  /// each meridian's arc length, so they are evenly spaced over the domes and
  /// shoulders too), `scanline_spacing` times farther apart across the lines than
  /// along them, with a little jitter (10 % of the spacing along a line, 4 % of the
  /// gap across): a laser-line body scanner, a line-stripe or LiDAR sweep. The
  /// nearest neighbour is on the same line: std/mean 6 %, 0.87-1.13 AMD; AMD 0.477 mm;
  /// the next line is 2.5 AMD away at the default.
  Scanlines,
  /// Poisson-disk dart throwing whose spacing varies smoothly over the body, the point
  /// density `density_contrast` times higher in the densest region (the front of the
  /// chest and the neck) than in the sparsest (the lower back and the hips): like a
  /// mesh decimated adaptively or an SMPL-X-style template whose vertices crowd where
  /// there is detail. Blue noise locally (the nearest distance over the local spacing
  /// spreads as in `Poisson`); over the body, at the default contrast 4, std/mean
  /// 20 %, 0.69-1.55 AMD; AMD 0.646 mm (contrast 16: std/mean 36 %).
  Adaptive
};

/// "relaxed", "poisson", "random", "scanlines", "adaptive".
const char*
toString(BodySampling sampling);
/// The sampling named `name`; throws std::invalid_argument for any other name.
BodySampling
bodySamplingFromString(const std::string& name);

/// How `makeBody` samples the surface.
struct BodyParameters {
  /// Points wanted; the result has this many unless dart throwing runs out of room.
  /// The surface is about 0.62 m^2; 1M relaxed points have an AMD of 0.755 mm.
  std::size_t points = 1000000;
  /// Seed of the sampling; the same seed gives the same cloud.
  std::uint64_t seed = 1;
  /// Where the points go (default `Relaxed`).
  BodySampling sampling = BodySampling::Relaxed;
  /// `Relaxed` only: repulsion steps after the dart throwing, which turn the
  /// blue-noise sample into a locally near-hexagonal one like a structured-light scan
  /// (0 leaves it as thrown, as `Poisson` does). Default 16.
  int relaxation_iterations = 16;
  /// `Scanlines` only: the distance between neighbouring scan lines over the spacing
  /// of the points along a line (about the AMD of the result), so the anisotropy of
  /// the sampling. Default 2.5, reference range 1-4 (1: as close across as along).
  double scanline_spacing = 2.5;
  /// `Adaptive` only: the highest point density over the lowest (the local spacing
  /// varies by its square root). Default 4, reference range 1-16 (1: uniform, as
  /// `Poisson`).
  double density_contrast = 4.0;
  /// Threads (0: every core); the output does not depend on it.
  unsigned threads = 0;
};

/// Points on `BodySurface` with exact outward normals, sampled as
/// `parameters.sampling` says (see `BodySampling`). The relaxed default is area-weighted
/// dart throwing (no two points closer than 0.7 x the target spacing, the spacing of a
/// hexagonal lattice of `points` points on the surface) followed by tangential
/// repulsion (a soft kernel over 2.5 spacings), each point staying exactly on the
/// surface (it moves in (t, v)); `crass fill` finds no closed cavity in that complete
/// body. Deterministic for a seed.
///
/// \code
/// crass::BodyParameters p;
/// p.points = 200000;
/// p.sampling = crass::BodySampling::Scanlines;
/// pcl::PointCloud<pcl::PointNormal> scan = crass::makeBody(p);
/// \endcode
pcl::PointCloud<pcl::PointNormal>
makeBody(const BodyParameters& parameters = BodyParameters());

} // namespace crass
