#pragma once

#include <crass/core/bezier_patch.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace crass {

/// The measured surface round a cavity, in the cavity's local frame, as the data of
/// `fitHeightField`.
struct HeightFieldData {
  /// 3 x K points (x, y, height z).
  Eigen::Matrix3Xd points;
  /// K positive weights.
  Eigen::VectorXd weights;
  /// 2 x K slopes (dz/dx, dz/dy) from the points' normals; used where
  /// `slope_weights` is positive. May be empty (no slope data).
  Eigen::Matrix2Xd slopes;
  /// K weights of the slope data (0: the point has no usable normal), or empty.
  Eigen::VectorXd slope_weights;
  /// K fold labels in [0, folds) for cross-validation, or empty: no choice is made
  /// and the first candidate degree and smoothing are used.
  std::vector<int> fold;
};

/// How `fitHeightField` fits and what it chooses among.
struct HeightFieldFitOptions {
  /// Degrees N = M tried, within [1, kMaxBezierDegree].
  int min_degree = 1;
  int max_degree = 6;
  /// Both positive: the degrees (N, M) are fixed and only the smoothing is chosen.
  int degree_u = 0;
  int degree_v = 0;
  /// Smoothing lengths tried, in units of `spacing`: the bending weight is
  /// lambda = mean weight * (beta * spacing)^4 / spacing^2, so features shorter than
  /// beta spacings are smoothed while the patch follows longer ones.
  std::vector<double> smoothing = {0.05, 0.1, 0.2, 0.4, 0.8};
  /// The local sampling spacing h of the data (cloud units): the unit of the
  /// smoothing lengths and the floor of the robust scale.
  double spacing = 1.0;
  /// Number of folds of `HeightFieldData::fold`.
  int folds = 4;
  /// Iteratively reweighted least squares with Huber weights: iterations of the
  /// reweighting (0: plain weighted least squares).
  int robust_iterations = 4;
  /// Huber threshold in units of the robust scale (1.4826 x the median absolute
  /// residual, at least `scale_floor` spacings).
  double huber_threshold = 1.345;
  double scale_floor = 0.05;
  /// Relative slack of the choice towards lower degrees and stronger smoothing.
  double tolerance = 0.05;
};

/// A height-field Bezier patch fitted by `fitHeightField`.
struct HeightFieldFit {
  /// False when the data cannot determine a patch; `error` says why.
  bool ok = false;
  std::string error;
  /// Control points p_ij = (x_i, y_j, z_ij) with x_i, y_j evenly spaced over the
  /// domain, so the patch is the graph of a function over its local xy rectangle and
  /// f(u, v) lies above domain.toXy(u, v).
  BezierPatch patch;
  UvDomain domain;
  int degree_u = 0;
  int degree_v = 0;
  /// The chosen smoothing length, in spacings.
  double smoothing = 0.0;
  /// RMS over the held-out folds of the weighted prediction error at the chosen
  /// degree and smoothing (NaN without folds), cloud units.
  double held_out_rms = 0.0;
  /// RMS height residual over all points (unweighted) and the robust scale.
  double rms_residual = 0.0;
  double robust_scale = 0.0;
  /// Points whose robust weight ended below one half (strays the fit discounted).
  std::size_t downweighted = 0;
  /// Set when a candidate could not be solved and a simpler one was used instead.
  std::string note;
};

/// Fits z = f(x, y) over `domain` as a tensor-product Bezier height field by
/// penalised least squares:
///   sum_k w_k r_k (f(x_k, y_k) - z_k)^2 + sum_k s_k |grad f(x_k, y_k) - g_k|^2
///   + lambda * integral (f_xx^2 + 2 f_xy^2 + f_yy^2) dx dy,
/// with r_k the robust (Huber) weights of iteratively reweighted least squares, s_k
/// the slope weights and g_k the slopes. The bending term makes every degree
/// well-posed on a ring of data (it sets what no point constrains, as a thin plate
/// would) and keeps high degrees from oscillating inside a large cavity. Degree and
/// smoothing are chosen by cross-validation over the folds: each fold is predicted by
/// the fit on the others, and the simplest candidate within `tolerance` of the best
/// held-out error wins.
HeightFieldFit
fitHeightField(const HeightFieldData& data,
               const UvDomain& domain,
               const HeightFieldFitOptions& options,
               const LocalFrame& frame = LocalFrame());

/// The bending energy integral (f_xx^2 + 2 f_xy^2 + f_yy^2) dx dy of a height-field
/// patch over its domain, as the quadratic form c^T R c of its heights c (index
/// i * (N + 1) + j). Exact (Gauss-Legendre quadrature of the polynomial products).
Eigen::MatrixXd
bendingEnergyMatrix(int degree_u, int degree_v, const Eigen::Vector2d& domain_size);

} // namespace crass
