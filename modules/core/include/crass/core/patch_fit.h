#pragma once

#include <crass/core/bezier_patch.h>

#include <Eigen/Core>

#include <string>

namespace crass {

/// Result of a least-squares patch fit.
struct PatchFitResult {
  /// False when the system had fewer points than unknowns or was rank deficient;
  /// `error` then says which.
  bool ok = false;
  std::string error;
  BezierPatch patch;
  /// Unweighted RMS of |f(u_k, v_k) - T_k| over the fitting points, in the units of the
  /// targets.
  double rms_residual = 0.0;
};

/// Weighted least-squares Bezier patch through targets T_k at parameters (u_k, v_k)
/// (paper eq. 3.13-3.15): minimises sum_k mu_k |f(u_k, v_k) - T_k|^2 over the control
/// points, all three coordinates, by column-pivoting QR on the weighted design matrix
/// (the normal equations are not formed: Bernstein bases of degree 3 and more are
/// ill-conditioned).
///
/// \param degree_u, degree_v  N and M in [1, kMaxBezierDegree]
/// \param uv       2 x K parameters of the fitting points
/// \param targets  3 x K fitting points, in the frame the patch will live in
/// \param weights  K positive weights mu_k (mu_b for boundary, mu_r for surrounding)
/// \param frame    stored in the returned patch, not used by the fit
PatchFitResult
fitBezierPatch(int degree_u,
               int degree_v,
               const Eigen::Ref<const Eigen::Matrix2Xd>& uv,
               const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
               const Eigen::Ref<const Eigen::VectorXd>& weights,
               const LocalFrame& frame = LocalFrame());

} // namespace crass
