#include <crass/core/bernstein.h>
#include <crass/core/patch_fit.h>

#include <Eigen/QR>

#include <cmath>

namespace crass {

PatchFitResult
fitBezierPatch(int degree_u,
               int degree_v,
               const Eigen::Ref<const Eigen::Matrix2Xd>& uv,
               const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
               const Eigen::Ref<const Eigen::VectorXd>& weights,
               const LocalFrame& frame)
{
  PatchFitResult result;
  if (degree_u < 1 || degree_u > kMaxBezierDegree || degree_v < 1 || degree_v > kMaxBezierDegree) {
    result.error = "degree out of range [1, " + std::to_string(kMaxBezierDegree) + "]";
    return result;
  }
  const Eigen::Index count = uv.cols();
  const int unknowns = (degree_u + 1) * (degree_v + 1);
  if (targets.cols() != count || weights.size() != count) {
    result.error = "uv, targets and weights differ in size";
    return result;
  }
  if (count < unknowns) {
    result.error = "fewer fitting points than control points";
    return result;
  }

  // Row k of the design matrix holds B_i(u_k) B_j(v_k), scaled by sqrt(mu_k).
  Eigen::MatrixXd design(count, unknowns);
  Eigen::MatrixXd rhs(count, 3);
  for (Eigen::Index k = 0; k < count; ++k) {
    const BernsteinValues bu = bernsteinBasis(degree_u, uv(0, k));
    const BernsteinValues bv = bernsteinBasis(degree_v, uv(1, k));
    const double w = std::sqrt(weights(k));
    for (int i = 0; i <= degree_u; ++i)
      for (int j = 0; j <= degree_v; ++j)
        design(k, i * (degree_v + 1) + j) = w * bu(i) * bv(j);
    rhs.row(k) = w * targets.col(k).transpose();
  }

  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < unknowns) {
    result.error = "fitting points do not determine the patch (rank " + std::to_string(qr.rank()) + " of " +
                   std::to_string(unknowns) + ")";
    return result;
  }
  const Eigen::MatrixXd solution = qr.solve(rhs); // unknowns x 3
  result.patch = BezierPatch(degree_u, degree_v, solution.transpose(), frame);

  double sum = 0.0;
  for (Eigen::Index k = 0; k < count; ++k)
    sum += (result.patch.positionLocal(uv(0, k), uv(1, k)) - targets.col(k)).squaredNorm();
  result.rms_residual = std::sqrt(sum / double(count));
  result.ok = true;
  return result;
}

} // namespace crass
