// RequiredMotion: a collision-free path over the carpet from the current pose
// to a target position. A* on a 5 cm occupancy grid whose obstacles are the
// landmark footprints inflated by the robot's radius, then shortcut smoothing.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "chromaplan/world/world.hpp"

namespace cp {

struct PathPlannerOptions {
  double cell = 0.05;         // grid resolution (m)
  double robotRadius = 0.22;  // clearance kept from landmark footprints and walls
};

class PathPlanner {
 public:
  explicit PathPlanner(const World& world, const PathPlannerOptions& opt = {});

  // Waypoints from `from` to `to` (both included). Empty if no path exists.
  // A start inside an inflated obstacle is allowed to leave it.
  std::vector<Eigen::Vector2d> plan(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  bool free(const Eigen::Vector2d& p) const;
  // Nearest free cell centre (for targets that landed in an obstacle).
  Eigen::Vector2d nearestFree(const Eigen::Vector2d& p) const;
  double pathLength(const std::vector<Eigen::Vector2d>& path) const;
  bool segmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

 private:
  int ix(double x) const;
  int iy(double y) const;
  bool occupied(int i, int j) const { return i < 0 || j < 0 || i >= nx_ || j >= ny_ || grid_[j * nx_ + i]; }
  Eigen::Vector2d centre(int i, int j) const;

  PathPlannerOptions opt_;
  double x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<uint8_t> grid_;
};

}  // namespace cp
