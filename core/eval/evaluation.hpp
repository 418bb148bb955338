// `chromaplan eval`: reproduces the paper's Table 1 on the simulator.
// Per trial: a learning run (with recovery, and again without it for the
// paper-style success rate), then drives to fixed test poses using only the
// learnt map to measure localization error, and the same drive with a
// supervised reference map fitted from ground-truth labels (the paper's
// hand-labelled baseline). Segmentation accuracy of both maps is measured
// against ground truth on frames of the drive, counting only pixels on or
// around the field (covered by the world model's projection, grown by 2 px)
// and below the horizon.
// Trials run in parallel; each has its own seed, so results do not depend on
// the job count.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "chromaplan/run/learning_run.hpp"

namespace cp {

struct EvalOptions {
  int trials = 10;
  int jobs = 1;
  uint64_t seed = 1;
  std::string illumination;         // empty = each world's default
  bool withoutRecovery = true;      // also run every trial with recovery off
  bool measureLocalization = true;  // drive to test poses after learning
  int shardIndex = 0, shardCount = 1;
  LearnRunOptions run;  // template for each trial (seed and illumination are set per trial)
};

struct PoseErrorStats {
  std::vector<double> ex, ey, eth;  // absolute errors per test pose (m, m, rad)
};

struct TrialResult {
  std::string world;
  std::string worldPath;
  int trial = 0;
  uint64_t seed = 0;
  std::string illumination;
  bool success = false;  // with recovery
  bool successNoRecovery = false;
  bool ranNoRecovery = false;
  double timeToLearn = 0;  // robot seconds until the run finished (successful runs)
  double wallSeconds = 0;
  int recoveries = 0;
  std::vector<std::string> failedColors;
  PoseErrorStats locLearnt, locSupervised;
  double segLearnt = -1, segSupervised = -1;  // accuracy in [0,1], -1 if not measured
};

// Runs one trial (deterministic for its seed).
TrialResult runTrial(const World& world, const std::string& worldPath, int trial, uint64_t seed,
                     const EvalOptions& opt);

// Runs worlds x trials (this shard's share) on opt.jobs threads.
std::vector<TrialResult> runEvaluation(const std::vector<std::string>& worldPaths, const EvalOptions& opt,
                                       const std::function<void(int done, int total)>& progress = {});

nlohmann::json trialsToJson(const std::vector<TrialResult>& trials, const EvalOptions& opt);
std::vector<TrialResult> trialsFromJson(const nlohmann::json& j, const std::string& source);
// The Markdown report: per-configuration table plus the overall figures beside the paper's.
std::string evaluationReport(const std::vector<TrialResult>& trials);

// Per-trial seed: a mix of the base seed, the world's name and the trial number.
uint64_t trialSeed(uint64_t base, const std::string& world, int trial);

// Localization test drive (also used by tests): drives from the world's start to
// each test pose using `map`, returns the absolute pose errors at each arrival,
// and collects every `keepEvery`-th image with ground truth for segmentation scoring.
struct DriveFrame {
  cv::Mat image, labels, roi;
};
PoseErrorStats driveTestPoses(const World& world, const color::ColorModelSet& models, const color::ColorMap& map,
                              const LearnRunOptions& run, uint64_t seed, std::vector<DriveFrame>* frames = nullptr,
                              int keepEvery = 8);
std::vector<Pose2> testPoses(const World& world);

// The supervised reference map: Gaussians fitted to the ground-truth labels of
// `frames` (boundary pixels excluded, as a careful labeller would).
color::ColorModelSet supervisedModels(const World& world, const std::vector<DriveFrame>& frames,
                                      const color::ModelParams& params);
// Fraction of ROI pixels whose map label equals the ground truth (0 = background must stay unknown).
double segmentationAccuracy(const color::ColorMap& map, const std::vector<DriveFrame>& frames);

}  // namespace cp
