// Pinhole camera of the ERS-7 head: 208x160 pixels, 56.9 x 45.2 degree field of
// view, 30 Hz. The camera sits on a neck with pan and tilt joints.
// Camera frame (OpenCV convention): x right, y down, z forward along the optical axis.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "chromaplan/world/world.hpp"

namespace cp {

struct CameraIntrinsics {
  int width = 208, height = 160;
  double hfov = 56.9 * 3.14159265358979323846 / 180;
  double vfov = 45.2 * 3.14159265358979323846 / 180;
  double fps = 30;

  double fx() const;
  double fy() const;
  double cx() const { return width / 2.0; }
  double cy() const { return height / 2.0; }
};

// Where the camera sits on the robot. Defaults follow the ERS-7 standing posture.
struct HeadGeometry {
  double neckHeight = 0.20;     // pan/tilt joint above the ground (metres)
  double neckForward = 0.06;    // joint ahead of the body centre
  double cameraForward = 0.08;  // lens ahead of the tilt joint
};

struct HeadAngles {
  double pan = 0;   // radians, positive turns left
  double tilt = 0;  // radians, positive looks up
};

// Rigid transform world <- camera for a robot pose and head angles.
struct CameraPose {
  Eigen::Matrix3d R;  // columns: camera x, y, z axes in world coordinates
  Eigen::Vector3d t;  // camera centre in world coordinates
  static CameraPose fromRobot(const Pose2& robot, const HeadAngles& head, const HeadGeometry& geo);
  // A free camera (static-camera mode): position, yaw (about z), pitch (positive up), roll.
  static CameraPose fromEuler(const Eigen::Vector3d& position, double yaw, double pitch, double roll);
};

class Camera {
 public:
  Camera() = default;
  Camera(const CameraIntrinsics& k, const CameraPose& pose) : k_(k), pose_(pose) {}

  const CameraIntrinsics& intrinsics() const { return k_; }
  const CameraPose& pose() const { return pose_; }

  // Pixel coordinates (continuous; pixel (i,j) covers [i,i+1)x[j,j+1)) of a world point,
  // or nullopt if it is behind the camera (z <= near).
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world, double near = 0.01) const;
  Eigen::Vector3d toCamera(const Eigen::Vector3d& world) const;
  // Unit ray direction in world coordinates through continuous pixel coordinates (u, v).
  Eigen::Vector3d ray(double u, double v) const;

 private:
  CameraIntrinsics k_;
  CameraPose pose_;
};

}  // namespace cp
