// Modes of a particle cloud (global localization from an unknown start): on a field
// whose lines and walls are symmetric the cloud settles into several clusters, one
// per pose the geometry cannot tell apart. The planner picks one and keeps the
// others as hypotheses until a color asymmetry settles them.
#pragma once

#include <vector>

#include "chromaplan/localization/localization.hpp"

namespace cp {

struct PoseMode {
  Pose2 pose;          // weighted mean of the mode's particles (circular mean for theta)
  double weight = 0;   // share of the cloud's weight
  double sdXY = 0;     // sqrt(var x + var y), metres
  double sdTheta = 0;  // radians
};

// Greedy mean-shift clustering: from the heaviest unassigned particle, shift within
// `radius` / `angle` until stable, take every unassigned particle in that window as one
// mode, repeat. Modes in decreasing weight; at most maxModes.
std::vector<PoseMode> particleModes(const std::vector<Particle>& particles, double radius = 0.35, double angle = 0.6,
                                    int maxModes = 8);

// Rigid motion of the plane: maps a pose believed under one mode to the same
// robot under another (b = composeWorld(a->b, a)).
struct PlaneTransform {
  double c = 1, s = 0, tx = 0, ty = 0, dtheta = 0;
  Pose2 apply(const Pose2& p) const;
  Eigen::Vector2d apply(const Eigen::Vector2d& v) const;
  PlaneTransform inverse() const;
};
// The transform taking pose `from` onto pose `to`.
PlaneTransform transformBetween(const Pose2& from, const Pose2& to);

}  // namespace cp
