// The simulator in closed loop: a World, a RobotModel walking in it and a
// CameraSimulator looking through the robot's head camera. Commands given via
// command() apply to the following frames. Fully deterministic for a seed:
// the robot's noise comes from std::mt19937_64(seed) and each frame's render
// noise from frameSeed(seed, frame index).
//
// Frame 0 shows the start pose (zero odometry, timestamp 0); every further
// next() first advances the robot by 1/fps seconds under the current command,
// so frame i has timestamp i/fps.
#pragma once

#include <optional>

#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "chromaplan/robot/robot.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/stream/frame.hpp"
#include "chromaplan/world/illumination_schedule.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

struct SimSourceConfig {
  RobotConfig robot;  // robot.camera gives the intrinsics (fps = frame rate)
  SimulatorConfig simulator;
  std::string illumination;  // preset name; empty = the world's first (default)
  // Changes of light by frame timestamp (world-format.md, "illumination_schedule"), from
  // `illumination` on. nullopt: the world's schedule; an empty list: the light never changes.
  std::optional<std::vector<IlluminationChange>> illuminationSchedule;
  uint64_t seed = 1;
  bool renderLabels = true;  // fill Frame::labels
  // Walls, goals, beacons and other standing objects stop the robot's body
  // (core/robot/collision.hpp). Off only to compare with the old, ghostly robot.
  bool solidWorld = true;
  // A camera that never moves (simulate --static): every frame is rendered from
  // this pose without motion blur or gait jitter, the robot stays where it
  // started and walking commands are ignored. Each frame still has its own noise.
  std::optional<CameraPose> fixedCamera;
};

// Per-frame render seed: a 64-bit mix of (seed, frame index).
uint64_t simFrameSeed(uint64_t seed, uint64_t frameIndex);

class SimSource : public FrameSource {
 public:
  // Throws InputError if the illumination name is unknown or the schedule is not valid
  // for the world (checkIlluminationSchedule).
  SimSource(const World& world, const SimSourceConfig& cfg = {});

  bool next(Frame& out) override;  // never ends
  bool acceptsCommands() const override { return true; }
  void command(const WalkCommand& cmd) override { cmd_ = cmd; }
  CameraIntrinsics intrinsics() const override { return cfg_.robot.camera; }
  std::string describe() const override;

  const RobotModel& robot() const { return robot_; }
  const World& world() const { return world_; }
  const CameraSimulator& simulator() const { return *sim_; }
  const SimSourceConfig& config() const { return cfg_; }
  // The light before the first change (the `illumination` preset).
  const std::string& illuminationName() const { return illumination_; }
  // The schedule in effect (the config's override or the world's).
  const std::vector<IlluminationChange>& illuminationSchedule() const { return schedule_; }
  // The light of the last rendered frame, e.g. "lab" or "lab -> dim 40%".
  std::string currentLight() const { return describeLight(blend_); }
  const WalkCommand& currentCommand() const { return cmd_; }
  uint64_t framesProduced() const { return index_; }
  // Whether next() renders the image (and labels). Off: the frame has odometry,
  // head angles and true pose but an empty image. The noise of a rendered frame
  // depends only on (seed, frame index), so skipping frames changes nothing else.
  void setRenderImage(bool on) { renderImage_ = on; }
  // Tests: moves the body to `p` without telling anyone (a kidnapped robot); odometry goes on.
  void kidnap(const Pose2& p) { robot_.setTruePose(p); }

 private:
  World world_;
  SimSourceConfig cfg_;
  std::string illumination_;
  std::vector<IlluminationChange> schedule_;
  // Into world_.illuminations (a vector's buffer survives moving the source).
  const Illumination* base_ = nullptr;
  LightBlend blend_;                        // what sim_ renders with
  std::unique_ptr<BodyCollider> collider_;  // before robot_ uses it; heap so moves keep the address
  RobotModel robot_;
  std::unique_ptr<CameraSimulator> sim_;
  std::mt19937_64 rng_;
  WalkCommand cmd_;
  uint64_t index_ = 0;
  bool renderImage_ = true;
  cv::Mat spareImage_, spareLabels_;  // buffers of an earlier frame, reused by the next render
};

}  // namespace cp
