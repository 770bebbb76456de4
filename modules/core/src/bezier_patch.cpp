#include <crass/core/bernstein.h>
#include <crass/core/bezier_patch.h>

#include <Eigen/Geometry>

#include <cassert>

namespace crass {

BezierPatch::BezierPatch(int degree_u,
                         int degree_v,
                         const Eigen::Ref<const Eigen::Matrix3Xd>& control_points,
                         const LocalFrame& frame)
: degree_u_(degree_u), degree_v_(degree_v), control_points_(control_points), frame_(frame)
{
  assert(degree_u >= 0 && degree_u <= kMaxBezierDegree);
  assert(degree_v >= 0 && degree_v <= kMaxBezierDegree);
  assert(control_points.cols() == (degree_u + 1) * (degree_v + 1));
}

Eigen::Vector3d
BezierPatch::positionLocal(double u, double v) const
{
  const BernsteinValues bu = bernsteinBasis(degree_u_, u);
  const BernsteinValues bv = bernsteinBasis(degree_v_, v);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i <= degree_u_; ++i)
    for (int j = 0; j <= degree_v_; ++j)
      p += bu(i) * bv(j) * control_points_.col(i * (degree_v_ + 1) + j);
  return p;
}

PatchPoint
BezierPatch::evaluateLocal(double u, double v) const
{
  const BernsteinValues bu = bernsteinBasis(degree_u_, u);
  const BernsteinValues bv = bernsteinBasis(degree_v_, v);
  const BernsteinValues du = bernsteinBasisDerivative(degree_u_, u);
  const BernsteinValues dv = bernsteinBasisDerivative(degree_v_, v);
  PatchPoint out;
  out.position.setZero();
  out.du.setZero();
  out.dv.setZero();
  for (int i = 0; i <= degree_u_; ++i)
    for (int j = 0; j <= degree_v_; ++j) {
      const Eigen::Vector3d c = control_points_.col(i * (degree_v_ + 1) + j);
      out.position += bu(i) * bv(j) * c;
      out.du += du(i) * bv(j) * c;
      out.dv += bu(i) * dv(j) * c;
    }
  const Eigen::Vector3d n = out.du.cross(out.dv);
  const double norm = n.norm();
  out.normal = norm > 0.0 ? Eigen::Vector3d(n / norm) : Eigen::Vector3d::Zero();
  return out;
}

PatchPoint
BezierPatch::evaluate(double u, double v) const
{
  PatchPoint p = evaluateLocal(u, v);
  p.position = frame_.toWorld(p.position);
  p.du = frame_.directionToWorld(p.du);
  p.dv = frame_.directionToWorld(p.dv);
  p.normal = frame_.directionToWorld(p.normal);
  return p;
}

} // namespace crass
