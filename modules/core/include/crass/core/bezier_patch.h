#pragma once

#include <Eigen/Core>

namespace crass {

/// A rigid local coordinate system (the paper's X_cavL Y_cavL Z_cavL).
struct LocalFrame {
  /// Origin in world coordinates.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  /// Columns: the x, y and z axes in world coordinates (orthonormal, right-handed).
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();

  Eigen::Vector3d
  toLocal(const Eigen::Vector3d& world) const
  {
    return axes.transpose() * (world - origin);
  }

  Eigen::Vector3d
  toWorld(const Eigen::Vector3d& local) const
  {
    return origin + axes * local;
  }

  Eigen::Vector3d
  directionToWorld(const Eigen::Vector3d& local) const
  {
    return axes * local;
  }
};

/// The planar (u, v) mapping of a patch: the rectangle [min, max] of the local xy plane
/// is the parameter square [0, 1]^2 (paper Sec. 3.7).
struct UvDomain {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Ones();

  Eigen::Vector2d
  toUv(const Eigen::Vector2d& xy) const
  {
    return (xy - min).cwiseQuotient(max - min);
  }

  Eigen::Vector2d
  toXy(const Eigen::Vector2d& uv) const
  {
    return min + uv.cwiseProduct(max - min);
  }
};

/// Position, first partial derivatives and unit normal of a patch at one (u, v).
struct PatchPoint {
  Eigen::Vector3d position;
  Eigen::Vector3d du;
  Eigen::Vector3d dv;
  /// (du x dv) normalised; zero where the patch is degenerate.
  Eigen::Vector3d normal;
};

/// A tensor-product Bezier patch f(u, v) = sum_ij B_i^N(u) B_j^M(v) p_ij (paper
/// eq. 3.12), with its control points in a local frame.
///
/// Control point p_ij is column i * (M + 1) + j of `controlPoints()`. Evaluation is
/// in local coordinates (`evaluateLocal`) or in world coordinates (`evaluate`).
/// \code
/// crass::BezierPatch patch(2, 2, control_points, frame);
/// crass::PatchPoint p = patch.evaluate(0.5, 0.5);  // world position and normal
/// \endcode
class BezierPatch {
public:
  BezierPatch() = default;
  /// Degrees in [0, kMaxBezierDegree]; `control_points` is 3 x (N + 1)(M + 1).
  BezierPatch(int degree_u,
              int degree_v,
              const Eigen::Ref<const Eigen::Matrix3Xd>& control_points,
              const LocalFrame& frame = LocalFrame());

  int
  degreeU() const
  {
    return degree_u_;
  }

  int
  degreeV() const
  {
    return degree_v_;
  }

  const Eigen::Matrix3Xd&
  controlPoints() const
  {
    return control_points_;
  }

  /// Control point p_ij in local coordinates.
  Eigen::Vector3d
  controlPoint(int i, int j) const
  {
    return control_points_.col(i * (degree_v_ + 1) + j);
  }

  const LocalFrame&
  frame() const
  {
    return frame_;
  }

  /// Position, derivatives and normal in the local frame.
  PatchPoint
  evaluateLocal(double u, double v) const;

  /// Position, derivatives and normal in world coordinates.
  PatchPoint
  evaluate(double u, double v) const;

  /// Position only, local frame (cheaper than `evaluateLocal`).
  Eigen::Vector3d
  positionLocal(double u, double v) const;

private:
  int degree_u_ = 0;
  int degree_v_ = 0;
  Eigen::Matrix3Xd control_points_ = Eigen::Matrix3Xd::Zero(3, 1);
  LocalFrame frame_;
};

} // namespace crass
