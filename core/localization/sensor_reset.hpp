// Sensor resetting (Lenser & Veloso 2000): robot poses implied by the current
// observations of known landmarks, drawn with their measurement noise. A lost
// filter re-draws part of its particles from these instead of from its own
// (wrong) belief. The head scans, so two landmarks are rarely in one image: the
// sightings of the last second are kept in the robot frame and moved with the
// odometry, and a pair of distinct landmarks fixes position and heading at once;
// a single landmark gives a ring of poses around it.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "chromaplan/perception/observation.hpp"
#include "chromaplan/robot/robot.hpp"

namespace cp {

struct LandmarkSighting {
  Eigen::Vector2d point;                        // the landmark in the current robot frame (m)
  Eigen::Vector2d ray;                          // unit direction it was seen along, in the current robot frame
  double sigmaAlong = 0.2, sigmaAcross = 0.05;  // m, along and across the ray
  std::vector<int> objects;                     // the object, or the candidates of an ambiguous one
  int age = 0;                                  // images since it was seen
  double moved = 0, turned = 0;                 // odometry since it was seen (m, rad)
};

class SightingMemory {
 public:
  // Sightings expire after this many images, or once the odometry since then may have drifted.
  static constexpr int kMaxAge = 15;
  static constexpr double kMaxMoved = 1.0, kMaxTurned = 1.2;

  // Ages the kept sightings and adds the usable landmarks of one image (a new sighting
  // of an object replaces the older one), except those `ignore` marks (by landmark index).
  void add(const Observations& obs, const std::vector<bool>& ignore = {});
  // Re-expresses every sighting in the robot frame after the motion `odo`.
  void move(const OdometryDelta& odo);
  const std::vector<LandmarkSighting>& sightings() const { return sightings_; }
  // Distinct objects (or candidate sets) among the sightings.
  int distinct() const;

 private:
  std::vector<LandmarkSighting> sightings_;
};

struct SensorResetBounds {
  double halfX = 2.5, halfY = 1.8;  // poses are kept this far inside the carpet's centre
  double margin = 0.1;
};

// Up to `n` poses drawn from the sightings. Pairs of distinct landmarks whose
// observed separation matches the world's come first (round robin over the
// consistent pairs and candidate associations); without a pair, rings around each
// sighted landmark with uniform viewing angle. Empty without sightings.
// `pairsOnly` leaves the rings out. Deterministic for the generator's state.
std::vector<Pose2> drawSensorPoses(const std::vector<LandmarkSighting>& sightings,
                                   const std::vector<Eigen::Vector2d>& landmarkPoints, int n,
                                   const SensorResetBounds& bounds, std::mt19937_64& rng, bool pairsOnly = false);

}  // namespace cp
