// What the vision front end reports to localization for one frame: recognised
// landmarks (goals, beacons) as bearing/distance in the robot frame, and ground
// points on white field lines / wall bases and on the carpet's edge. Produced by recognizeObjects()
// (plan/recognition.hpp), consumed by ParticleFilter::update (plan/localization.hpp).
// Robot frame: origin at the robot centre on the ground, x forward, y left, CCW+.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/world/world.hpp"

namespace cp {

struct LandmarkObservation {
  // World object index, or -1 if the colors do not identify a single object
  // (several objects share them); then `candidates` lists the possible objects
  // and localization associates with the best-predicted one.
  int objectIndex = -1;
  ObjectKind kind = ObjectKind::Other;
  double bearing = 0;    // rad, robot frame, CCW+ (0 = straight ahead)
  double elevation = 0;  // rad above the horizontal, seen from the camera (informational)
  double distance = 0;   // m, ground distance from the robot centre to the landmark point
  double sigmaBearing = 0.05, sigmaDistance = 0.2;
  cv::Rect box;      // image bounding box (union of bands for a beacon)
  double score = 0;  // 0..1 detection confidence (shape fit)
  // --- additions ---
  std::vector<int> candidates;  // objects consistent with the colors (contains objectIndex if >= 0)
  int colorIndex = -1;          // palette index: goal color / beacon top band
  int colorIndex2 = -1;         // palette index: beacon bottom band (-1 for goals)
  bool clipped = false;         // the box touches the image border
};

struct LineObservation {
  std::vector<Eigen::Vector2d> points;  // robot-frame ground points on white field lines / wall bases
  // Per-point 1-sd position error: sigmaFloor + sigmaPerMetre * r + sigmaPerMetre2 * r^2 (r = range, m).
  // The r^2 term is the camera pitch uncertainty (gait jitter): d(range) = r^2 / cameraHeight * d(pitch).
  double sigmaPerMetre = 0.02;
  double sigmaFloor = 0.02;      // addition
  double sigmaPerMetre2 = 0.08;  // addition
  double sigma(const Eigen::Vector2d& p) const {
    const double r = p.norm();
    return sigmaFloor + sigmaPerMetre * r + sigmaPerMetre2 * r * r;
  }
};

struct Observations {
  std::vector<LandmarkObservation> landmarks;
  LineObservation lines;
  // Ground points where the green carpet ends (its boundary, under the walls), seen
  // before white is known: the only geometric cue between learning green and white.
  LineObservation carpetEdge;
  bool empty() const { return landmarks.empty() && lines.points.empty() && carpetEdge.points.empty(); }
};

}  // namespace cp
