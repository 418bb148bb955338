// One complete autonomous learning run: the planner drives the simulator in
// closed loop until every color had its turn (or the robot-time budget runs
// out), optionally recording a replayable run log with the planner's state per
// frame. Also replays a recorded log through a fresh planner.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/plan/planner.hpp"
#include "chromaplan/stream/frame.hpp"
#include "chromaplan/stream/run_log.hpp"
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
  // Tests: called after every frame; a pose returned moves the robot's body there before
  // the next frame without telling the planner (a kidnapped robot).
  std::function<std::optional<Pose2>(const Frame&)> kidnap;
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
  int blockedEvents = 0;      // contacts with the solid world (walls, goals, beacons)
  double blockedSeconds = 0;  // robot time spent pressed against something
  int recoveries = 0;
  int relocalizations = 0;  // times the planner stopped to re-localize (lost or blocked)
  std::vector<ColorProgress> colors;
  std::vector<TrajectoryPoint> trajectory;
  std::vector<PlanEvent> plan;
  std::vector<RelearnEpisode> relearns;   // light changes the planner detected
  std::vector<RefineUpdate> refinements;  // online color updates, accepted and refused (--color-refinement)
  std::vector<double> lightChanges;       // truth: robot times the simulator's light began to change
  color::ColorModelSet models;
  color::ColorMap map;
  Pose2 finalTruth, finalEstimate;
  // Unknown start (issue 13): the bootstrap, the first fix and the mode hypotheses.
  bool unknownStart = false;
  BootstrapState bootstrap;
};

LearnRunResult runLearning(const World& world, const LearnRunOptions& opt);

// The planner settings a run log records (its metadata's "seed" and "recovery").
// Logs without them replay with the defaults of a live run: seed 1, recovery on.
struct LoggedRunSettings {
  uint64_t seed = 1;
  bool recovery = true;
  bool unknownStart = false;  // "unknown_start": "on" (absent: off)
  // "variance_floor" (written only when the run's PlannerOptions::varianceFloor is not the
  // default, as with --chroma-floor; absent: the default).
  double varianceFloor = PlannerOptions{}.varianceFloor;
  // "background_model": "on" / "off". Absent: off, as every run was before the key existed
  // (the background model was off by default then).
  bool backgroundModel = false;
};
// Throws InputError naming `source` on an ill-formed value.
LoggedRunSettings loggedRunSettings(const RunLogMetadata& meta, const std::string& source);

struct ReplayOptions {
  PlannerOptions planner;                        // recovery is taken from the log unless overridden below
  std::optional<uint64_t> seed;                  // default: the log's seed
  std::optional<bool> recovery;                  // default: the log's recovery setting
                                                 // (the log's unknown-start setting, variance
                                                 // floor and background model are always used)
  const std::atomic<bool>* interrupt = nullptr;  // as for a live run
  // Called after every planner step, as in a live run.
  std::function<void(const Frame&, const Planner&)> onFrame;
  // Called with the last event record the log holds after the frame last passed to
  // onFrame (the recording planner's state on that frame), before the next onFrame.
  std::function<void(const std::string& json)> onLoggedEvent;
};

// Replays a recorded run log through a fresh planner with the log's seed and
// recovery setting. The planner is a function of its input frames, so the color
// map equals the one the live run produced. Colors the replay never reached get
// the same failure text as in a live run.
LearnRunResult replayLearning(const World& world, const std::string& logPath, const ReplayOptions& opt = {});

}  // namespace cp
