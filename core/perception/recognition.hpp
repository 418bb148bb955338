// Object recognition on a label image: goals (one-color regions), two-band
// beacons and white field lines / wall bases. Only objects whose detecting
// colors are all known are reported. Output is robot-frame bearing/distance
// (plan/observation.hpp) for Monte-Carlo localization. Rules: docs/localization.md.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/perception/observation.hpp"
#include "chromaplan/robot/camera.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

struct RecognitionOptions {
  bool detectGoals = true, detectBeacons = true, detectLines = true;
  int minGoalArea = 40;          // pixels
  int minBandArea = 6;           // pixels per beacon band
  double goalConsistency = 1.7;  // max ratio of height-based to ground-based goal distance
  double pixelSigma = 1.5;       // pixels, 1 sd of an edge position
  double bearingFloor = 0.02;    // rad, added in quadrature (gait jitter, body offset)
  double distanceFloor = 0.06;   // fraction of the distance added in quadrature
  // A beacon's white pole is not used by the detector; set to require white known anyway.
  bool requireAllObjectColors = false;
  // Lines.
  int lineColumnStep = 4;     // sample every n-th image column
  int maxLineRunPx = 14;      // longest white run accepted as a flat line (green above and below)
  double maxLineRange = 2.0;  // m from the robot
  double pitchSigma = 0.015;  // rad, camera pitch uncertainty (gait jitter) for the line-point sigma
  int maxLinePoints = 40;
  // Carpet edge (green known, white not yet): in sampled columns, the top of the
  // topmost run of at least this many green pixels.
  bool detectCarpetEdge = true;
  int carpetEdgeMinRunPx = 3;
  int maxCarpetEdgePoints = 30;
};

// Landmark reference point on the ground (world frame) that LandmarkObservation
// bearing/distance refer to: a goal's back-panel centre (its largest region),
// a beacon's axis, otherwise the object origin.
Eigen::Vector2d landmarkPoint(const World& world, int objectIndex);

// colorKnown is indexed by palette index (World::colors). labels: CV_8UC1,
// 0 = unknown, k = palette color k-1. robotRelativeCamera: the camera with the
// robot at Pose2{0,0,0} and the current head angles.
Observations recognizeObjects(const World& world, const std::vector<bool>& colorKnown, const cv::Mat& labels,
                              const Camera& robotRelativeCamera, const RecognitionOptions& opt = {});

}  // namespace cp
