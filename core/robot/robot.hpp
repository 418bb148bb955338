// Legged-robot motion model: velocity-limited walking, slippage (noise that
// grows with motion plus rare slip events) and odometry, which reports the
// commanded motion as the robot believes it happened. Head pan/tilt joints with
// rate limits. All randomness comes from the caller's seeded generator.
#pragma once

#include <random>

#include "chromaplan/robot/camera.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/collision.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

struct RobotConfig {
  double maxForward = 0.30;   // m/s
  double maxSideways = 0.15;  // m/s
  double maxTurn = 1.2;       // rad/s
  double maxPanRate = 3.0;    // rad/s
  double maxTiltRate = 3.0;
  double panLimit = 1.53;  // ERS-7 head pan about +-88 deg
  double tiltMin = -1.2, tiltMax = 0.5;
  // Slippage: per-step noise standard deviation proportional to the motion.
  double slipTranslation = 0.08;  // metres of error per metre walked (1 sd)
  double slipRotation = 0.10;     // radians of error per radian turned (1 sd)
  double slipRotPerMetre = 0.05;  // heading drift per metre walked
  // Occasional slip events: the body jerks by a random displacement.
  double slipEventRate = 0.02;         // events per second of walking
  double slipEventTranslation = 0.10;  // metres (1 sd)
  double slipEventRotation = 0.25;     // radians (1 sd)
  // Gait jitter of the camera while walking (used by the simulator).
  double gaitJitterPitch = 0.015;  // radians (1 sd)
  double gaitJitterRoll = 0.02;
  double gaitFrequency = 2.0;  // steps per second
  HeadGeometry head;
  CameraIntrinsics camera;
  BodyShape body;  // footprint for collisions with the solid world
};

// A walk command in the robot frame plus a head target.
struct WalkCommand {
  double forward = 0, sideways = 0, turn = 0;  // m/s, m/s, rad/s (clamped to limits)
  HeadAngles headTarget;
};

struct OdometryDelta {
  double dx = 0, dy = 0, dtheta = 0;  // in the robot frame at the start of the step
};

class RobotModel {
 public:
  RobotModel(const RobotConfig& cfg, const Pose2& start) : cfg_(cfg), truePose_(start), odomPose_(start) {}

  // Advances by dt seconds. Returns the odometry increment the robot reports.
  OdometryDelta step(const WalkCommand& cmd, double dt, std::mt19937_64& rng);

  const Pose2& truePose() const { return truePose_; }
  const Pose2& odometryPose() const { return odomPose_; }  // dead-reckoned pose
  const HeadAngles& head() const { return head_; }
  const RobotConfig& config() const { return cfg_; }
  bool walking() const { return walking_; }
  double gaitPhase() const { return gaitPhase_; }
  // Last body velocities actually executed (robot frame), used for motion blur.
  const WalkCommand& lastVelocity() const { return lastVel_; }
  int slipEvents() const { return slipEvents_; }
  // Contact with the solid world (needs setCollider): blocked during the last step,
  // the number of times a contact began, and the steps spent blocked.
  bool blocked() const { return blocked_; }
  int blockedEvents() const { return blockedEvents_; }
  int blockedSteps() const { return blockedSteps_; }

  // The true pose moves only where `collider` (not owned; nullptr = nothing is solid) lets it.
  void setCollider(const BodyCollider* collider) { collider_ = collider; }
  void setTruePose(const Pose2& p) { truePose_ = p; }

 private:
  RobotConfig cfg_;
  Pose2 truePose_, odomPose_;
  HeadAngles head_;
  WalkCommand lastVel_;
  bool walking_ = false;
  double gaitPhase_ = 0;
  int slipEvents_ = 0;
  const BodyCollider* collider_ = nullptr;
  bool blocked_ = false;
  int blockedEvents_ = 0, blockedSteps_ = 0;
};

// Composes a robot-frame increment onto a pose.
Pose2 compose(const Pose2& p, const OdometryDelta& d);

}  // namespace cp
