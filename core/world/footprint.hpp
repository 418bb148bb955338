// Ground footprints of world objects: what an object occupies on the floor,
// as line segments. Shared by the constraint check (distances between
// landmarks) and the robot's body collisions (what the body cannot enter).
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "chromaplan/world/world.hpp"

namespace cp {

// The base segments of an object's vertical regions; a flat region contributes
// its outline; a billboard (a cylinder band) two crossing diameters.
struct Footprint {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
};

Footprint objectFootprint(const World& w, int objectIndex);

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
double segmentSegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                              const Eigen::Vector2d& d);
// Smallest distance between any two segments (0 where they cross).
double footprintDistance(const Footprint& f, const Footprint& g);

}  // namespace cp
