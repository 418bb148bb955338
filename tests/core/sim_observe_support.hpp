// Test support: what the robot sees after a step of cp::RobotModel, as localization
// tests compute it from ground truth: the frame rendered at the true camera pose with
// the step's motion blur and gait jitter, its ground-truth labels through recognition.
#pragma once

#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/robot/robot.hpp"
#include "chromaplan/sim/camera_simulator.hpp"

namespace cp::test {

// `prevHead`: the head angles before the step (for the pan rate); dt the step's length.
inline Observations observeAfterStep(const World& w, const CameraSimulator& sim, const RobotModel& robot,
                                     const HeadAngles& prevHead, double dt, uint64_t renderSeed,
                                     const std::vector<bool>& known) {
  const RobotConfig& rc = robot.config();
  const Camera cam(rc.camera, CameraPose::fromRobot(robot.truePose(), robot.head(), rc.head));
  CameraMotion m;
  m.forward = robot.lastVelocity().forward;
  m.turn = robot.lastVelocity().turn;
  m.headPanRate = (robot.head().pan - prevHead.pan) / dt;
  m.gaitPhase = robot.gaitPhase();
  m.walking = robot.walking();
  cv::Mat ycc, labels;
  sim.render(cam, m, renderSeed, ycc, &labels);
  const Camera rel(rc.camera, CameraPose::fromRobot(Pose2{}, robot.head(), rc.head));
  return recognizeObjects(w, known, labels, rel);
}

}  // namespace cp::test
