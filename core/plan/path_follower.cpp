#include "chromaplan/plan/path_follower.hpp"

#include <algorithm>
#include <cmath>

namespace cp {

namespace {
// Within this distance of the final position the robot side-steps instead of
// turning to face the point: turning round for a few centimetres of slippage
// would otherwise make it oscillate about the target.
constexpr double kFinalApproach = 0.30;
}  // namespace

FollowResult followPath(const std::vector<Eigen::Vector2d>& path, size_t& waypoint, const Pose2& est,
                        double finalHeading, const RobotConfig& rc, double arriveDistance) {
  FollowResult out;
  const Eigen::Vector2d p(est.x, est.y);
  out.headingError = wrapAngle(finalHeading - est.theta);
  if (path.empty() || waypoint >= path.size()) {
    out.atPosition = true;
  } else {
    while (waypoint + 1 < path.size() && (path[waypoint] - p).norm() < 0.08) ++waypoint;
    const Eigen::Vector2d d = path[waypoint] - p;
    const bool last = waypoint + 1 == path.size();
    out.atPosition = last && d.norm() < arriveDistance;
    if (!out.atPosition && !(last && d.norm() < kFinalApproach)) {
      const double e = wrapAngle(std::atan2(d.y(), d.x()) - est.theta);
      out.command.turn = std::clamp(2.0 * e, -rc.maxTurn, rc.maxTurn);
      // Walk only when roughly aligned; slow down over the last stretch.
      if (std::abs(e) < 0.5) out.command.forward = rc.maxForward * std::clamp(d.norm() / 0.4, 0.3, 1.0) * std::cos(e);
      return out;
    }
    if (!out.atPosition) {
      // Final approach: step towards the point in the robot frame while turning to the final heading.
      const double c = std::cos(est.theta), s = std::sin(est.theta);
      const double fx = c * d.x() + s * d.y(), fy = -s * d.x() + c * d.y();
      out.command.forward = std::clamp(2.0 * fx, -0.6 * rc.maxForward, 0.6 * rc.maxForward);
      out.command.sideways = std::clamp(2.0 * fy, -rc.maxSideways, rc.maxSideways);
    }
  }
  out.command.turn = std::clamp(2.0 * out.headingError, -rc.maxTurn, rc.maxTurn);
  if (std::abs(out.command.turn) < 0.15 && std::abs(out.headingError) > 0.01)
    out.command.turn = std::copysign(0.15, out.headingError);  // overcome the last few degrees
  return out;
}

}  // namespace cp
