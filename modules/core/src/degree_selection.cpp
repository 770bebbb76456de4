#include <crass/core/bernstein.h>
#include <crass/core/degree_selection.h>
#include <crass/core/patch_fit.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crass {

DegreeChoice
chooseDegreeByCrossValidation(const Eigen::Ref<const Eigen::Matrix2Xd>& uv,
                              const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                              const Eigen::Ref<const Eigen::VectorXd>& weights,
                              const std::vector<int>& fold,
                              int folds,
                              int min_degree,
                              int max_degree,
                              double tolerance)
{
  DegreeChoice choice;
  const Eigen::Index n = uv.cols();
  min_degree = std::max(1, min_degree);
  max_degree = std::min(kMaxBezierDegree, max_degree);
  if (folds < 2 || static_cast<Eigen::Index>(fold.size()) != n || targets.cols() != n || weights.size() != n ||
      min_degree > max_degree)
    return choice;
  std::vector<Eigen::Index> size(static_cast<std::size_t>(folds), 0);
  for (int f : fold)
    if (f >= 0 && f < folds)
      ++size[static_cast<std::size_t>(f)];
  const double inf = std::numeric_limits<double>::infinity();
  for (int d = min_degree; d <= max_degree; ++d) {
    const Eigen::Index unknowns = (d + 1) * (d + 1);
    double sum2 = 0.0;
    Eigen::Index count = 0;
    bool usable = true;
    for (int f = 0; f < folds && usable; ++f) {
      const Eigen::Index held = size[static_cast<std::size_t>(f)];
      if (held == 0)
        continue;
      const Eigen::Index train = n - held;
      if (train < unknowns + unknowns / 2) { // fewer than 1.5 points per unknown
        usable = false;
        break;
      }
      Eigen::Matrix2Xd uv_t(2, train);
      Eigen::Matrix3Xd t_t(3, train);
      Eigen::VectorXd w_t(train);
      for (Eigen::Index k = 0, j = 0; k < n; ++k)
        if (fold[static_cast<std::size_t>(k)] != f) {
          uv_t.col(j) = uv.col(k);
          t_t.col(j) = targets.col(k);
          w_t(j) = weights(k);
          ++j;
        }
      const PatchFitResult fit = fitBezierPatch(d, d, uv_t, t_t, w_t);
      if (!fit.ok) {
        usable = false;
        break;
      }
      for (Eigen::Index k = 0; k < n; ++k)
        if (fold[static_cast<std::size_t>(k)] == f) {
          sum2 += (fit.patch.positionLocal(uv(0, k), uv(1, k)) - targets.col(k)).squaredNorm();
          ++count;
        }
    }
    choice.scores.push_back(usable && count > 0 ? std::sqrt(sum2 / double(count)) : inf);
  }
  const auto best = std::min_element(choice.scores.begin(), choice.scores.end());
  if (best == choice.scores.end() || !std::isfinite(*best))
    return choice;
  // Rounding noise of exact fits must not decide: a floor relative to the targets'
  // spread.
  const Eigen::Vector3d mean = targets.rowwise().mean();
  const double spread = std::sqrt((targets.colwise() - mean).squaredNorm() / double(n));
  const double threshold = *best * (1.0 + tolerance) + 1e-9 * spread;
  for (std::size_t k = 0; k < choice.scores.size(); ++k)
    if (choice.scores[k] <= threshold) {
      choice.degree = min_degree + static_cast<int>(k);
      choice.held_out_rms = choice.scores[k];
      break;
    }
  return choice;
}

} // namespace crass
