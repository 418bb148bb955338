// Refining a static camera's pose from its images, as SSL-Vision's camera
// calibration does: the world model's edges (carpet border, field lines,
// walls, landmark outlines), projected at a candidate pose, should lie on the
// image's edges. Geometry only: the image contributes where its brightness
// changes, never what its colors are.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "chromaplan/robot/camera.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

// The pose a user gives for a fixed camera: lens position in the field frame
// (metres, z up), heading about z from +x, elevation (positive up) and roll
// about the optical axis (positive: the camera's right side down), radians.
struct StaticCameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0, pitch = 0, roll = 0;
  CameraPose cameraPose() const { return CameraPose::fromEuler(position, yaw, pitch, roll); }
};

struct PoseRefinementOptions {
  double maxShift = 0.30;            // m from the given position, per axis
  double maxAngle = 10 * kDegToRad;  // rad from the given angles
  double truncate = 8;               // px: edge distances are capped here (robust to clutter)
  double acceptResidual = 1.5;       // px: mean capped distance above which nothing matched
  int minModelEdgePixels = 60;       // fewer projected edge pixels: the view shows too little model
};

struct PoseRefinement {
  StaticCameraPose pose;       // the refined pose (the given one if nothing matched)
  double initialResidual = 0;  // px, at the given pose
  double residual = 0;         // px, at the refined pose
  int modelEdgePixels = 0;     // projected model edge pixels at the refined pose
  int evaluations = 0;
  bool matched = false;
  std::string reason;  // why not matched
};

// Edge image of a static camera's frames (CV_8UC3 YCbCr): the frames' mean Y,
// smoothed, through Canny. Averaging removes the sensor noise a static camera
// sees afresh in every frame.
cv::Mat staticEdges(const std::vector<cv::Mat>& ycbcrFrames);

// Mean capped distance (px) from the model's projected edges at `pose` to the
// nearest image edge; `edgeDistance` is cv::distanceTransform of the non-edges.
double edgeResidual(const World& world, const CameraIntrinsics& k, const StaticCameraPose& pose,
                    const cv::Mat& edgeDistance, const PoseRefinementOptions& opt, int* modelEdgePixels = nullptr);

// Coordinate descent over the six pose numbers from `given`, with steps
// halving from 8 cm / 3 degrees to 5 mm / 0.2 degrees, then a Nelder-Mead
// simplex from there, all within the options' box. Deterministic (no random
// starts).
PoseRefinement refineStaticPose(const World& world, const CameraIntrinsics& k, const StaticCameraPose& given,
                                const std::vector<cv::Mat>& ycbcrFrames, const PoseRefinementOptions& opt = {});

}  // namespace cp
