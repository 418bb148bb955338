// RequiredMotion: a collision-free path over the carpet from the current pose
// to a target position. A* on a 5 cm grid over a clearance field (distance to the
// nearest solid thing: the carpet's edge and everything the body collides with,
// as in core/robot/collision, plus raised flat regions such as table tops), then
// shortcut smoothing. A cell is free for a clearance c when the field there is at
// least c; the planner asks for the robot radius plus a few sigma of its pose
// uncertainty, and falls back to the radius alone when that closes every path.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "chromaplan/world/world.hpp"

namespace cp {

struct PathPlannerOptions {
  double cell = 0.05;         // grid resolution (m)
  double robotRadius = 0.22;  // clearance kept from solid things and walls (body half-diagonal 0.18 + margin)
};

class PathPlanner {
 public:
  explicit PathPlanner(const World& world, const PathPlannerOptions& opt = {});

  // Waypoints from `from` to `to` (both included). Empty if no path exists.
  // A start inside an inflated obstacle is allowed to leave it. `clearance` < 0: robotRadius.
  std::vector<Eigen::Vector2d> plan(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                    double clearance = -1) const;
  bool free(const Eigen::Vector2d& p, double clearance = -1) const;
  // Distance (m) from p to the nearest solid thing or the carpet's edge (0 outside the grid).
  double clearanceAt(const Eigen::Vector2d& p) const;
  // Nearest free cell centre (for targets that landed in an obstacle).
  Eigen::Vector2d nearestFree(const Eigen::Vector2d& p, double clearance = -1) const;
  double pathLength(const std::vector<Eigen::Vector2d>& path) const;
  bool segmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clearance = -1) const;
  // Whether a path at robotRadius joins the free cells nearest to a and to b.
  bool connected(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  double robotRadius() const { return opt_.robotRadius; }

 private:
  int ix(double x) const;
  int iy(double y) const;
  double c(double clearance) const { return clearance < 0 ? opt_.robotRadius : clearance; }
  bool occupied(int i, int j, double clearance) const {
    return i < 0 || j < 0 || i >= nx_ || j >= ny_ || dist_[j * nx_ + i] < clearance;
  }
  Eigen::Vector2d centre(int i, int j) const;
  int component(const Eigen::Vector2d& p) const;

  PathPlannerOptions opt_;
  double x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<float> dist_;  // clearance field per cell
  std::vector<int> comp_;    // connected component of the free cells at robotRadius (-1: occupied)
};

}  // namespace cp
