#include "chromaplan/plan/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/regions.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/plan/learnability.hpp"
#include "chromaplan/plan/path_follower.hpp"
#include "chromaplan/util/math.hpp"

namespace cp {

namespace {

color::Rgb toRgb(const std::array<uint8_t, 3>& d) {
  return color::Rgb{d[0], d[1], d[2]};
}

// Failure reasons of a color no legal view of which exists start with this.
constexpr const char* kNoView = "no view: ";
}  // namespace

const char* toString(PlannerPhase p) {
  switch (p) {
    case PlannerPhase::SelectColor:
      return "select-color";
    case PlannerPhase::PlanTarget:
      return "plan-target";
    case PlannerPhase::Walk:
      return "walk";
    case PlannerPhase::Settle:
      return "settle";
    case PlannerPhase::Search:
      return "search";
    case PlannerPhase::Rotate:
      return "rotate";
    case PlannerPhase::Learn:
      return "learn";
    case PlannerPhase::Validate:
      return "validate";
    case PlannerPhase::Relocalize:
      return "relocalize";
    case PlannerPhase::Watch:
      return "watch";
    case PlannerPhase::Bootstrap:
      return "bootstrap";
    case PlannerPhase::Done:
      return "done";
  }
  return "?";
}

namespace {
// Unknown start: the planner's copy of the world has no start, so nothing can use it.
World plannerWorld(const World& world, const PlannerOptions& opt) {
  World w = world;
  if (opt.unknownStart) w.start = Pose2{};
  return w;
}
ParticleFilterOptions filterOptions(const PlannerOptions& opt) {
  ParticleFilterOptions o = opt.localization;
  // Global localization spreads the cloud over the whole carpet: more particles.
  if (opt.unknownStart) o.numParticles = std::max(o.numParticles, opt.unknownStartParticles);
  return o;
}
}  // namespace

Planner::Planner(const World& world, const PlannerOptions& opt, uint64_t seed)
    : world_(plannerWorld(world, opt)),
      opt_(opt),
      regions_(world_.placedRegions()),
      paths_(world_),
      loc_(world_, filterOptions(opt), opt.robot, seed),
      monitor_(opt.lightMonitor) {
  // Model labels equal ground-truth labels: every palette color, in palette order.
  for (const auto& c : world_.colors) models_.add(c.name, toRgb(c.display));
  models_.params.lumaVarianceFloor = opt_.lumaVarianceFloor;
  models_.params.varianceFloor = opt_.varianceFloor;
  models_.params.unknownBound = opt_.unknownBound;
  models_.params.intensitySpread = opt_.intensitySpread;
  if (opt_.unknownStart) {
    loc_.filter().relocalize();  // no belief: particles over the whole carpet
    state_.phase = PlannerPhase::Bootstrap;
  } else {
    loc_.filter().reset(world_.start, 0.02, 0.02);
  }
  learntRegion_.assign(world_.colors.size(), -1);
  labelled_.assign(world_.colors.size(), 0);
  labelledOnRegion_.assign(world_.colors.size(), 0);
  recheckRelearnt_.assign(world_.colors.size(), false);
  contradictedObject_.assign(world_.colors.size(), -1);
  pending_.resize(world_.colors.size());
  lastRefine_.assign(world_.colors.size(), -1e9);
  regionEvidence_.assign(regions_.size(), 0);
  relearnt_.assign(world_.colors.size(), false);
  for (size_t i = 0; i < world_.schedule.colors.size(); ++i) {
    ColorProgress p;
    p.name = world_.schedule.colors[i];
    p.colorIndex = world_.colorIndex(p.name);
    progress_.push_back(p);
    state_.queue.push_back(p.colorIndex);
  }
}

std::vector<bool> Planner::knownColors() const {
  std::vector<bool> k(world_.colors.size(), false);
  for (const auto& p : progress_)
    if (p.learnt) k[p.colorIndex] = true;
  return k;
}

ColorProgress& Planner::current() {
  for (auto& p : progress_)
    if (p.colorIndex == state_.colorIndex) return p;
  throw std::logic_error("planner: no current color");
}

Camera Planner::estimatedCamera(const HeadAngles& head) const {
  const auto& rc = opt_.robot;
  return Camera(rc.camera, CameraPose::fromRobot(loc_.estimate(), head, rc.head));
}

// ---------------------------------------------------------------- planning ---

double Planner::clearance() const {
  const Eigen::Matrix3d c = loc_.filter().covariance();
  const double sd = std::sqrt(std::max(0.0, c(0, 0) + c(1, 1)));
  return paths_.robotRadius() + std::min(opt_.maxUncertaintyClearance, opt_.clearanceSigmas * sd);
}

bool Planner::regionLearnable(int ri, int colorIndex, const std::vector<bool>& known) const {
  if (invariantOnly_ && !regionModeInvariant(ri)) return false;
  // Relearning a contradicted color: not from the object the pose in use got wrong.
  if (contradictedObject_[colorIndex] >= 0 && regions_[ri].objectIndex == contradictedObject_[colorIndex]) return false;
  return cp::regionLearnable(world_, regions_, ri, colorIndex, known);
}

Planner::TargetChoice Planner::bestTargetPose(int colorIndex, const Pose2& from, const std::vector<bool>& known,
                                              int onlyRegion) const {
  TargetChoice best;
  best.cost = std::numeric_limits<double>::infinity();
  bool any = false;
  for (const auto& r : regions_) any |= r.colorIndex == colorIndex && world_.objects[r.objectIndex].labelled();
  best.reason = any ? "no region of this color is learnable yet (each needs another color that is still unknown)"
                    : "the world model has no region of this color";
  const auto& rc = opt_.robot;
  const CameraIntrinsics& k = rc.camera;
  const double camHeight = rc.head.neckHeight;
  const double clear = clearance();
  const Eigen::Vector2d fromXY(from.x, from.y);
  int considered = 0;

  for (size_t ri = 0; ri < regions_.size(); ++ri) {
    if (onlyRegion >= 0 && static_cast<int>(ri) != onlyRegion) continue;
    if (!regionLearnable(static_cast<int>(ri), colorIndex, known)) continue;
    const PlacedRegion& r = regions_[ri];
    const WorldObject& obj = world_.objects[r.objectIndex];
    std::vector<std::pair<Pose2, HeadAngles>> poses;

    if (obj.kind == ObjectKind::Carpet) {
      // The ground: look down from wherever the robot stands, turned (least turn
      // first) until the carpet fills half the image. Facing a nearby wall, the
      // carpet is a thin vignetted strip at the image bottom, and a Gaussian learnt
      // from it misses most of the carpet elsewhere.
      const Eigen::Vector2d p = paths_.nearestFree(Eigen::Vector2d(from.x, from.y));
      const HeadAngles down{0, -0.75};
      Pose2 bestPose{p.x(), p.y(), from.theta};
      int bestVisible = -1;
      for (int turn : {0, 1, -1, 2, -2, 3, -3, 4}) {
        const Pose2 q{p.x(), p.y(), wrapAngle(from.theta + turn * kPi / 4)};
        const int visible =
            projectModel(world_, Camera(k, CameraPose::fromRobot(q, down, rc.head))).visibleArea(static_cast<int>(ri));
        if (visible > bestVisible) {
          bestVisible = visible;
          bestPose = q;
        }
        if (visible >= 0.5 * k.width * k.height) break;
      }
      poses.push_back({bestPose, down});
    } else {
      // Distance at which the region fills a useful part of the image: the wider
      // of 60% of the image width or 50% of its height, but never so far that it
      // is shorter than 15% of the image height.
      const double dw = k.fx() * r.width / (0.6 * k.width);
      const double dh = k.fy() * r.height / (0.5 * k.height);
      const double dmax = k.fy() * r.height / (0.15 * k.height);
      const double d = std::clamp(std::min(std::max(dw, dh), dmax), opt_.minTargetDistance, opt_.maxTargetDistance);
      std::vector<Eigen::Vector2d> dirs;
      if (r.billboard) {
        for (int a = 0; a < 16; ++a) dirs.emplace_back(std::cos(a * kPi / 8), std::sin(a * kPi / 8));
      } else {
        Eigen::Vector2d n = r.normal.head<2>().normalized();
        dirs.push_back(n);
        dirs.push_back(-n);  // regions are two-sided
      }
      for (const auto& dir : dirs)
        for (double scale : {1.0, 0.8, 1.25}) {
          double dd = std::clamp(d * scale, opt_.minTargetDistance, opt_.maxTargetDistance);
          const Eigen::Vector2d c = r.center.head<2>();
          // The camera sits ahead of the body centre: stand back by the neck and lens offsets.
          const double lens = rc.head.neckForward + rc.head.cameraForward;
          Eigen::Vector2d pos = c + dir * (dd + lens);
          // Too close to a wall or object for the estimate's uncertainty (or outside the
          // playing area): moved along the view direction, nearer first, to where it
          // keeps the clearance; else replaced by the other candidates.
          if (!paths_.free(pos, clear)) {
            bool moved = false;
            for (int k = 1; k <= 12 && !moved; ++k)
              for (double sgn : {-1.0, 1.0}) {
                const double dm = dd + sgn * 0.05 * k;
                if (dm < opt_.minTargetDistance || dm > opt_.maxTargetDistance) continue;
                if (paths_.free(c + dir * (dm + lens), clear)) {
                  dd = dm;
                  pos = c + dir * (dm + lens);
                  moved = true;
                  break;
                }
              }
            if (!moved) continue;
          }
          // A view the robot cannot walk to is no view.
          if (!paths_.connected(fromXY, pos)) continue;
          const double yaw = std::atan2(c.y() - pos.y(), c.x() - pos.x());
          const double tilt = std::atan2(r.center.z() - camHeight, dd);
          poses.push_back({Pose2{pos.x(), pos.y(), yaw}, HeadAngles{0, std::clamp(tilt, rc.tiltMin, rc.tiltMax)}});
        }
    }

    for (const auto& [pose, head] : poses) {
      ++considered;
      // Cost: motion (metres, with turning weighted as 0.25 m per radian), plus a
      // small preference for larger views. A pose whose motion alone, less the
      // largest view bonus, cannot beat the best so far is not projected at all.
      const double dist = std::hypot(pose.x - from.x, pose.y - from.y);
      const double headingToGoal = dist > 0.05 ? std::atan2(pose.y - from.y, pose.x - from.x) : pose.theta;
      const double turn =
          std::abs(wrapAngle(headingToGoal - from.theta)) + std::abs(wrapAngle(pose.theta - headingToGoal));
      const double motion = dist + 0.25 * turn;
      if (motion - opt_.viewBonus >= best.cost) continue;
      Camera cam(k, CameraPose::fromRobot(pose, head, rc.head));
      // Clutter is in the world model too: a view through a panel is no view.
      ModelProjection mp = projectModel(world_, cam, /*includeClutter=*/true);
      const int visible = mp.visibleArea(static_cast<int>(ri));
      auto poly = projectRegionPolygon(r, cam);
      if (poly.size() < 3 || visible < opt_.search.minArea) continue;
      // Unoccluded: most of the in-image polygon must be visible.
      cv::Mat full(k.height, k.width, CV_8UC1, cv::Scalar(0));
      std::vector<cv::Point> pts;
      pts.reserve(poly.size());
      for (const auto& p : poly)
        pts.emplace_back(cvRound(std::clamp(p.x, -1e4f, 1e4f)), cvRound(std::clamp(p.y, -1e4f, 1e4f)));
      cv::fillConvexPoly(full, pts, cv::Scalar(255));
      const int inImage = std::max(1, cv::countNonZero(full));
      if (visible < 0.8 * inImage && obj.kind != ObjectKind::Carpet) continue;
      // Paper's heuristic at planning time: another single-color object of the same
      // dimensions and unknown color in view would be confused with the target.
      bool ambiguous = false;
      for (size_t oj = 0; oj < world_.objects.size() && !ambiguous; ++oj) {
        const WorldObject& other = world_.objects[oj];
        if (static_cast<int>(oj) == r.objectIndex || !other.landmark()) continue;
        std::set<int> cols;
        for (const auto& reg : other.regions) cols.insert(reg.colorIndex);
        if (cols.size() != 1 || known[*cols.begin()]) continue;
        const RegionDef& od = other.regions.front();
        if (std::abs(od.width - r.width) > 0.02 || std::abs(od.height - r.height) > 0.02) continue;
        for (size_t rj = 0; rj < regions_.size(); ++rj)
          if (regions_[rj].objectIndex == static_cast<int>(oj) && mp.visibleArea(static_cast<int>(rj)) > 0.3 * visible)
            ambiguous = true;
      }
      if (ambiguous) continue;
      const double viewBonus = opt_.viewBonus * std::min(1.0, visible / (0.2 * k.width * k.height));
      const double cost = motion - viewBonus;
      if (cost < best.cost) {
        best.ok = true;
        best.region = static_cast<int>(ri);
        best.pose = pose;
        best.head = head;
        best.cost = cost;
        best.reason.clear();
      }
    }
  }
  if (!best.ok && considered > 0) best.reason = "no pose sees a learnable region of this color centred and unoccluded";
  return best;
}

int Planner::bestColorToLearn(const std::vector<int>& candidates, const Pose2& from, const std::vector<bool>& known,
                              TargetChoice* choice) const {
  int bestColor = -1;
  TargetChoice bestChoice;
  bestChoice.cost = std::numeric_limits<double>::infinity();
  for (int c : candidates) {
    TargetChoice t = bestTargetPose(c, from, known);
    if (t.ok && t.cost < bestChoice.cost) {
      bestChoice = t;
      bestColor = c;
    }
  }
  if (choice) *choice = bestChoice;
  return bestColor;
}

// ---------------------------------------------------------------- execution ---

void Planner::enter(PlannerPhase p, const std::string& event) {
  state_.phase = p;
  state_.phaseFrames = 0;
  if (!event.empty()) state_.lastEvent = event;
}

void Planner::finishColor(bool success, const std::string& why, double now) {
  ColorProgress& cp = current();
  cp.endTime = now;
  if (success) {
    // Relearning keeps the first learning's time; the episode reports its own.
    if (!state_.relearning) cp.timeToLearn = now - cp.startTime;
    cp.learnt = cp.valid = true;
    cp.gaveUp = false;
    cp.failure.clear();
    if (state_.relearning) colorRelearnt(cp.colorIndex, now);
    if (opt_.unknownStart) hypothesesAfterLearning(cp.colorIndex, state_.targetRegion);
  } else {
    cp.gaveUp = true;
    cp.failure = why;
    // Recovery: re-plan the color order - give a failed color one more turn at the end
    // (not one that has no view at all: another turn cannot help it).
    const bool noView = why.rfind(kNoView, 0) == 0;
    if (opt_.recovery && !noView && std::find(requeued_.begin(), requeued_.end(), cp.colorIndex) == requeued_.end()) {
      requeued_.push_back(cp.colorIndex);
      state_.queue.push_back(cp.colorIndex);
      ++state_.recoveries;
    }
  }
  state_.queue.erase(std::find(state_.queue.begin(), state_.queue.end(), cp.colorIndex));
  ++state_.orderIndex;
  enter(PlannerPhase::SelectColor, (success ? "learnt " : "gave up on ") + cp.name + (why.empty() ? "" : ": " + why));
  state_.colorIndex = -1;
  state_.targetRegion = -1;
}

void Planner::rebuildMap(double now) {
  if (state_.relearning) {
    // The new light's colors where they claim a cell; the old map elsewhere, for the
    // colors not relearnt yet (localization still needs them).
    color::buildColorMap(work_, workMap_);
    clearBackground(work_, workMap_);
    color::overlayMap(workMap_, oldMap_, relearnt_, map_);
    color::ColorModelSet strict = work_;
    strict.params.unknownBound = std::min(opt_.searchBlockBound, work_.params.unknownBound);
    color::ColorMap strictMap;
    color::buildColorMap(strict, strictMap);
    color::overlayMap(strictMap, oldBlockMap_, relearnt_, blockMap_);
    state_.lastMapUpdate = now;
    mapBuilt_ = true;
    return;
  }
  color::buildColorMap(models_, map_);
  clearBackground(models_, map_);
  // A stricter map marks the pixels the target search must not enter: the
  // learnt map's wider bound would otherwise let known colors claim the edges of
  // a still-unknown region and fragment it.
  // It keeps the single-view Gaussians (no intensity ray): the ray generalises a known
  // color to other light, and would let it claim a differently lit unknown region too.
  color::ColorModelSet strict = models_;
  strict.params.unknownBound = std::min(opt_.searchBlockBound, models_.params.unknownBound);
  strict.params.intensitySpread = 0;
  color::buildColorMap(strict, blockMap_);
  state_.lastMapUpdate = now;
  mapBuilt_ = true;
}

cv::Mat Planner::expectedMask(const HeadAngles& head, cv::Mat* all) const {
  ModelProjection mp = projectModel(world_, estimatedCamera(head));
  if (all) *all = mp.regionIds;
  const PlacedRegion& r = regions_[state_.targetRegion];
  cv::Mat m = targetMask(mp);
  if (world_.objects[r.objectIndex].kind == ObjectKind::Carpet || !opt_.recovery) return m;
  const cv::Point shift = knownPartShift(mp);
  if (shift == cv::Point(0, 0)) return m;
  cv::Mat moved;
  const cv::Mat T = (cv::Mat_<double>(2, 3) << 1, 0, shift.x, 0, 1, shift.y);
  cv::warpAffine(m, moved, T, m.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  return moved;
}

cv::Mat Planner::targetMask(const ModelProjection& mp) const {
  const PlacedRegion& r = regions_[state_.targetRegion];
  if (world_.objects[r.objectIndex].kind == ObjectKind::Carpet) return mp.maskOfColor(r.colorIndex);
  // Other regions of the same object and color (a goal's panels) belong to the same target.
  cv::Mat m(mp.regionIds.size(), CV_8UC1, cv::Scalar(0));
  for (size_t i = 0; i < regions_.size(); ++i)
    if (regions_[i].objectIndex == r.objectIndex && regions_[i].colorIndex == r.colorIndex)
      m.setTo(255, mp.maskOfRegion(static_cast<int>(i)));
  return m;
}

cv::Point Planner::knownPartShift(const ModelProjection& mp) const {
  // Recovery: a part of the target's object in an already known color (a beacon's
  // other band) is where the segmentation says it is, whatever the heading error;
  // the target region sits next to it as the model says. The expected mask moves
  // with the part's offset, so a bearing error does not push the region out of the
  // search radius.
  const PlacedRegion& r = regions_[state_.targetRegion];
  if (loc_.lastSegmentation().empty()) return {0, 0};
  const std::vector<bool> known = knownColors();
  int anchor = -1, anchorArea = 0;
  for (size_t i = 0; i < regions_.size(); ++i) {
    const PlacedRegion& o = regions_[i];
    if (o.objectIndex != r.objectIndex || o.colorIndex == r.colorIndex || !known[o.colorIndex]) continue;
    const int a = mp.visibleArea(static_cast<int>(i));
    if (a > anchorArea) {
      anchor = static_cast<int>(i);
      anchorArea = a;
    }
  }
  if (anchor < 0 || anchorArea < opt_.search.minArea / 2) return {0, 0};
  const cv::Rect eb = cv::boundingRect(mp.maskOfRegion(anchor));
  const color::Label want = static_cast<color::Label>(regions_[anchor].colorIndex + 1);
  auto agree = [](double a, double b) { return std::min(a, b) / std::max(a, b); };
  const cv::Point ec(eb.x + eb.width / 2, eb.y + eb.height / 2);
  cv::Point best(0, 0);
  double bestDist = std::numeric_limits<double>::infinity();
  for (const color::Region& g : color::findRegions(loc_.lastSegmentation())) {
    if (g.label != want) continue;
    // The same part: about its expected size, within a third of the image sideways
    // and a quarter vertically (a larger offset is another object of that color).
    if (agree(g.width, eb.width) * agree(g.height, eb.height) < 0.4) continue;
    const cv::Point d(g.x + g.width / 2 - ec.x, g.y + g.height / 2 - ec.y);
    if (std::abs(d.x) > loc_.lastSegmentation().cols / 3 || std::abs(d.y) > loc_.lastSegmentation().rows / 4) continue;
    const double dist = std::hypot(d.x, d.y);
    if (dist < bestDist) {
      bestDist = dist;
      best = d;
    }
  }
  return best;
}

WalkCommand Planner::walk(const Pose2& est) {
  // While walking, look ahead and slightly down and sweep the head: lines,
  // goals and beacons for localization.
  FollowResult f =
      followPath(state_.path, state_.waypoint, est, state_.targetPose.theta, opt_.robot, opt_.arriveDistance);
  WalkCommand cmd = f.command;
  const bool near = std::hypot(state_.targetPose.x - est.x, state_.targetPose.y - est.y) < 0.3;
  cmd.headTarget = near ? state_.targetHead : HeadAngles{0.5 * std::sin(lastTime_ * 1.4), -0.25};
  return cmd;
}

bool Planner::wantsImage() const {
  switch (state_.phase) {
    case PlannerPhase::Walk:
      return state_.phaseFrames % opt_.walkVisionEvery == opt_.walkVisionEvery - 1;
    case PlannerPhase::Settle:
      return state_.phaseFrames + 1 >= opt_.settleFrames;
    case PlannerPhase::Rotate:
    case PlannerPhase::Relocalize:
    case PlannerPhase::Bootstrap:
      return state_.phaseFrames % 3 == 2;
    case PlannerPhase::Watch:
      return state_.watchLooking || state_.watchRegion < 0 ||
             state_.phaseFrames % opt_.walkVisionEvery == opt_.walkVisionEvery - 1;
    case PlannerPhase::SelectColor:  // a one-frame decision on the current estimate
    case PlannerPhase::PlanTarget:
    case PlannerPhase::Done:
      return false;
    default:
      return true;
  }
}

WalkCommand Planner::step(const Frame& frame) {
  lastTime_ = frame.timestamp;
  ++state_.phaseFrames;
  // RotationAngle counts the in-place search rotation only, not turns made while walking.
  if (state_.phase == PlannerPhase::Rotate) state_.rotation += std::abs(frame.odometry.dtheta);
  const std::vector<bool> known = knownColors();
  loc_.step(frame, map_, known);
  // The stricter map only bounds the target search (Search, Learn, Validate).
  if (!frame.image.empty() && (state_.phase == PlannerPhase::Search || state_.phase == PlannerPhase::Learn ||
                               state_.phase == PlannerPhase::Validate))
    color::segment(blockMap_, frame.image, lastBlock_);
  const std::vector<bool> turnKnown = learningKnown();
  const Tick t{frame, frame.timestamp, loc_.estimate(), turnKnown, !frame.image.empty()};
  // The no-view verdict has the first frame to itself, so its event reaches the plan.
  if (state_.phase == PlannerPhase::Bootstrap) return bootstrapStep(t);
  if (!noViewChecked_ && reportNoView(t.now, opt_.unknownStart ? t.est : world_.start)) return t.hold();
  observeKnownRegions(t);
  observeBackground(t);
  if (opt_.unknownStart && t.haveImage) countLabelPrecision(t);
  if (!boot_.hypotheses.empty() && t.haveImage) scoreHypotheses(t);
  endOfTurnTest(t.now);
  if (checkLost(t)) return relocalize(t);

  switch (state_.phase) {
    case PlannerPhase::SelectColor:
      return selectColor(t) ? planTarget(t) : t.hold();
    case PlannerPhase::PlanTarget:
      return planTarget(t);
    case PlannerPhase::Walk:
      return walkToTarget(t);
    case PlannerPhase::Settle:
      return settle(t);
    case PlannerPhase::Search:
      return search(t);
    case PlannerPhase::Learn:
      return learn(t);
    case PlannerPhase::Validate:
      return validate(t);
    case PlannerPhase::Rotate:
      return rotate(t);
    case PlannerPhase::Relocalize:
      return relocalize(t);
    case PlannerPhase::Watch:
      return watch(t);
    case PlannerPhase::Bootstrap:
    case PlannerPhase::Done:
      break;
  }
  return t.hold();
}

WalkCommand Planner::Tick::hold() const {
  WalkCommand cmd;
  cmd.headTarget = frame.head;
  return cmd;
}

WalkCommand Planner::Tick::look(const HeadAngles& head) const {
  WalkCommand cmd;
  cmd.headTarget = head;
  return cmd;
}

void Planner::noteBlocked() {
  loc_.filter().notifyBlocked();
  state_.blockedPending = true;
}

bool Planner::landmarksKnown(const std::vector<bool>& known) const {
  // A goal of a known color or a beacon whose bands are known can be recognized.
  for (const auto& o : world_.objects) {
    if (o.kind != ObjectKind::Goal && o.kind != ObjectKind::Beacon) continue;
    bool all = !o.regions.empty();
    for (const auto& r : o.regions)
      all =
          all && (known[r.colorIndex] || (o.kind == ObjectKind::Beacon && world_.colors[r.colorIndex].name == "white"));
    if (all) return true;
  }
  return false;
}

bool Planner::checkLost(const Tick& t) {
  const bool blocked = state_.blockedPending;
  state_.blockedPending = false;
  if (!opt_.recovery || t.now < state_.relocalizeBlockedUntil) return false;
  switch (state_.phase) {
    case PlannerPhase::SelectColor:
    case PlannerPhase::PlanTarget:
    case PlannerPhase::Walk:
    case PlannerPhase::Settle:
    case PlannerPhase::Search:
    case PlannerPhase::Rotate:
    case PlannerPhase::Watch:
      break;
    default:
      return false;  // learning stands still; Relocalize already runs
  }
  const ParticleFilter& pf = loc_.filter();
  // Without a known landmark nothing can confirm or correct the pose: carry on.
  const bool lost = pf.lost() && landmarksKnown(t.known);
  // A contact soon after an episode (pinned at an object while turning away) starts no new one.
  const bool contact = blocked && landmarksKnown(t.known) && t.now >= state_.relocalizeEnd + opt_.relocalizeCooldown;
  if (!lost && !contact) return false;
  ++state_.recoveries;
  startRelocalize(t.now, lost ? "lost (" + pf.lostReason() + ")" : "blocked by something solid");
  return true;
}

void Planner::startRelocalize(double now, const std::string& why) {
  state_.relocalizeStart = now;
  ++state_.relocalizations;
  state_.path.clear();
  enter(PlannerPhase::Relocalize, why + ": re-localizing before re-planning");
}

WalkCommand Planner::relocalize(const Tick& t) {
  // Stand and scan with the head for known landmarks; after a full scan without
  // success also turn slowly, so landmarks behind come into view.
  const double elapsed = t.now - state_.relocalizeStart;
  const ParticleFilter& pf = loc_.filter();
  const bool done = !pf.lost() && !pf.suspect() && state_.phaseFrames > 1;
  if (done || elapsed >= opt_.relocalizeTimeout) {
    if (!done) state_.relocalizeBlockedUntil = t.now + opt_.relocalizeCooldown;
    state_.relocalizeEnd = t.now;
    if (state_.colorIndex >= 0) {
      // The turn's clock stood still, up to the turn's own limit in all.
      const double credit = std::min(elapsed, std::max(0.0, state_.timeLimit - state_.relocalizeCredit));
      state_.colorStartTime += credit;
      state_.relocalizeCredit += credit;
      enter(PlannerPhase::PlanTarget, std::string(done ? "re-localized" : "re-localization gave up") + " after " +
                                          std::to_string(elapsed).substr(0, 4) + " s: re-planning");
      state_.phaseFrames = 2;  // a fresh target choice from the new estimate
    } else {
      enter(PlannerPhase::SelectColor, done ? "re-localized" : "re-localization gave up");
    }
    return t.hold();
  }
  WalkCommand cmd = t.look(HeadAngles{1.4 * std::sin(1.6 * elapsed), -0.2});
  if (elapsed > 4.0) cmd.turn = 0.5;
  return cmd;
}

bool Planner::reportNoView(double now, const Pose2& from) {
  // A color with no legal view even once every other color is known can never be
  // learnt: it fails now, not after its time limit, and is not re-queued.
  noViewChecked_ = true;
  const std::vector<bool> all(world_.colors.size(), true);
  const std::vector<int> queue = state_.queue;
  std::string event;
  for (int c : queue) {
    const TargetChoice tc = bestTargetPose(c, from, all);
    if (tc.ok) continue;
    state_.colorIndex = c;
    ColorProgress& p = current();
    ++p.attempts;
    if (p.startTime < 0) p.startTime = now;
    finishColor(false, kNoView + tc.reason, now);
    event += (event.empty() ? "" : "; ") + state_.lastEvent;
  }
  if (!event.empty()) state_.lastEvent = event;
  return !event.empty();
}

void Planner::endOfTurnTest(double now) {
  // Algorithm 1's end of a color's turn: Time[Color] and Ang_th.
  if (state_.colorIndex < 0 || state_.phase == PlannerPhase::Learn || state_.phase == PlannerPhase::Validate) return;
  if (now - state_.colorStartTime >= state_.timeLimit) {
    finishColor(false, "time limit of " + std::to_string(static_cast<int>(state_.timeLimit)) + " s reached", now);
  } else if (state_.rotation >= world_.schedule.rotationThreshold &&
             (state_.phase == PlannerPhase::Rotate || state_.phase == PlannerPhase::Search)) {
    finishColor(false, "rotation threshold reached without finding the region", now);
  }
}

bool Planner::selectColor(const Tick& t) {
  const double now = t.now;
  // Unknown start: before each choice, a color whose labels contradict the pose in use is forgotten.
  if (opt_.unknownStart && forgetContradictedColors(now)) return false;
  if (state_.queue.empty()) {
    invariantOnly_ = false;
    endOfQueue(now);
    return false;
  }
  TargetChoice choice;
  // Unknown start: while the modes are unsettled, a color is learnt where every mode agrees on
  // it, if any such region is learnable; else under the chosen mode (relabelled on a switch).
  invariantOnly_ = modesUnsettled();
  int c = bestColorToLearn(state_.queue, t.est, t.known, &choice);
  if (c < 0 && invariantOnly_) {
    invariantOnly_ = false;
    c = bestColorToLearn(state_.queue, t.est, t.known, &choice);
  }
  if (c < 0) {
    // Nothing learnable right now: the first queued color takes its turn and fails with a reason.
    state_.colorIndex = state_.queue.front();
    ColorProgress& p = current();
    ++p.attempts;
    if (p.startTime < 0) p.startTime = now;
    TargetChoice tp = bestTargetPose(state_.colorIndex, t.est, t.known);
    finishColor(false, tp.reason, now);
    return false;
  }
  state_.colorIndex = c;
  ColorProgress& p = current();
  ++p.attempts;
  if (p.startTime < 0) p.startTime = now;
  state_.colorStartTime = now;
  state_.relocalizeCredit = 0;
  for (size_t i = 0; i < world_.schedule.colors.size(); ++i)
    if (world_.colorIndex(world_.schedule.colors[i]) == c) state_.timeLimit = world_.schedule.timeLimit[i];
  state_.rotation = 0;
  state_.searchFailures = 0;
  state_.contextRejections = 0;
  state_.validationRetries = 0;
  state_.learnCount = 0;
  state_.targetRegion = choice.region;
  state_.targetPose = choice.pose;
  state_.targetHead = choice.head;
  enter(PlannerPhase::PlanTarget, "next color: " + p.name);
  return true;
}

WalkCommand Planner::planTarget(const Tick& t) {
  const Pose2& est = t.est;
  if (state_.phaseFrames > 1 || state_.targetRegion < 0) {
    // Re-planning (after slippage or recovery): keep the color, re-choose the pose from here.
    TargetChoice tp = bestTargetPose(state_.colorIndex, est, t.known);
    if (!tp.ok) {
      finishColor(false, tp.reason, t.now);
      return t.hold();
    }
    state_.targetRegion = tp.region;
    state_.targetPose = tp.pose;
    state_.targetHead = tp.head;
  }
  state_.path = planPath(est);
  state_.waypoint = 0;
  if (state_.path.empty()) {
    finishColor(false, "no collision-free path to the target pose", t.now);
    return t.hold();
  }
  enter(PlannerPhase::Walk, "walking " + std::to_string(paths_.pathLength(state_.path)).substr(0, 4) + " m to view " +
                                world_.objects[regions_[state_.targetRegion].objectIndex].id);
  return walk(est);
}

std::vector<Eigen::Vector2d> Planner::planPath(const Pose2& est) const {
  // Clear of solid things by the radius plus a few sigma of the estimate; the radius
  // alone when that closes every way (a narrow gap, a view pose near a wall).
  const Eigen::Vector2d a(est.x, est.y), b(state_.targetPose.x, state_.targetPose.y);
  auto path = paths_.plan(a, b, clearance());
  return path.empty() ? paths_.plan(a, b) : path;
}

WalkCommand Planner::walkToTarget(const Tick& t) {
  const Pose2& est = t.est;
  const double dist = std::hypot(state_.targetPose.x - est.x, state_.targetPose.y - est.y);
  const double e = std::abs(wrapAngle(state_.targetPose.theta - est.theta));
  if (dist < opt_.arriveDistance && e < opt_.arriveAngle) {
    enter(PlannerPhase::Settle, "arrived at target pose");
    return t.look(state_.targetHead);
  }
  // Monitored execution: re-plan every 3 s of walking so corrected estimates take effect.
  if (state_.phaseFrames % 90 == 0) {
    auto np = planPath(est);
    if (!np.empty()) {
      state_.path = np;
      state_.waypoint = 0;
    }
  }
  return walk(est);
}

WalkCommand Planner::settle(const Tick& t) {
  if (state_.phaseFrames >= opt_.settleFrames) enter(PlannerPhase::Search, "");
  return t.look(state_.targetHead);
}

TargetSearchOptions Planner::searchOptions() const {
  // Recovery widens the search after each failure.
  TargetSearchOptions so = opt_.search;
  if (opt_.recovery && state_.searchFailures > 0) so.searchRadius *= 1.0 + 0.5 * std::min(state_.searchFailures, 4);
  return so;
}

cv::Mat Planner::blockingOthers() const {
  // Pixels already labelled with the color being learnt are candidates, not obstacles.
  cv::Mat others = lastBlock_.clone();
  others.setTo(0, lastBlock_ == state_.colorIndex + 1);
  return others;
}

WalkCommand Planner::search(const Tick& t) {
  if (!t.haveImage) return t.look(state_.targetHead);
  lastExpected_ = expectedMask(t.frame.head);
  state_.candidate = findTargetRegion(t.frame.image, lastBlock_, lastExpected_, searchOptions());
  if (!opt_.debugDir.empty()) dumpSearch(t.frame);
  if (state_.candidate.found && opt_.contextShare > 0) {
    const ContextAgreement ca = contextAgreement(t);
    if (ca.pixels >= opt_.contextMinPixels && ca.share() < opt_.contextShare) {
      const std::string why = "the learnt colors around the candidate are not where the model puts them (" +
                              std::to_string(static_cast<int>(std::lround(100 * ca.share()))) + "% of " +
                              std::to_string(ca.pixels) + " px agree)";
      state_.candidate = CandidateRegion{};
      state_.candidate.reason = why;
      // Once, it is a failed search like any other. Again in the same turn, the estimate
      // is confidently wrong (a right pose would show those colors), and widening the
      // cloud around it has not helped: search the whole carpet.
      if (++state_.contextRejections > 1 && opt_.recovery && landmarksKnown(t.known) &&
          t.now >= state_.relocalizeBlockedUntil) {
        ++state_.searchFailures;
        ++state_.recoveries;
        loc_.filter().relocalize();
        startRelocalize(t.now, why);
        return t.look(state_.targetHead);
      }
    }
  }
  if (state_.candidate.found) {
    enter(PlannerPhase::Learn,
          "target region found (score " + std::to_string(state_.candidate.score).substr(0, 4) + ")");
    state_.learnCount = 0;
    state_.lastMapUpdate = t.now;  // UpdateColorMap runs every mapUpdateInterval from here
    learnFrame(t.frame, t.now);
  } else {
    ++state_.searchFailures;
    if (opt_.recovery && state_.searchFailures == 2) {
      // Recovery 1: re-localize - widen the particle cloud so the landmarks
      // already known can pull the estimate back after slippage.
      loc_.filter().reset(loc_.estimate(), 0.30, 0.40);
      loc_.filter().notifySuspect();  // the next landmarks that disagree make it lost at once
      ++state_.recoveries;
      // Failed searches are a divergence signal of their own: a robot moved to where it
      // faces no known landmark sees nothing that could make the filter lost, and its
      // search-rotate-turn-back loop keeps it facing that way. Scan for known landmarks
      // (Relocalize) until they confirm or correct the estimate, then re-plan.
      if (landmarksKnown(t.known) && t.now >= state_.relocalizeBlockedUntil) {
        startRelocalize(t.now, "two searches failed");
        return t.look(state_.targetHead);
      }
    }
    state_.rotateTarget = state_.rotation + opt_.rotateStep;
    enter(PlannerPhase::Rotate, "target region not found: " + state_.candidate.reason);
  }
  return t.look(state_.targetHead);
}

WalkCommand Planner::learn(const Tick& t) {
  // Sweep the head a little between learning frames: the region then crosses
  // different parts of the image, so the Gaussian also sees the vignetted
  // corners instead of one fixed patch.
  static constexpr double kSweep[] = {0.0, 0.12, -0.12, 0.06, -0.06, 0.0};
  WalkCommand cmd = t.look(state_.targetHead);
  if (opt_.learnHeadSweep) cmd.headTarget.pan += kSweep[(state_.learnCount + 1) % 6];
  if (!t.haveImage) return cmd;
  // Track the region on each new frame (the robot stands still, the image jitters).
  lastExpected_ = expectedMask(t.frame.head);
  state_.candidate = findTargetRegion(t.frame.image, blockingOthers(), lastExpected_, opt_.search);
  learnFrame(t.frame, t.now);
  return cmd;
}

WalkCommand Planner::validate(const Tick& t) {
  if (!t.haveImage) return t.look(state_.targetHead);
  // Valid(): the region expected for the color - re-found on this frame as
  // in TargetRegionFound, so a small localization offset does not fail it -
  // must come out mostly in the learnt color.
  lastExpected_ = expectedMask(t.frame.head);
  CandidateRegion again = findTargetRegion(t.frame.image, blockingOthers(), lastExpected_, searchOptions());
  cv::Mat core;
  cv::erode(again.found ? again.mask : lastExpected_, core, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  if (cv::countNonZero(core) == 0) core = again.found ? again.mask : lastExpected_;
  const color::Label label = static_cast<color::Label>(state_.colorIndex + 1);
  color::ColorModelSet& set = learnSet();
  bool ok =
      set.at(label).stats.count() > 0 && color::isValid(learnMap(), t.frame.image, core, label, opt_.validFraction);
  // Unknown start: a model alike another learnt color's was learnt from that color's surface
  // (the region was not where the mode in use put it); it is not kept.
  const int alike = ok && opt_.unknownStart ? learntAlike(set, state_.colorIndex) : -1;
  ok = ok && alike < 0;
  const std::string why = alike < 0 ? "the expected region is not labelled with the learnt color"
                                    : "the learnt model is alike " + world_.colors[alike].name +
                                          "'s: learnt from a surface of that color, not where the mode in use "
                                          "puts the region";
  if (ok) {
    set.at(label).valid = true;
    finishColor(true, "", t.now);
  } else {
    // RemoveFromMap: disable the color, forget its statistics, rebuild both maps.
    set.at(label).enabled = false;
    set.at(label).valid = false;
    set.at(label).stats = color::GaussStats();
    rebuildMap(t.now);
    if (state_.validationRetries < opt_.maxValidationRetries) {
      ++state_.validationRetries;
      enter(PlannerPhase::Search, alike < 0 ? "Valid() failed: removed from the map, searching again"
                                            : "Valid() failed: " + why + "; removed from the map, searching again");
    } else {
      finishColor(false, "Valid() failed: " + why, t.now);
    }
  }
  return t.look(state_.targetHead);
}

WalkCommand Planner::rotate(const Tick& t) {
  // Rotate in place: slippage may have put the robot off target.
  const Pose2& est = t.est;
  WalkCommand cmd = t.look(HeadAngles{0, std::max(state_.targetHead.tilt, -0.35)});
  cmd.turn = 0.8;
  if (state_.rotation < state_.rotateTarget) return cmd;
  const double off = std::hypot(state_.targetPose.x - est.x, state_.targetPose.y - est.y);
  if (opt_.recovery && off > 2 * opt_.arriveDistance) {
    // Recovery 2: the estimate says we are off target - go back to the pose with the known view.
    ++state_.recoveries;
    enter(PlannerPhase::PlanTarget, "off target by " + std::to_string(off).substr(0, 4) + " m: re-planning");
    state_.phaseFrames = 2;  // forces a fresh target choice from the current estimate
    return cmd;
  }
  // Turn back towards the target heading before searching again.
  state_.path = {Eigen::Vector2d(est.x, est.y)};
  state_.waypoint = 0;
  if (std::abs(wrapAngle(state_.targetPose.theta - est.theta)) < opt_.arriveAngle * 2 || !opt_.recovery) {
    enter(PlannerPhase::Settle, "");
  } else {
    state_.path = {Eigen::Vector2d(state_.targetPose.x, state_.targetPose.y)};
    enter(PlannerPhase::Walk, "turning back to the target heading");
  }
  return cmd;
}

void Planner::learnFrame(const Frame& frame, double now) {
  ColorProgress& p = current();
  if (state_.candidate.found) {
    color::LearnResult lr = color::learnGaussParams(learnSet(), static_cast<color::Label>(state_.colorIndex + 1),
                                                    frame.image, state_.candidate.mask, opt_.learn);
    p.pixelsAccepted += lr.accepted;
    p.pixelsCandidate += lr.candidate;
    ++p.framesUsed;
  }
  ++state_.learnCount;
  if (now - state_.lastMapUpdate >= opt_.mapUpdateInterval) rebuildMap(now);
  if (state_.learnCount >= opt_.learnFrames) {
    learnSet().at(static_cast<color::Label>(state_.colorIndex + 1)).enabled = true;
    rebuildMap(now);
    enter(PlannerPhase::Validate, "learnt Gaussian from " + std::to_string(p.pixelsAccepted) + " pixels");
  }
}

void Planner::dumpSearch(const Frame& frame) {
  // Debug aid: the frame with the expected region (magenta) and the best candidate box (yellow), 3x.
  cv::Mat bgr = color::ycbcrToBgr(frame.image), over = bgr.clone(), big;
  over.setTo(cv::Scalar(255, 0, 255), lastExpected_);
  cv::addWeighted(bgr, 0.6, over, 0.4, 0, over);
  cv::rectangle(over, state_.candidate.box, cv::Scalar(0, 255, 255));
  cv::resize(over, big, cv::Size(), 3, 3, cv::INTER_NEAREST);
  char name[96];
  std::snprintf(name, sizeof name, "/search_%06.2f_%s.png", frame.timestamp,
                state_.colorIndex >= 0 ? world_.colors[state_.colorIndex].name.c_str() : "none");
  color::writeImageFile(opt_.debugDir + name, big);
}

std::string Planner::stateJson(double time) const {
  nlohmann::json j;
  const Pose2 e = loc_.estimate();
  j["t"] = time;
  j["phase"] = toString(state_.phase);
  j["color"] = state_.colorIndex >= 0 ? world_.colors[state_.colorIndex].name : "";
  j["i"] = state_.orderIndex;
  j["estimate"] = {e.x, e.y, e.theta};
  if (state_.targetRegion >= 0) {
    j["target_region"] = state_.targetRegion;
    j["target_object"] = world_.objects[regions_[state_.targetRegion].objectIndex].id;
    j["target_pose"] = {state_.targetPose.x, state_.targetPose.y, state_.targetPose.theta};
    j["target_head"] = {state_.targetHead.pan, state_.targetHead.tilt};
  }
  nlohmann::json path = nlohmann::json::array();
  for (const auto& p : state_.path) path.push_back({p.x(), p.y()});
  j["path"] = path;
  j["time_in_color"] = state_.colorIndex >= 0 ? time - state_.colorStartTime : 0.0;
  j["time_limit"] = state_.timeLimit;
  j["rotation"] = state_.rotation;
  j["search_failures"] = state_.searchFailures;
  j["recoveries"] = state_.recoveries;
  j["relocalizations"] = state_.relocalizations;
  j["lost"] = loc_.filter().lost();
  // Beyond the paper: refinement and relearning, so a replay can be checked against them.
  j["refine_updates"] = state_.refineUpdates;
  j["refine_refused"] = state_.refineRefused;
  if (!refineLog_.empty() && refineLog_.back().t == time) {
    const RefineUpdate& u = refineLog_.back();
    j["refine"] = {{"color", u.color}, {"pixels", u.pixels}, {"accepted", u.accepted},
                   {"why", u.why},     {"mean", u.mean},     {"var", u.var}};
  }
  if (state_.relearning) j["relearning"] = true;
  j["light_alarms"] = relearns_.size();
  if (state_.candidate.area > 0) {
    const auto& b = state_.candidate.box;
    const auto& x = state_.candidate.expectedBox;
    j["candidate"] = {{"found", state_.candidate.found},
                      {"score", state_.candidate.score},
                      {"box", {b.x, b.y, b.width, b.height}},
                      {"expected_box", {x.x, x.y, x.width, x.height}}};
  }
  if (opt_.unknownStart) {
    // Unknown start (issue 13): the bootstrap's progress and the hypotheses still open.
    nlohmann::json b = {{"stage", boot_.stage}, {"fix_at", boot_.fixAt}, {"symmetric", boot_.symmetric}};
    int alive = 0;
    for (const auto& h : boot_.hypotheses) alive += h.alive;
    b["hypotheses"] = alive;
    b["mode_switches"] = boot_.switches.size();
    if (!boot_.switches.empty() && boot_.switches.back().t == time) {
      const ModeSwitch& m = boot_.switches.back();
      b["switch"] = {{"why", m.why}, {"relabelled", m.relabelled}, {"relearnt", m.relearnt}};
    }
    j["unknown_start"] = b;
  }
  j["event"] = state_.lastEvent;
  return j.dump();
}

}  // namespace cp
