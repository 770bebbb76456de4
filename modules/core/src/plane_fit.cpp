#include <crass/core/plane_fit.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace crass {

Plane
fitPlane(const Eigen::Vector3d& centroid, const Eigen::Matrix3d& covariance)
{
  Plane plane;
  plane.centroid = centroid;
  // The closed-form 3x3 solver is several times faster than the iterative one and,
  // in double precision on centred moments, accurate enough for normals.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  // Eigenvalues come ascending: column 0 is the normal, column 2 the main axis.
  const Eigen::Matrix3d& v = solver.eigenvectors();
  plane.axes.col(0) = v.col(2);
  plane.axes.col(1) = v.col(1);
  plane.axes.col(2) = v.col(2).cross(v.col(1)).normalized();
  plane.variances = solver.eigenvalues().reverse();
  return plane;
}

Plane
fitPlane(const Eigen::Ref<const Eigen::Matrix3Xd>& points)
{
  const Eigen::Index n = points.cols();
  if (n == 0)
    return Plane();
  const Eigen::Vector3d centroid = points.rowwise().mean();
  const Eigen::Matrix3Xd centred = points.colwise() - centroid;
  const Eigen::Matrix3d covariance = centred * centred.transpose() / double(n);
  return fitPlane(centroid, covariance);
}

} // namespace crass
