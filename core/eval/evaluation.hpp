// `chromaplan eval`: reproduces the paper's Table 1 on the simulator, and
// evaluates like a reviewer would (docs/planner.md, "Evaluation protocol").
// Per trial: a learning run (with recovery, and again without it for the
// paper-style success rate); then the test drive to fixed poses using only the
// learnt map (localization error), and the same drive with two reference maps
// built from ground truth: HLabel (a lookup table, hlabel_map.hpp, standing in
// for the paper's hand-labelled map) and a Gaussian fit (supervisedModels).
// Both references are built from views other than the scored ones
// (eval_views.hpp). Every map is scored per color on the drive's frames plus
// standing views of every landmark (map_score.hpp). A trial succeeds only if the
// run certified itself AND every learnt color passes the ground-truth check.
// Trials run in parallel; each has its own seed, so results do not depend on
// the job count.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/eval/map_score.hpp"
#include "chromaplan/eval/trial_audit.hpp"
#include "chromaplan/run/learning_run.hpp"

namespace cp {

struct EvalOptions {
  int trials = 10;
  int jobs = 1;
  uint64_t seed = 1;
  std::string illumination;  // empty = each world's default
  // Changes of light in every trial (eval --illumination-change); nullopt: each world's
  // own "illumination_schedule". With a change, the maps are scored under the last
  // change's light (the drives, the landmark views and the references' views all).
  std::optional<std::vector<IlluminationChange>> illuminationChanges;
  // PlannerOptions::watchTime of every run (eval --watch); nullopt: watchTimeFor(the
  // schedule in effect), 0 without one. The robot-time budget grows by the watch.
  std::optional<double> watchTime;
  // Beyond the paper (issue 13): the planner is not told the start; each trial's robot is
  // put at a legal pose drawn uniformly from the trial's seed (randomLegalStart).
  bool unknownStart = false;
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
  bool selfCertified = false;  // the run's own verdict: every color learnt and Valid()
  bool success = false;        // selfCertified and the ground-truth check verified every color
  CheckOutcome check = CheckOutcome::NotScored;
  bool ranNoRecovery = false;
  bool selfCertifiedNoRecovery = false, successNoRecovery = false;
  CheckOutcome checkNoRecovery = CheckOutcome::NotScored;
  double timeToLearn = 0;  // robot seconds until the run finished (successful runs)
  double wallSeconds = 0;  // the whole trial: both runs, drives, views and scoring
  int recoveries = 0;
  int blockedEvents = 0;  // contacts with the solid world in the run with recovery
  std::vector<std::string> failedColors;
  std::vector<TrialFailure> failures, failuresNoRecovery;  // empty for a success
  HonestyCount honesty;                                    // every run and drive of the trial
  PoseErrorStats locLearnt, locHLabel, locSupervised;
  MapScore segLearnt, segHLabel, segSupervised, segNoRecovery;  // unscored (pixels 0) if not measured
  // Changes of light (issue 10, item 4), of the run with recovery.
  std::vector<IlluminationChange> illuminationSchedule;  // the schedule in effect
  std::string finalIllumination;                         // the light the maps were scored under
  double watchTime = 0;                                  // the planner's watch after learning
  std::vector<double> lightChanges;                      // truth: changes that began within the run
  std::vector<RelearnEpisode> relearns;                  // what the planner detected and relearnt
  // Unknown start (issue 13), of the run with recovery.
  bool unknownStart = false;
  Pose2 start;                  // where the robot was put
  double fixTime = -1;          // robot seconds to the first confident fix (-1: none)
  bool fixWrongMode = false;    // the first fix was > 0.5 m or 45 degrees off the truth
  bool finalWrongMode = false;  // the run ended so far off
  bool ambiguous = false;       // another hypothesis was never contradicted
  int modeSwitches = 0;         // wrong-mode episodes caught (colors relabelled or relearnt)
  int wrongColorsKept = 0;      // learnt colors whose labels are mostly another color's pixels (precision < 0.3)
};

// Runs one trial (deterministic for its seed).
TrialResult runTrial(const World& world, const std::string& worldPath, int trial, uint64_t seed,
                     const EvalOptions& opt);

// Runs worlds x trials (this shard's share) on opt.jobs threads.
std::vector<TrialResult> runEvaluation(const std::vector<std::string>& worldPaths, const EvalOptions& opt,
                                       const std::function<void(int done, int total)>& progress = {});

nlohmann::json trialsToJson(const std::vector<TrialResult>& trials, const EvalOptions& opt);
std::vector<TrialResult> trialsFromJson(const nlohmann::json& j, const std::string& source);
// The Markdown report: per-configuration table, the overall figures beside the
// paper's, the targets against HLabel, per-color scores, failure categories and
// the honesty checks. `opt` gives the base seed and trials per world.
std::string evaluationReport(const std::vector<TrialResult>& trials, const EvalOptions& opt);

// Per-trial seed: a mix of the base seed, the world's name and the trial number.
uint64_t trialSeed(uint64_t base, const std::string& world, int trial);

// Localization test drive (also used by tests): drives from the world's start to
// each test pose using `map`, returns the absolute pose errors at each arrival,
// collects every `keepEvery`-th image with ground truth for segmentation scoring,
// and checks every true pose with `honesty` (if given).
PoseErrorStats driveTestPoses(const World& world, const color::ColorModelSet& models, const color::ColorMap& map,
                              const LearnRunOptions& run, uint64_t seed, std::vector<DriveFrame>* frames = nullptr,
                              int keepEvery = 16, HonestyChecker* honesty = nullptr);
std::vector<Pose2> testPoses(const World& world);

// The settings of a trial's test drives and scoring views: `run` under the light the
// schedule ends in (`run.sim.illumination` without one), with no further change.
LearnRunOptions scoringRunOptions(const World& world, const LearnRunOptions& run,
                                  const std::vector<IlluminationChange>& schedule);

// The supervised reference map: Gaussians fitted to the ground-truth labels of
// `frames` (boundary pixels excluded, as a careful labeller would).
color::ColorModelSet supervisedModels(const World& world, const std::vector<DriveFrame>& frames,
                                      const color::ModelParams& params);

}  // namespace cp
