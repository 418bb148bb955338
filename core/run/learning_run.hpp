// One complete autonomous learning run: the planner drives the simulator in
// closed loop until every color had its turn (or the robot-time budget runs
// out), optionally recording a replayable run log with the planner's state per
// frame. Also replays a recorded log through a fresh planner.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "chromaplan/plan/planner.hpp"
#include "chromaplan/stream/frame.hpp"
#include "chromaplan/stream/sim_source.hpp"

namespace cp {

struct LearnRunOptions {
  SimSourceConfig sim;
  PlannerOptions planner;
  double maxRobotTime = 420;                     // seconds: a run never takes longer
  std::string logPath;                           // empty: no log
  const std::atomic<bool>* interrupt = nullptr;  // set by a signal handler to stop early
  // Called after every planner step (GUI, progress output).
  std::function<void(const Frame&, const Planner&)> onFrame;
};

struct TrajectoryPoint {
  double t = 0;
  Pose2 truth, estimate, odometry;
  std::string phase;
  std::string color;
};

struct PlanEvent {
  double t = 0;
  std::string phase, color, target, event;
  Pose2 targetPose;
};

struct LearnRunResult {
  bool success = false;  // every color learnt and valid
  bool interrupted = false;
  double robotTime = 0;  // seconds of simulated robot time
  double wallSeconds = 0;
  int frames = 0, images = 0;
  int slipEvents = 0;
  int recoveries = 0;
  std::vector<ColorProgress> colors;
  std::vector<TrajectoryPoint> trajectory;
  std::vector<PlanEvent> plan;
  color::ColorModelSet models;
  color::ColorMap map;
  Pose2 finalTruth, finalEstimate;
};

LearnRunResult runLearning(const World& world, const LearnRunOptions& opt);

// Replays a recorded run log through a fresh planner with the same options and
// seed. The planner is a function of its input frames, so the color map equals
// the one the live run produced.
LearnRunResult replayLearning(const World& world, const std::string& logPath, const PlannerOptions& opt, uint64_t seed);

}  // namespace cp
