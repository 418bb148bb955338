#include "chromaplan/robot/robot.hpp"

#include <algorithm>
#include <cmath>

#include "chromaplan/util/math.hpp"

namespace cp {

Pose2 compose(const Pose2& p, const OdometryDelta& d) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return Pose2{p.x + c * d.dx - s * d.dy, p.y + s * d.dx + c * d.dy, wrapAngle(p.theta + d.dtheta)};
}

namespace {
double approach(double cur, double target, double maxStep) {
  return cur + std::clamp(target - cur, -maxStep, maxStep);
}
}  // namespace

OdometryDelta RobotModel::step(const WalkCommand& cmd, double dt, std::mt19937_64& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);

  WalkCommand v;
  v.forward = std::clamp(cmd.forward, -cfg_.maxForward, cfg_.maxForward);
  v.sideways = std::clamp(cmd.sideways, -cfg_.maxSideways, cfg_.maxSideways);
  v.turn = std::clamp(cmd.turn, -cfg_.maxTurn, cfg_.maxTurn);
  lastVel_ = v;

  // Head joints move at bounded rates towards their targets within joint limits.
  const double panT = std::clamp(cmd.headTarget.pan, -cfg_.panLimit, cfg_.panLimit);
  const double tiltT = std::clamp(cmd.headTarget.tilt, cfg_.tiltMin, cfg_.tiltMax);
  head_.pan = approach(head_.pan, panT, cfg_.maxPanRate * dt);
  head_.tilt = approach(head_.tilt, tiltT, cfg_.maxTiltRate * dt);

  OdometryDelta odo{v.forward * dt, v.sideways * dt, v.turn * dt};
  walking_ = std::abs(v.forward) + std::abs(v.sideways) > 1e-6 || std::abs(v.turn) > 1e-6;
  if (walking_) gaitPhase_ = std::fmod(gaitPhase_ + cfg_.gaitFrequency * dt, 1.0);

  // The true motion is the odometry corrupted by slippage that grows with motion.
  OdometryDelta real = odo;
  const double trans = std::hypot(odo.dx, odo.dy);
  const double rot = std::abs(odo.dtheta);
  // Noise is drawn every step (even when standing) so the random stream does not
  // depend on the command history's shape, only on its length.
  const double e1 = n01(rng), e2 = n01(rng), e3 = n01(rng), ev = u01(rng);
  const double s1 = n01(rng), s2 = n01(rng), s3 = n01(rng);
  real.dx += e1 * cfg_.slipTranslation * trans;
  real.dy += e2 * cfg_.slipTranslation * trans;
  real.dtheta += e3 * (cfg_.slipRotation * rot + cfg_.slipRotPerMetre * trans);
  if (walking_ && ev < cfg_.slipEventRate * dt) {
    real.dx += s1 * cfg_.slipEventTranslation;
    real.dy += s2 * cfg_.slipEventTranslation;
    real.dtheta += s3 * cfg_.slipEventRotation;
    ++slipEvents_;
  }
  const Pose2 free = compose(truePose_, real);
  if (collider_) {
    // The legs report the commanded motion whatever the body did: odometry is not cut short.
    const BodyCollider::Move m = collider_->move(truePose_, free);
    if (m.blocked && !blocked_) ++blockedEvents_;
    blocked_ = m.blocked;
    blockedSteps_ += m.blocked;
    truePose_ = m.pose;
  } else {
    truePose_ = free;
  }
  odomPose_ = compose(odomPose_, odo);
  return odo;
}

}  // namespace cp
