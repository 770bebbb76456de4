#pragma once

#include <crass/core/bezier_patch.h>

#include <Eigen/Core>

#include <vector>

namespace crass {

/// The degree chosen for a patch and how well it predicts held-out points.
struct DegreeChoice {
  /// N = M, in [min_degree, max_degree]; 0 when no degree could be tried.
  int degree = 0;
  /// RMS of |f(u_k, v_k) - T_k| over the held-out points, each predicted by the patch
  /// fitted without its fold, in the units of the targets.
  double held_out_rms = 0.0;
  /// Per degree tried (index degree - min_degree): the held-out RMS, or infinity when
  /// the folds left too few points for that degree.
  std::vector<double> scores;
};

/// Chooses the Bezier degree (N = M) of a weighted least-squares patch by
/// cross-validation: for each degree, each fold is predicted by the patch fitted on
/// the other folds (`fitBezierPatch`), and the degree with the smallest held-out RMS
/// wins; a lower degree within `tolerance` (relative) of the best is preferred, since
/// it oscillates less where no point constrains it. A degree whose folds leave fewer
/// than 1.5 points per unknown, or whose fit is rank deficient (points on a rim and a
/// rectangle border admit null patches from degree 4 on), is not used.
///
/// \param uv, targets, weights  as for `fitBezierPatch` (2 x K, 3 x K, K)
/// \param fold       K fold indices in [0, folds)
/// \param folds      number of folds (>= 2)
/// \param min_degree, max_degree  the degrees tried, within [1, kMaxBezierDegree]
/// \param tolerance  relative slack towards lower degrees (default 0.05)
DegreeChoice
chooseDegreeByCrossValidation(const Eigen::Ref<const Eigen::Matrix2Xd>& uv,
                              const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                              const Eigen::Ref<const Eigen::VectorXd>& weights,
                              const std::vector<int>& fold,
                              int folds,
                              int min_degree,
                              int max_degree,
                              double tolerance = 0.05);

} // namespace crass
