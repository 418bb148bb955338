// Algorithm 1 of Sridharan & Stone as a steppable state machine: one call per
// frame, with the whole state exposed for the GUI, the run log and tests.
//
//   SelectColor -> PlanTarget -> Walk -> Settle -> Search --found--> Learn -> Validate
//                                  ^                 |                         |
//                                  +---- Rotate <----+ not found               +-> SelectColor
//
//   any of SelectColor .. Rotate --localization lost / body blocked--> Relocalize --found again--> PlanTarget
//
// BestColorToLearn is greedy (least motion among colors with a region that is
// learnable with no other unknown color); BestTargetPose picks the pose from
// which that region is seen centred, unoccluded and at a useful size;
// RequiredMotion is an A* path around the landmarks; execution is monitored
// with localization from the colors known so far. Time[color] and Ang_th end a
// color's turn. Recovery (beyond the paper, optional) re-localizes, widens the
// search, walks back to the target pose and re-queues colors that failed, and
// stops to re-localize (standing, head scanning) when localization says it is lost
// or the body met something solid; only then does it re-plan.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"
#include "chromaplan/color/learn.hpp"
#include "chromaplan/localization/localization.hpp"
#include "chromaplan/localization/localization_pipeline.hpp"
#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/perception/observation.hpp"
#include "chromaplan/perception/target_search.hpp"
#include "chromaplan/plan/path_planner.hpp"
#include "chromaplan/stream/frame.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

enum class PlannerPhase { SelectColor, PlanTarget, Walk, Settle, Search, Rotate, Learn, Validate, Relocalize, Done };
const char* toString(PlannerPhase p);

struct PlannerOptions {
  bool recovery = true;            // beyond the paper: see the header comment
  double mapUpdateInterval = 5.0;  // UpdateColorMap period while learning (robot seconds)
  int learnFrames = 6;             // frames of the target region folded into the Gaussian
  bool learnHeadSweep = false;     // pan the head slightly between learning frames
  int settleFrames = 8;            // frames to stand still before searching (head settles, blur fades)
  double arriveDistance = 0.07;    // metres
  double arriveAngle = 0.10;       // radians
  double rotateStep = 0.6;         // radians turned between searches when the target is not found
  double validFraction = color::kDefaultValidFraction;
  int maxValidationRetries = 1;  // re-learn attempts after a failed Valid()
  int walkVisionEvery = 10;      // frames between images while walking (30 Hz / 10 = 3 Hz)
  double minTargetDistance = 0.45, maxTargetDistance = 2.4;
  // Re-localization (with recovery): at most this long per episode (robot seconds), then
  // the turn goes on with the best estimate and no new episode starts for relocalizeCooldown;
  // a contact starts none within relocalizeCooldown of the last episode's end either.
  // The color's clock stops meanwhile: being lost is not the color's fault.
  double relocalizeTimeout = 20, relocalizeCooldown = 10;
  // Clearance (m) kept from solid things by view poses and paths: the body's
  // circumscribed radius plus a margin, plus clearanceSigmas x the estimate's position sd
  // (capped at maxUncertaintyClearance).
  double clearanceSigmas = 2.0, maxUncertaintyClearance = 0.15;
  // Metres of walking a full-image view of the target is worth: larger regions
  // give Gaussians that generalise to other views, so a goal beats a small
  // beacon band unless it is much farther away.
  double viewBonus = 0.3;
  // Y variance floor of learnt colors (see color::ModelParams::lumaVarianceFloor).
  double lumaVarianceFloor = 64;
  // Relative sd of the light's intensity between the view a color is learnt from and the
  // views it is labelled in (see color::ModelParams::intensitySpread). A color learnt from
  // one standing view sees one light; 0 keeps the single-view Gaussian.
  double intensitySpread = 0.15;
  // Mahalanobis bound of the learnt map (see color::ModelParams::unknownBound).
  double unknownBound = 3.5;
  // Bound of the stricter map whose labels block the target search (see rebuildMap).
  double searchBlockBound = 3.0;
  TargetSearchOptions search;
  color::LearnOptions learn;
  ParticleFilterOptions localization;
  RobotConfig robot;     // the robot's camera, head geometry and speed limits
  std::string debugDir;  // if set, every search writes an annotated image here
};

// Per-color outcome, reported by `chromaplan learn`.
struct ColorProgress {
  std::string name;
  int colorIndex = -1;
  bool learnt = false;  // Gaussian estimated and Valid() passed
  bool valid = false;
  bool gaveUp = false;
  int attempts = 0;  // turns this color had (more than one with recovery's re-queue)
  double startTime = -1, endTime = -1;
  double timeToLearn = 0;  // robot seconds from its first selection to success
  int framesUsed = 0;
  int64_t pixelsAccepted = 0;
  int64_t pixelsCandidate = 0;
  std::string failure;  // why it was not learnt
};

struct PlannerState {
  PlannerPhase phase = PlannerPhase::SelectColor;
  int orderIndex = 0;     // Algorithm 1's i: colors whose turn has ended
  int colorIndex = -1;    // palette index of the current color
  int targetRegion = -1;  // index into World::placedRegions()
  Pose2 targetPose;
  HeadAngles targetHead;
  std::vector<Eigen::Vector2d> path;
  size_t waypoint = 0;
  double colorStartTime = 0;  // Time_st
  double timeLimit = 0;       // Time[Color]
  double rotation = 0;        // RotationAngle since the color's turn began
  double rotateTarget = 0;    // rotation at which the current rotate step ends
  int phaseFrames = 0;        // frames spent in the current phase
  int searchFailures = 0;
  int learnCount = 0;
  int validationRetries = 0;
  double lastMapUpdate = -1e9;
  int recoveries = 0;
  int relocalizations = 0;               // Relocalize episodes
  double relocalizeStart = 0;            // robot time the current episode began
  double relocalizeBlockedUntil = -1e9;  // no new episode before this (after a timeout)
  double relocalizeEnd = -1e9;           // when the last episode ended
  bool blockedPending = false;           // a contact was reported since the last step
  CandidateRegion candidate;             // last TargetRegionFound result
  std::vector<int> queue;                // palette indices still to learn, in greedy order of selection
  std::string lastEvent;                 // human-readable, for the log and the GUI
};

class Planner {
 public:
  Planner(const World& world, const PlannerOptions& opt, uint64_t seed);

  // One frame: updates localization, advances the state machine and returns the
  // walk/head command for the next frame. `frame.image` may be empty on frames
  // without vision (see wantsImage()).
  WalkCommand step(const Frame& frame);
  // The body met something solid during the step that produced the last frame (the
  // run loop reports each new contact; replay takes them from the log's records).
  void noteBlocked();
  // Whether the next frame should carry an image (saves rendering while walking).
  bool wantsImage() const;
  bool done() const { return state_.phase == PlannerPhase::Done; }

  const PlannerState& state() const { return state_; }
  const std::vector<ColorProgress>& progress() const { return progress_; }
  const color::ColorModelSet& models() const { return models_; }
  const color::ColorMap& map() const { return map_; }
  const ParticleFilter& localization() const { return loc_.filter(); }
  const Observations& lastObservations() const { return loc_.lastObservations(); }
  const cv::Mat& lastSegmentation() const { return loc_.lastSegmentation(); }
  const cv::Mat& lastExpectedMask() const { return lastExpected_; }
  const World& world() const { return world_; }
  const PlannerOptions& options() const { return opt_; }
  std::vector<bool> knownColors() const;
  // The whole state as one JSON object (for the run log's event records).
  std::string stateJson(double time) const;
  // Camera at the estimated pose with the given head angles.
  Camera estimatedCamera(const HeadAngles& head) const;

  // --- Planner functions, public for unit tests on constructed situations ---
  struct TargetChoice {
    bool ok = false;
    int region = -1;
    Pose2 pose;
    HeadAngles head;
    double cost = 0;
    std::string reason;
  };
  // Whether a region of `colorIndex` can be learnt when only `known` colors are known.
  bool regionLearnable(int regionIndex, int colorIndex, const std::vector<bool>& known) const;
  TargetChoice bestTargetPose(int colorIndex, const Pose2& from, const std::vector<bool>& known) const;
  // Greedy BestColorToLearn over `candidates`: returns the palette index or -1.
  int bestColorToLearn(const std::vector<int>& candidates, const Pose2& from, const std::vector<bool>& known,
                       TargetChoice* choice = nullptr) const;

 private:
  // What every phase handler sees of the current frame.
  struct Tick {
    const Frame& frame;
    double now;
    Pose2 est;                       // the estimate after this frame's localization
    const std::vector<bool>& known;  // colors learnt so far, by palette index
    bool haveImage;
    WalkCommand hold() const;                        // stand still, head where it is
    WalkCommand look(const HeadAngles& head) const;  // stand still, head to `head`
  };
  // One handler per phase; each returns the command for the next frame.
  void endOfTurnTest(double now);
  bool selectColor(const Tick& t);  // true when a color was chosen (PlanTarget follows at once)
  WalkCommand planTarget(const Tick& t);
  WalkCommand walkToTarget(const Tick& t);
  WalkCommand settle(const Tick& t);
  WalkCommand search(const Tick& t);
  WalkCommand learn(const Tick& t);
  WalkCommand validate(const Tick& t);
  WalkCommand rotate(const Tick& t);
  WalkCommand relocalize(const Tick& t);
  // Enters Relocalize when localization is lost or a contact was reported; true if it did.
  bool checkLost(const Tick& t);
  void startRelocalize(double now, const std::string& why);
  bool landmarksKnown(const std::vector<bool>& known) const;
  double clearance() const;  // for paths and view poses, from the estimate's uncertainty
  std::vector<Eigen::Vector2d> planPath(const Pose2& est) const;  // to the target pose
  bool reportNoView(double now);                                  // true if some color has no view
  TargetSearchOptions searchOptions() const;
  cv::Mat blockingOthers() const;

  void enter(PlannerPhase p, const std::string& event);
  void finishColor(bool success, const std::string& why, double now);
  WalkCommand walk(const Pose2& est);
  void rebuildMap(double now);
  void learnFrame(const Frame& frame, double now);
  void dumpSearch(const Frame& frame);
  cv::Mat expectedMask(const HeadAngles& head, cv::Mat* all = nullptr) const;
  cv::Point knownPartShift(const ModelProjection& mp) const;
  ColorProgress& current();

  World world_;
  PlannerOptions opt_;
  std::vector<PlacedRegion> regions_;
  PathPlanner paths_;
  LocalizationPipeline loc_;
  color::ColorModelSet models_;
  color::ColorMap map_;
  PlannerState state_;
  std::vector<ColorProgress> progress_;  // indexed like world_.schedule.colors
  std::vector<int> requeued_;            // colors already re-queued once by recovery
  cv::Mat lastExpected_, lastBlock_;
  bool mapBuilt_ = false;  // rebuildMap() has run at least once
  bool noViewChecked_ = false;
  color::ColorMap blockMap_;
  double lastTime_ = 0;
};

}  // namespace cp
