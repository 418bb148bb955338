#include "plan/path_follower.hpp"

#include <algorithm>
#include <cmath>

namespace cp {

FollowResult followPath(const std::vector<Eigen::Vector2d>& path, size_t& waypoint, const Pose2& est,
                        double finalHeading, const RobotConfig& rc, double arriveDistance) {
  FollowResult out;
  const Eigen::Vector2d p(est.x, est.y);
  if (path.empty() || waypoint >= path.size()) {
    out.atPosition = true;
  } else {
    while (waypoint + 1 < path.size() && (path[waypoint] - p).norm() < 0.08) ++waypoint;
    const Eigen::Vector2d d = path[waypoint] - p;
    const bool last = waypoint + 1 == path.size();
    out.atPosition = last && d.norm() < arriveDistance;
    if (!out.atPosition) {
      const double e = wrapAngle(std::atan2(d.y(), d.x()) - est.theta);
      out.command.turn = std::clamp(2.0 * e, -rc.maxTurn, rc.maxTurn);
      // Walk only when roughly aligned; slow down over the last 25 cm.
      if (std::abs(e) < 0.5) out.command.forward = rc.maxForward * std::clamp(d.norm() / 0.25, 0.25, 1.0) * std::cos(e);
      return out;
    }
  }
  out.headingError = wrapAngle(finalHeading - est.theta);
  out.command.turn = std::clamp(2.0 * out.headingError, -rc.maxTurn, rc.maxTurn);
  if (std::abs(out.command.turn) < 0.15 && std::abs(out.headingError) > 0.01)
    out.command.turn = std::copysign(0.15, out.headingError);  // overcome the last few degrees
  return out;
}

}  // namespace cp
