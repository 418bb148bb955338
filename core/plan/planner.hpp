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
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "chromaplan/color/background_model.hpp"
#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"
#include "chromaplan/color/learn.hpp"
#include "chromaplan/color/online_update.hpp"
#include "chromaplan/localization/localization.hpp"
#include "chromaplan/localization/localization_pipeline.hpp"
#include "chromaplan/localization/particle_modes.hpp"
#include "chromaplan/perception/known_regions.hpp"
#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/perception/observation.hpp"
#include "chromaplan/perception/target_search.hpp"
#include "chromaplan/plan/light_monitor.hpp"
#include "chromaplan/plan/path_planner.hpp"
#include "chromaplan/stream/frame.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

enum class PlannerPhase {
  SelectColor,
  PlanTarget,
  Walk,
  Settle,
  Search,
  Rotate,
  Learn,
  Validate,
  Relocalize,
  Watch,
  Bootstrap,  // unknown start (issue 13): learn floor and line colors, localize globally
  Done
};
const char* toString(PlannerPhase p);

// The map label of palette color `colorIndex` (label 0 is unknown).
inline color::Label labelOf(int colorIndex) {
  return static_cast<color::Label>(colorIndex + 1);
}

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
  // Variance floor of every channel of learnt colors (color::ModelParams::varianceFloor; in
  // effect Cb and Cr, as Y's floor is higher). Default: the paper's 2.25 (sd 1.5).
  // kChromaVarianceFloor (`--chroma-floor`, beyond the paper): 16 = sd 4. The learning view
  // centres the target region, so its chroma spread is the sensor noise alone (sd 2.5);
  // elsewhere in the image the camera's vignetting makes the same surface darker and up to 10
  // code values bluer. A beacon band seen off-centre, as the robot sees it while walking with
  // its head sweeping, then fell outside its own Gaussian: pink kept 99% precision but left a
  // quarter of its pixels unknown. The floor recovers most of them, but widens every color
  // towards the room and each other: off by default (docs/results/landmark-recall.md).
  static constexpr double kChromaVarianceFloor = 16;
  double varianceFloor = 2.25;
  // Relative sd of the light's intensity between the view a color is learnt from and the
  // views it is labelled in (see color::ModelParams::intensitySpread). A color learnt from
  // one standing view sees one light; 0 keeps the single-view Gaussian.
  double intensitySpread = 0.15;
  // Mahalanobis bound of the learnt map (see color::ModelParams::unknownBound).
  double unknownBound = 3.5;
  // Bound of the stricter map whose labels block the target search (see rebuildMap).
  double searchBlockBound = 3.0;
  // Beyond the paper: once every color had its turn, keep watching known regions for
  // this long (robot seconds) before Done, so a change of light can be detected and
  // the colors relearnt. 0: Done at once, as in the paper.
  double watchTime = 0;
  // Watch known regions for a change of light (also while learning), only in runs
  // with a watch: a false alarm would otherwise cost an ordinary run its colors
  // (see docs/results/illumination-change.md for the measured false-alarm rate).
  bool detectLightChange = true;
  // Beyond the paper: geometry-gated refinement. While the estimate's spread is below
  // localizedSd / localizedHeadingSd, pixels well inside known colors' projected regions
  // update those colors' Gaussians (gated, with forgetting); one color at most every
  // refineInterval robot seconds, and only if the updated map still validates.
  // Off by default: measured on generated worlds it gains little during learning
  // alone (docs/results/color-refinement.md); `--color-refinement` turns it on.
  bool refine = false;
  double refineInterval = 2.0;
  // Beyond the paper: pixels the world model shows as nothing modelled (the room, clutter)
  // are sampled at a well-localized pose every backgroundInterval robot seconds, and the
  // learnt map leaves unknown the cells where that background is denser than the color
  // the Gaussians give them (color/background_model.hpp, docs/color-maps.md).
  bool backgroundModel = true;
  double backgroundInterval = 0.5;
  double backgroundSlack = 2.0;  // sampled while the spread is within this x localizedSd / localizedHeadingSd
  // A frame whose sampled pixels the strict map gives the floor's color more than this often
  // is left out (the estimate has put the room where the carpet is).
  double backgroundClaimedShare = 0.25;
  color::BackgroundOptions background;
  double localizedSd = 0.08, localizedHeadingSd = 0.06;
  color::OnlineUpdateOptions refineUpdate;
  KnownRegionOptions knownRegions;
  LightMonitorOptions lightMonitor;
  TargetSearchOptions search;
  // Beyond the paper: a found candidate is learnt only if, moved by its offset from the
  // projection, the learnt colors in a ring around the target show their own colors in at
  // least this share of at least contextMinPixels pixels (planner_context.cpp). 0: off.
  double contextShare = 0.5;
  int contextMinPixels = 200;
  color::LearnOptions learn;
  ParticleFilterOptions localization;
  // Beyond the paper (issue 13): the start pose is unknown. The planner ignores the
  // world's start, learns the floor and line colors without a pose, localizes globally
  // from lines and walls with unknownStartParticles particles over the whole carpet and
  // settles symmetric modes with what it learns next (planner_bootstrap.cpp).
  bool unknownStart = false;
  int unknownStartParticles = 1500;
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

// Beyond the paper: a change of light detected after colors were learnt, and the
// relearning it started (issue 10, item 4). The old map stays in use until each
// color's new model validates.
struct RelearnEpisode {
  double detectedAt = -1;                     // robot seconds
  std::string trigger;                        // what diverged, in words
  double relearntAt = -1;                     // when the last color was relearnt and valid; -1: not within the run
  std::vector<std::string> relearnt, failed;  // color names
};

// One accepted or refused online update of a color (the run log records each).
struct RefineUpdate {
  double t = 0;
  std::string color;
  int64_t pixels = 0;  // gated pixels folded in
  bool accepted = false;
  std::string why;                      // refused: which check failed
  std::array<double, 3> mean{}, var{};  // the color's statistics after the update (accepted only)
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
  // Re-localization time given back to this turn's clock so far: at most the turn's
  // time limit, so that episode after episode cannot keep the turn alive forever.
  double relocalizeCredit = 0;
  double timeLimit = 0;     // Time[Color]
  double rotation = 0;      // RotationAngle since the color's turn began
  double rotateTarget = 0;  // rotation at which the current rotate step ends
  int phaseFrames = 0;      // frames spent in the current phase
  int searchFailures = 0;
  int contextRejections = 0;  // candidates refused by the context check this turn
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
  // Beyond the paper (planner_watch.cpp).
  bool relearning = false;    // a change of light was detected: colors are being relearnt
  double watchUntil = -1;     // Watch ends then (set when every color first had its turn)
  int watchRegion = -1;       // region the Watch phase is viewing
  bool watchLooking = false;  // at the view pose (else walking to it)
  int refineUpdates = 0, refineRefused = 0;
};

// A pose hypothesis kept after the first fix from an unknown start: the robot may be
// at toThis(estimate) instead of the estimate (another mode of the cloud, or the
// geometry's symmetry). relabel[c]: the color really seen when the planner learnt c
// under the chosen mode, if this hypothesis is the truth (-1: not learnt since the fix).
struct ModeHypothesis {
  PlaneTransform toThis;
  Pose2 poseAtFix;
  double weightAtFix = 0;
  bool symmetry = false;   // from the geometry's symmetry rather than the cloud
  bool wasChosen = false;  // the mode used before a switch
  std::vector<int> relabel;
  // Where this hypothesis and the chosen mode predict differently: pixels its projection
  // explains / contradicts, and the chosen mode's on the same pixels.
  int64_t agree = 0, disagree = 0;
  int64_t chosenAgree = 0, chosenDisagree = 0;
  bool alive = true;
  std::string dropped;  // why it was dropped
};

// A change of mode after the first fix: the colors learnt under the wrong one were
// relabelled (when that is consistent) or are relearnt.
struct ModeSwitch {
  double t = 0;
  std::string why;
  std::vector<std::string> relabelled;  // "learnt as -> really"
  std::vector<std::string> relearnt;    // colors forgotten and queued again
};

// Unknown start: a color learnt after the fix whose labels, judged at the end of the queue,
// fall mostly where the model under the pose in use puts no region of that color.
struct ColorContradiction {
  double t = 0;
  std::string color;
  int64_t pixels = 0;     // labelled with the color while well localized
  double onRegion = 0;    // share of them on (or next to) a modelled region of the color
  bool relearnt = false;  // forgotten and queued again (else forgotten: it had been relearnt once)
};

struct BootstrapState {
  int stage = 0;  // 0 floor color, 1 line color, 2 global localization, 3 settling modes, 4 done
  int views = 0;  // floor headings looked at / line-scan images used
  double turned = 0, turnTarget = 0;
  int stageFrames = 0;
  int attempts = 0;
  double stageStart = 0;
  double fixAt = -1;      // robot time of the first confident fix (-1: none)
  double settledAt = -1;  // robot time from which no other hypothesis was alive (-1: never)
  int goodImages = 0;
  int modesAtFix = 0;
  bool symmetric = false;  // the lines and walls look the same under another pose
  bool ambiguous = false;  // at the end, another hypothesis was never contradicted
  Pose2 fixPose;
  std::string note;
  std::vector<ModeHypothesis> hypotheses;
  std::vector<ModeSwitch> switches;
  std::vector<ColorContradiction> contradicted;
  int64_t learntFloorPixels = 0, learntLinePixels = 0;
  int64_t chosenAgree = 0, chosenDisagree = 0;  // the chosen mode's pixel evidence since the fix or last switch
  // Global localization: line and wall points of the scan, in the robot frame where it began.
  Pose2 scanPose;  // the robot in that frame (odometry); from the fix on, the odometry since the fix
  // The chosen mode's pose at the fix (after a switch, the new one's). While settling, every
  // mode is judged at its pose at the fix moved by the odometry since: the filter tracks the
  // chosen mode alone and pulls its estimate onto that mode's lines, which would favour it.
  Pose2 chosenAtFix;
  std::vector<Eigen::Vector2d> scanPoints;
  std::vector<double> scanSigmas;
  int scans = 0;          // full turns scanned
  double walkUntil = -1;  // walking to a new place to scan from (no lines near)
  double fixFit = 0;      // share of the scan's points the chosen pose explains
};

// Palette index of the first region of the first object of this kind (-1: none), e.g.
// the floor color of ObjectKind::Carpet.
int firstColorOf(const World& w, ObjectKind kind);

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
  // The run is over: its map leaves the planner without a 2 MB copy (a tenth of a learning
  // run's CPU); the planner keeps an all-unknown map.
  color::ColorMap takeMap() {
    color::ColorMap out;
    std::swap(out, map_);
    return out;
  }
  const ParticleFilter& localization() const { return loc_.filter(); }
  const Observations& lastObservations() const { return loc_.lastObservations(); }
  const cv::Mat& lastSegmentation() const { return loc_.lastSegmentation(); }
  const cv::Mat& lastExpectedMask() const { return lastExpected_; }
  const World& world() const { return world_; }
  const PlannerOptions& options() const { return opt_; }
  std::vector<bool> knownColors() const;
  const std::vector<RefineUpdate>& refineLog() const { return refineLog_; }
  const std::vector<RelearnEpisode>& relearns() const { return relearns_; }
  const BootstrapState& bootstrap() const { return boot_; }
  // Unknown start: whether the world gives anything to bootstrap from (a carpet and field
  // lines); empty if so, else the reason in words.
  static std::string unknownStartProblem(const World& world);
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
  // onlyRegion >= 0 restricts the choice to that region (the Watch phase's views).
  TargetChoice bestTargetPose(int colorIndex, const Pose2& from, const std::vector<bool>& known,
                              int onlyRegion = -1) const;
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
  bool reportNoView(double now, const Pose2& from);               // true if some color has no view
  // --- Beyond the paper: unknown start (planner_bootstrap.cpp) ---
  WalkCommand bootstrapStep(const Tick& t);
  WalkCommand bootstrapFloor(const Tick& t);
  WalkCommand bootstrapLines(const Tick& t);
  WalkCommand bootstrapLocalize(const Tick& t);
  void addScanPoints(const LineObservation& lines, const Pose2& at);
  WalkCommand bootstrapSettle(const Tick& t);  // `at`: the robot in the scan frame
  void bootstrapFailed(const std::string& why, double now);
  void takeFix(const Tick& t, const std::vector<PoseMode>& modes);
  void hypothesesAfterLearning(int colorIndex, int region);
  // Unknown start: another learnt color whose model in `set` is alike color c's (-1: none). A
  // color learnt alike another came from that color's surface (a region a wrong mode put there).
  int learntAlike(const color::ColorModelSet& set, int c) const;
  // Unknown start: per color learnt since the fix, the pixels labelled with it and those on a
  // modelled region of it (counted while well localized); at the end of the queue a color
  // mostly elsewhere is forgotten and relearnt once (returns whether any was queued again).
  void countLabelPrecision(const Tick& t);
  bool forgetContradictedColors(double now);
  // Unknown start: whether a hypothesis other than the chosen mode is still alive, and whether
  // every alive one puts a region of the same color where it maps region `ri` (a color learnt
  // there is right whichever mode is the truth).
  bool modesUnsettled() const;
  bool regionModeInvariant(int ri) const;
  void noteSettled(double now);  // records settledAt once no other hypothesis is alive
  void scoreHypotheses(const Tick& t);
  void switchHypothesis(size_t h, double now, const std::string& why);
  bool learnPixels(int colorIndex, const std::vector<std::pair<cv::Mat, cv::Mat>>& views, double now, int64_t* pixels);
  TargetSearchOptions searchOptions() const;
  cv::Mat blockingOthers() const;
  // Pixels of the learnt colors' regions around the target (planner_context.cpp) and how
  // many of them the map gives their own color: a wrong estimate puts them elsewhere.
  struct ContextAgreement {
    int pixels = 0, agreeing = 0;
    double share() const { return pixels ? static_cast<double>(agreeing) / pixels : 1.0; }
  };
  ContextAgreement contextAgreement(const Tick& t) const;

  void enter(PlannerPhase p, const std::string& event);
  void finishColor(bool success, const std::string& why, double now);
  WalkCommand walk(const Pose2& est);
  void rebuildMap(double now);
  void learnFrame(const Frame& frame, double now);
  void dumpSearch(const Frame& frame);
  cv::Mat expectedMask(const HeadAngles& head, cv::Mat* all = nullptr) const;
  // The target region in `mp` (all panels of its object in its color; the carpet: every
  // pixel of its color), unshifted.
  cv::Mat targetMask(const ModelProjection& mp) const;
  cv::Point knownPartShift(const ModelProjection& mp) const;
  ColorProgress& current();

  // --- Beyond the paper: refinement, the light monitor, relearning (planner_watch.cpp) ---
  // The estimate's spread is within `slack` x localizedSd / localizedHeadingSd.
  bool localizedWell(double slack) const;
  // The estimate and the filter's spread around it.
  PoseUncertainty poseUncertainty(const Pose2& est) const;
  // Samples known regions at the estimate; feeds refinement and the light monitor.
  void observeKnownRegions(const Tick& t);
  // Samples the background at the estimate (see PlannerOptions::backgroundModel).
  void observeBackground(const Tick& t);
  // Clears the cells the background claims from a map built from `set`.
  void clearBackground(const color::ColorModelSet& set, color::ColorMap& map) const;
  void refine(const Tick& t, const std::vector<KnownRegionSample>& samples);
  void startRelearn(double now, const std::string& trigger);
  // The queue is empty: closes a relearning episode, then Watch or Done.
  void endOfQueue(double now);
  WalkCommand watch(const Tick& t);
  std::vector<bool> learningKnown() const;  // colors the turn logic treats as known
  color::ColorModelSet& learnSet() { return state_.relearning ? work_ : models_; }
  const color::ColorMap& learnMap() const { return state_.relearning ? workMap_ : map_; }
  // A relearnt color validated: its new model replaces the old one in the map in use.
  void colorRelearnt(int colorIndex, double now);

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
  // Refinement and relearning state (planner_watch.cpp).
  LightMonitor monitor_;
  std::vector<color::GaussStats> pending_;  // gated evidence per palette color since its last update
  std::vector<double> lastRefine_;          // robot time of each color's last update
  std::vector<int> regionEvidence_;         // frames each placed region was sampled in
  std::vector<RefineUpdate> refineLog_;
  std::vector<RelearnEpisode> relearns_;
  color::BackgroundModel background_;     // under the current light (cleared when relearning starts)
  double lastBackground_ = -1e9;          // robot time of the last background sample
  color::ColorModelSet work_;             // relearning: models learnt under the new light
  color::ColorMap workMap_;               // map of work_ alone (Valid() of relearnt colors)
  color::ColorMap oldMap_, oldBlockMap_;  // the maps in use when the change was detected
  std::vector<bool> relearnt_;            // by palette index, in the current episode
  // Unknown start (planner_bootstrap.cpp).
  BootstrapState boot_;
  std::vector<std::pair<cv::Mat, cv::Mat>> bootViews_;       // images and candidate masks of the stage
  std::vector<std::array<double, 6>> floorStats_;            // per floor view: mean Y Cb Cr, sd Y Cb Cr
  std::vector<std::pair<Pose2, HeadAngles>> lineViewPoses_;  // per line-scan view: robot in the scan frame, head
  std::vector<int64_t> labelled_, labelledOnRegion_;         // per palette color: countLabelPrecision()
  std::vector<bool> recheckRelearnt_;                        // per palette color: requeued once by it
  std::vector<int> contradictedObject_;  // per palette color: the object it was learnt from when contradicted
  std::vector<int> learntRegion_;        // per palette color: region learnt from after the fix
  // While the modes are unsettled, targets are chosen among mode-invariant regions first.
  bool invariantOnly_ = false;
};

}  // namespace cp
