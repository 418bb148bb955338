// The paper's heuristic constraints on world configurations:
//  1. no two landmark objects closer than 600 mm (footprint to footprint);
//  2. no two objects of the same dimensions within 90 degrees of each other, as
//     seen from the robot position from which either would be learnt, when each
//     consists of only one (still unknown) color.
// See docs/world-format.md for which robot positions rule 2 is evaluated from.
#pragma once

#include <string>
#include <vector>

#include "chromaplan/world/collision.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

struct ConstraintViolation {
  enum class Rule { MinDistance, SameDimensionAngle, Placement } rule;
  int objectA = -1, objectB = -1;
  double value = 0;  // metres for MinDistance, radians for SameDimensionAngle
  double limit = 0;
  std::string message;  // human readable, names both object ids
};

struct ConstraintOptions {
  double minDistance = 0.6;                                // metres
  double minSeparationAngle = 3.14159265358979323846 / 2;  // radians
  double sameDimensionTolerance = 0.02;                    // metres: sizes equal within this
  double viewDistance = 0.0;                               // 0 = use the canonical viewing distance (see .cpp)
  // Placement: the robot's body at the start pose must touch nothing solid (the ERS-7's
  // footprint by default, RobotConfig::body's default). A body that starts inside a goal
  // panel walks through it: the collider lets an overlapping body get clear.
  BodyShape startBody;
};

// Near-linear: rule 1 pairs come from a uniform grid of footprint boxes, rule 2 pairs from
// landmarks sorted by their dimensions. Violations in order: rule 1, rule 2, placement, each
// by (objectA, objectB).
std::vector<ConstraintViolation> checkConstraints(const World& w, const ConstraintOptions& opt = {});
// The same check over every pair of landmarks (quadratic): the oracle for tests and the
// baseline of tests/bench/bench_constraints.cpp. Gives exactly checkConstraints' result.
std::vector<ConstraintViolation> checkConstraintsPairwise(const World& w, const ConstraintOptions& opt = {});

// The canonical pose from which an object is learnt: facing its front, at a
// distance where its largest single-color region spans about a third of the
// image width. Used by rule 2 and as the planner's first guess.
Pose2 canonicalViewPose(const World& w, int objectIndex, double hfovRadians = 0.993);

}  // namespace cp
