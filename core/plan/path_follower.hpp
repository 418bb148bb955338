// Waypoint following from the pose estimate: turn towards the next waypoint,
// walk when roughly aligned, slow down near the end, then turn to the final
// heading. Shared by the planner and the evaluation's test-pose drives.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "chromaplan/robot/robot.hpp"

namespace cp {

struct FollowResult {
  WalkCommand command;      // body velocities; head left to the caller
  bool atPosition = false;  // within arriveDistance of the last waypoint
  double headingError = 0;  // to the final heading, once at the position
};

FollowResult followPath(const std::vector<Eigen::Vector2d>& path, size_t& waypoint, const Pose2& estimate,
                        double finalHeading, const RobotConfig& robot, double arriveDistance);

}  // namespace cp
