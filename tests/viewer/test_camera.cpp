#include <crass/viewer/camera.h>

#include <catch2/catch.hpp>

#include <cmath>

TEST_CASE("camera names parse, bad ones are refused", "[camera]")
{
  CHECK(crass::parseCamera("front").preset == crass::CameraPreset::Front);
  CHECK(crass::parseCamera("top").preset == crass::CameraPreset::Top);
  CHECK(crass::parseCamera("bottom").preset == crass::CameraPreset::Bottom);
  CHECK(std::string(crass::toString(crass::CameraPreset::Bottom)) == "bottom");
  const crass::CameraChoice c = crass::parseCamera("cavity:12");
  CHECK(c.preset == crass::CameraPreset::Cavity);
  CHECK(c.cavity == 12);
  for (const char* bad : {"", "Front", "cavity:", "cavity:-1", "cavity:x", "cavity:3x", "side"})
    CHECK_THROWS_AS(crass::parseCamera(bad), std::invalid_argument);
}

TEST_CASE("preset views look at the centre from their side and fit the box", "[camera]")
{
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -2, -3), Eigen::Vector3d(3, 2, 1));
  const Eigen::Vector3d centre(1, 0, -1);
  const double radius = 0.5 * box.diagonal().norm();
  struct Case {
    crass::CameraPreset preset;
    Eigen::Vector3d side;
  };
  // Up y: front +z, right +x.
  for (const Case& c : {Case{crass::CameraPreset::Front, {0, 0, 1}}, Case{crass::CameraPreset::Back, {0, 0, -1}},
                        Case{crass::CameraPreset::Right, {1, 0, 0}}, Case{crass::CameraPreset::Left, {-1, 0, 0}},
                        Case{crass::CameraPreset::Top, {0, 1, 0}}, Case{crass::CameraPreset::Bottom, {0, -1, 0}}}) {
    const crass::CameraPose p = crass::presetPose(c.preset, box, 1, 30.0);
    CHECK((p.focal_point - centre).norm() < 1e-12);
    const Eigen::Vector3d view = p.position - p.focal_point;
    CHECK(view.normalized().dot(c.side) == Approx(1.0));
    // The bounding sphere fits the view angle.
    CHECK(std::asin(radius / view.norm()) <= 15.0 * EIGEN_PI / 180.0);
    CHECK(std::abs(p.view_up.dot(view.normalized())) < 1e-12);
  }
  CHECK(crass::presetPose(crass::CameraPreset::Front, box, 1, 30.0).view_up == Eigen::Vector3d::UnitY());
  // Up z: front +x.
  const crass::CameraPose z = crass::presetPose(crass::CameraPreset::Front, box, 2, 30.0);
  CHECK((z.position - z.focal_point).normalized().dot(Eigen::Vector3d::UnitX()) == Approx(1.0));
  CHECK(z.view_up == Eigen::Vector3d::UnitZ());
}

TEST_CASE("the bottom view looks up along the up axis, right kept on the right", "[camera]")
{
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -2, -3), Eigen::Vector3d(3, 2, 1));
  for (int up_axis = 0; up_axis < 3; ++up_axis) {
    INFO("up axis " << up_axis);
    const Eigen::Vector3d up = Eigen::Vector3d::Unit(up_axis);
    const Eigen::Vector3d front = Eigen::Vector3d::Unit((up_axis + 1) % 3);
    const crass::CameraPose bottom = crass::presetPose(crass::CameraPreset::Bottom, box, up_axis, 30.0);
    const Eigen::Vector3d look = (bottom.focal_point - bottom.position).normalized();
    CHECK(look.dot(up) == Approx(1.0)); // from below, looking along +up
    CHECK(bottom.position.dot(up) < box.min().dot(up));
    CHECK(bottom.view_up.dot(front) == Approx(1.0));
    // The screen's right (look x view up, as VTK has it) is the front view's right.
    const crass::CameraPose front_view = crass::presetPose(crass::CameraPreset::Front, box, up_axis, 30.0);
    const Eigen::Vector3d front_look = (front_view.focal_point - front_view.position).normalized();
    CHECK(look.cross(bottom.view_up).dot(front_look.cross(front_view.view_up)) == Approx(1.0));
    // Top and bottom look in opposite directions at the same point.
    const crass::CameraPose top = crass::presetPose(crass::CameraPreset::Top, box, up_axis, 30.0);
    CHECK((top.focal_point - bottom.focal_point).norm() < 1e-12);
    CHECK((top.focal_point - top.position).normalized().dot(look) == Approx(-1.0));
  }
}

TEST_CASE("the cavity view frames the cavity from outside", "[camera]")
{
  const Eigen::Vector3d centre(10, 0, 0), normal(1, 0, 0);
  const crass::CameraPose p = crass::cavityPose(centre, normal, 2.0, 1, 30.0);
  CHECK((p.focal_point - centre).norm() < 1e-12);
  const Eigen::Vector3d view = p.position - centre;
  CHECK(view.normalized().dot(normal) == Approx(1.0));
  // The cavity's diameter spans 40 % of the view height.
  const double half_height = view.norm() * std::tan(15.0 * EIGEN_PI / 180.0);
  CHECK(2.0 * 2.0 / (2.0 * half_height) == Approx(0.4));
  CHECK(p.view_up.dot(normal) == Approx(0.0).margin(1e-12));
  // Looking along the up axis still gives a valid up direction.
  const crass::CameraPose q = crass::cavityPose(centre, Eigen::Vector3d::UnitY(), 2.0, 1, 30.0);
  CHECK(q.view_up.norm() == Approx(1.0));
  CHECK(q.view_up.dot(Eigen::Vector3d::UnitY()) == Approx(0.0).margin(1e-12));
  // A missing normal falls back to the front axis.
  const crass::CameraPose r = crass::cavityPose(centre, Eigen::Vector3d::Zero(), 2.0, 1, 30.0);
  CHECK((r.position - centre).normalized().dot(Eigen::Vector3d::UnitZ()) == Approx(1.0));
}
