// RecordedRun: the real RunTimeline. Per-frame snapshots of the planner's state,
// captured through runLearning's onFrame callback (live run) or by stepping a
// fresh Planner over a run log's frames (replay, cross-checked against the log's
// JSON event records). Memory is bounded: poses, particles (subsampled), timers,
// boxes and Gaussians every frame; images (YCbCr + segmentation with the map of
// that moment + ground truth + accepted-pixel mask) only on frames that have an
// image, and only on every `imageEvery`-th of those plus the frames whose pixels
// were learnt from. A 25 s run (~750 frames) takes ~15 MB.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "chromaplan/color/color_model.hpp"
#include "chromaplan/plan/planner.hpp"
#include "chromaplan/run/learning_run.hpp"
#include "chromaplan/views/run_timeline.hpp"
#include "chromaplan/world/world.hpp"

namespace cp::views {

struct RecorderOptions {
  int imageEvery = 3;      // keep every n-th image frame (plus learning frames)
  int maxParticles = 100;  // particles kept per frame (evenly subsampled)
  int maxSamples = 2500;   // color-space samples drawn from a frame's image
};

struct RecordedFrame {
  int index = 0;
  double time = 0;
  std::optional<Pose2> truth;
  Pose2 estimate;
  std::vector<Pose2> particles;
  std::vector<PoseModeView> modes;  // the bootstrap's pose hypotheses (Bootstrap phase only)
  PlannerPhase phase = PlannerPhase::SelectColor;
  int colorIndex = -1;  // palette index
  int orderIndex = 0;
  int recoveries = 0;
  bool relearning = false;  // PlannerState::relearning (a change of light is being relearnt)
  std::string event;
  double timeInColor = 0, timeLimit = 0, rotation = 0;
  int targetRegion = -1;
  Pose2 targetPose;
  std::vector<Eigen::Vector2d> path;
  bool candidateValid = false, candidateFound = false;  // candidate computed on a search/learn frame
  cv::Rect candidateBox, expectedBox;
  std::vector<cv::Point2f> expectedPolygon;  // target region at the estimated camera
  std::vector<DetectionBox> detections;
  bool hadImage = false;
  int image = -1;                           // index into RecordedRun::images_, -1 = not kept
  int models = 0;                           // index into RecordedRun::models_
  std::vector<ColorProgressView> progress;  // per schedule color
  std::string loggedPhase;                  // from the log's event record (replay only)
};

struct RecordedImage {
  int frame = 0;
  cv::Mat ycbcr, segmentation, groundTruth, accepted;
};

class RecordedRun final : public RunTimeline {
 public:
  RecordedRun(const World& world, const RecorderOptions& opt = {});

  // Capture one frame (call from runLearning's onFrame or after Planner::step).
  void capture(const Frame& f, const Planner& p);
  // Replay only: attach the logged JSON event of the last captured frame.
  void attachLoggedEvent(const std::string& json);
  void setDescription(std::string d) { describe_ = std::move(d); }
  void finish();  // builds the lookup tables; call once after the last capture

  // RunTimeline
  std::string describe() const override { return describe_; }
  int frameCount() const override { return static_cast<int>(frames_.size()); }
  double fps() const override { return fps_; }
  double timeOf(int frame) const override;
  int frameAfterColor(const std::string& color) const override;
  int frameAtTime(double t) const override;
  int frameLearning(const std::string& color) const override;
  int nextPhaseFrame(int f) const override;
  int nextColorFrame(int f) const override;
  RunState state(int frame) const override;
  std::shared_ptr<const color::ColorModelSet> modelsAt(int frame) const override;
  const std::vector<std::vector<float>>* progressSeries() const override { return &series_; }
  const std::vector<float>* progressTimes() const override { return &seriesTimes_; }
  const std::vector<TimelineEvent>* events() const override { return &events_; }

  const World& world() const { return world_; }
  const std::vector<RecordedFrame>& frames() const { return frames_; }
  // The middle frame of those that show the bootstrap's pose modes (-1: none; a known start).
  int frameShowingModes() const;
  size_t imageCount() const { return images_.size(); }
  size_t memoryBytes() const;
  int logMismatches() const { return logMismatches_; }
  int loggedEvents() const { return loggedEvents_; }
  LearnRunResult result;  // filled by the builders below (final models, map, progress)

 private:
  World world_;
  RecorderOptions opt_;
  std::vector<PlacedRegion> regions_;
  std::vector<int> schedule_;  // palette index per schedule position
  std::vector<int> paletteToSchedule_;
  std::vector<RecordedFrame> frames_;
  std::vector<RecordedImage> images_;
  std::vector<std::shared_ptr<const color::ColorModelSet>> models_;
  std::vector<std::vector<float>> series_;
  std::vector<float> seriesTimes_;
  std::vector<TimelineEvent> events_;  // timelineEvents() of frames_, built by finish()
  std::string describe_ = "recorded run";
  double fps_ = 30;
  int imageFrames_ = 0;
  int logMismatches_ = 0, loggedEvents_ = 0;
  bool diverged_ = false;
};

struct LiveRunRequest {
  uint64_t seed = 1;
  std::string illumination;  // empty = the world's first
  bool recovery = true;
  bool unknownStart = false;  // learn --unknown-start: the planner is not told the start pose
  double maxRobotTime = 420;
  std::string logPath;  // optional: also record a run log
};

// Progress reports: fraction in [0,1] (colors done / schedule size) and a short text.
using RunProgressFn = std::function<void(float, const std::string&)>;

// Runs the planner in closed loop with the simulator and records every frame.
std::unique_ptr<RecordedRun> recordLearningRun(const World& world, const LiveRunRequest& req,
                                               const RunProgressFn& progress = {},
                                               const std::atomic<bool>* cancel = nullptr);
// Replays a run log through a fresh planner (seed and recovery from the log's metadata).
std::unique_ptr<RecordedRun> recordReplay(const World& world, const std::string& logPath,
                                          const RunProgressFn& progress = {},
                                          const std::atomic<bool>* cancel = nullptr);

// The world a log was recorded in: `explicitWorld` if given, else worlds/<name>.json
// (or any world file with that name) searched in `searchDirs`. Throws InputError.
std::string findWorldForLog(const std::string& logPath, const std::string& explicitWorld,
                            const std::vector<std::string>& searchDirs);

}  // namespace cp::views
