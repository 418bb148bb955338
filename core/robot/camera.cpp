#include "chromaplan/robot/camera.hpp"

#include <cmath>

namespace cp {

double CameraIntrinsics::fx() const {
  return (width / 2.0) / std::tan(hfov / 2);
}
double CameraIntrinsics::fy() const {
  return (height / 2.0) / std::tan(vfov / 2);
}

namespace {
// Camera axes for a heading `yaw` and elevation `pitch` (positive up), plus roll
// about the optical axis.
Eigen::Matrix3d cameraAxes(double yaw, double pitch, double roll) {
  const Eigen::Vector3d fwd(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  const Eigen::Vector3d left(-std::sin(yaw), std::cos(yaw), 0);
  Eigen::Vector3d right = -left;
  Eigen::Vector3d down = fwd.cross(right);  // right-handed: right x down = fwd
  if (roll != 0) {
    const double c = std::cos(roll), s = std::sin(roll);
    Eigen::Vector3d r2 = c * right + s * down;
    Eigen::Vector3d d2 = -s * right + c * down;
    right = r2;
    down = d2;
  }
  Eigen::Matrix3d R;
  R.col(0) = right;
  R.col(1) = down;
  R.col(2) = fwd;
  return R;
}
}  // namespace

CameraPose CameraPose::fromRobot(const Pose2& robot, const HeadAngles& head, const HeadGeometry& geo) {
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  const Eigen::Vector3d neck(robot.x + c * geo.neckForward, robot.y + s * geo.neckForward, geo.neckHeight);
  const double yaw = robot.theta + head.pan;
  CameraPose p;
  p.R = cameraAxes(yaw, head.tilt, 0);
  p.t = neck + p.R.col(2) * geo.cameraForward;
  return p;
}

CameraPose CameraPose::fromEuler(const Eigen::Vector3d& position, double yaw, double pitch, double roll) {
  CameraPose p;
  p.R = cameraAxes(yaw, pitch, roll);
  p.t = position;
  return p;
}

Eigen::Vector3d Camera::toCamera(const Eigen::Vector3d& world) const {
  return pose_.R.transpose() * (world - pose_.t);
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& world, double near) const {
  const Eigen::Vector3d pc = toCamera(world);
  if (pc.z() <= near) return std::nullopt;
  return Eigen::Vector2d(k_.cx() + k_.fx() * pc.x() / pc.z(), k_.cy() + k_.fy() * pc.y() / pc.z());
}

Eigen::Vector3d Camera::ray(double u, double v) const {
  const Eigen::Vector3d dc((u - k_.cx()) / k_.fx(), (v - k_.cy()) / k_.fy(), 1.0);
  return (pose_.R * dc).normalized();
}

}  // namespace cp
