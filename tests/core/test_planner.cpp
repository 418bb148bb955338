// Planner functions on constructed situations: BestColorToLearn's dependency
// rule and greedy least motion, BestTargetPose's view quality and the paper's
// same-dimension heuristic, and the end-of-turn tests (Ang_th, Time[Color])
// driven with synthetic frames. Behavioural checks only: no internal numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/plan/planner.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

using cp::kPi;

cp::World defaultWorld() {
  return cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

int objectIndex(const cp::World& w, const std::string& id) {
  for (size_t i = 0; i < w.objects.size(); ++i)
    if (w.objects[i].id == id) return static_cast<int>(i);
  ADD_FAILURE() << "no object " << id;
  return -1;
}

// Placed-region indices of one object with one color.
std::vector<int> regionsOf(const cp::World& w, const std::string& objectId, const std::string& color) {
  const auto regions = w.placedRegions();
  const int oi = objectIndex(w, objectId), ci = w.colorIndex(color);
  std::vector<int> out;
  for (size_t i = 0; i < regions.size(); ++i)
    if (regions[i].objectIndex == oi && regions[i].colorIndex == ci) out.push_back(static_cast<int>(i));
  EXPECT_FALSE(out.empty()) << objectId << " has no " << color << " region";
  return out;
}

std::vector<bool> knownSet(const cp::World& w, const std::vector<std::string>& names) {
  std::vector<bool> k(w.colors.size(), false);
  for (const auto& n : names) k.at(w.colorIndex(n)) = true;
  return k;
}

cp::Camera cameraAt(const cp::PlannerOptions& opt, const cp::Pose2& pose, const cp::HeadAngles& head) {
  return cp::Camera(opt.robot.camera, cp::CameraPose::fromRobot(pose, head, opt.robot.head));
}

int inImagePolygonArea(const std::vector<cv::Point2f>& poly, const cp::CameraIntrinsics& k) {
  if (poly.size() < 3) return 0;
  cv::Mat full(k.height, k.width, CV_8UC1, cv::Scalar(0));
  std::vector<cv::Point> pts;
  for (const auto& p : poly)
    pts.emplace_back(cvRound(std::clamp(p.x, -1e4f, 1e4f)), cvRound(std::clamp(p.y, -1e4f, 1e4f)));
  cv::fillConvexPoly(full, pts, cv::Scalar(255));
  return cv::countNonZero(full);
}

// ------------------------------------------------------ BestColorToLearn ---

TEST(PlannerSelect, ColorWhoseOnlyRegionNeedsAnotherUnknownColorIsNotChosenFirst) {
  const cp::World w = defaultWorld();
  cp::PlannerOptions opt;
  cp::Planner p(w, opt, 1);
  const int pink = w.colorIndex("pink"), green = w.colorIndex("green");
  const std::vector<bool> none(w.colors.size(), false);

  // Pink is only on two-band beacons (above a white band): it can't be learnt first.
  EXPECT_EQ(p.bestColorToLearn({pink, green}, w.start, none), green);
  EXPECT_EQ(p.bestColorToLearn({green, pink}, w.start, none), green) << "order of candidates must not matter";
  EXPECT_EQ(p.bestColorToLearn({pink}, w.start, none), -1);
  EXPECT_FALSE(p.bestTargetPose(pink, w.start, none).ok);
  EXPECT_FALSE(p.bestTargetPose(pink, w.start, none).reason.empty()) << "a failed choice says why";

  const auto regions = w.placedRegions();
  for (size_t ri = 0; ri < regions.size(); ++ri)
    if (regions[ri].colorIndex == pink) {
      EXPECT_FALSE(p.regionLearnable(static_cast<int>(ri), pink, none)) << ri;
    }

  // beacon_pink_yellow: white + yellow + pink. Pink needs both other bands known.
  const int band = regionsOf(w, "beacon_pink_yellow", "pink").front();
  const int bandBlue = regionsOf(w, "beacon_pink_blue", "pink").front();
  EXPECT_FALSE(p.regionLearnable(band, pink, knownSet(w, {"yellow"})));
  EXPECT_FALSE(p.regionLearnable(band, pink, knownSet(w, {"white"})));
  EXPECT_TRUE(p.regionLearnable(band, pink, knownSet(w, {"white", "yellow"})));
  EXPECT_FALSE(p.regionLearnable(bandBlue, pink, knownSet(w, {"white", "yellow"}))) << "needs blue, not yellow";
  EXPECT_TRUE(p.regionLearnable(bandBlue, pink, knownSet(w, {"white", "blue"})));
  // A region is never learnable for a color it does not have.
  EXPECT_FALSE(p.regionLearnable(band, green, knownSet(w, {"white", "yellow", "pink"})));
  // Once its dependencies are known, pink gets a target pose.
  EXPECT_TRUE(p.bestTargetPose(pink, w.start, knownSet(w, {"white", "yellow", "green"})).ok);
}

TEST(PlannerSelect, BordersNeedTheCarpetColorAndLinesAreNeverTargets) {
  const cp::World w = defaultWorld();
  cp::PlannerOptions opt;
  cp::Planner p(w, opt, 1);
  const int white = w.colorIndex("white");
  const std::vector<bool> none(w.colors.size(), false);
  for (const char* wall : {"wall_east", "wall_west", "wall_north", "wall_south"}) {
    const int r = regionsOf(w, wall, "white").front();
    EXPECT_FALSE(p.regionLearnable(r, white, none)) << wall << ": white on green needs green known";
    EXPECT_TRUE(p.regionLearnable(r, white, knownSet(w, {"green"}))) << wall;
  }
  for (int r : regionsOf(w, "field_lines", "white")) {
    EXPECT_FALSE(p.regionLearnable(r, white, none));
    EXPECT_FALSE(p.regionLearnable(r, white, knownSet(w, {"green"}))) << "thin flat lines are never targets";
  }
  // With nothing known white has no target; with green known it has one.
  EXPECT_FALSE(p.bestTargetPose(white, w.start, none).ok);
  EXPECT_TRUE(p.bestTargetPose(white, w.start, knownSet(w, {"green"})).ok);
  // Clutter is never a target (unlabelled).
  const int poster = w.colorIndex("orange_poster");
  const auto regions = w.placedRegions();
  for (size_t ri = 0; ri < regions.size(); ++ri)
    if (regions[ri].colorIndex == poster) {
      EXPECT_FALSE(p.regionLearnable(static_cast<int>(ri), poster, std::vector<bool>(w.colors.size(), true)));
    }
}

TEST(PlannerSelect, GreedyLeastMotionPicksTheNearerGoal) {
  const cp::World w = defaultWorld();
  cp::PlannerOptions opt;
  cp::Planner p(w, opt, 1);
  const int yellow = w.colorIndex("yellow"), blue = w.colorIndex("blue");
  const std::vector<bool> none(w.colors.size(), false);
  // Near the yellow goal (+x), whichever way the robot faces; and mirrored for blue.
  for (double th : {0.0, kPi / 2, kPi}) {
    const cp::Pose2 nearYellow{1.0, 0.2, th}, nearBlue{-1.0, -0.2, th};
    EXPECT_EQ(p.bestColorToLearn({yellow, blue}, nearYellow, none), yellow) << "theta " << th;
    EXPECT_EQ(p.bestColorToLearn({blue, yellow}, nearYellow, none), yellow) << "theta " << th;
    EXPECT_EQ(p.bestColorToLearn({yellow, blue}, nearBlue, none), blue) << "theta " << th;
    EXPECT_EQ(p.bestColorToLearn({blue, yellow}, nearBlue, none), blue) << "theta " << th;
  }
  // The choice reported matches the returned color.
  cp::Planner::TargetChoice c;
  ASSERT_EQ(p.bestColorToLearn({yellow, blue}, cp::Pose2{1.0, 0, 0}, none, &c), yellow);
  ASSERT_TRUE(c.ok);
  EXPECT_EQ(w.placedRegions()[c.region].colorIndex, yellow);
  EXPECT_NEAR(c.cost, p.bestTargetPose(yellow, cp::Pose2{1.0, 0, 0}, none).cost, 1e-9);
}

// -------------------------------------------------------- BestTargetPose ---

void expectGoodView(const cp::World& w, const cp::Planner& p, const std::string& color, const cp::Pose2& from,
                    const std::vector<bool>& known) {
  SCOPED_TRACE(color + " from (" + std::to_string(from.x) + ", " + std::to_string(from.y) + ")");
  const cp::PlannerOptions& opt = p.options();
  const cp::CameraIntrinsics& k = opt.robot.camera;
  const int ci = w.colorIndex(color);
  const cp::Planner::TargetChoice t = p.bestTargetPose(ci, from, known);
  ASSERT_TRUE(t.ok) << t.reason;
  ASSERT_GE(t.region, 0);
  const auto regions = w.placedRegions();
  const cp::PlacedRegion& r = regions.at(t.region);
  EXPECT_EQ(r.colorIndex, ci);
  EXPECT_TRUE(p.regionLearnable(t.region, ci, known));
  // Within the head's joint limits.
  EXPECT_LE(std::abs(t.head.pan), opt.robot.panLimit + 1e-9);
  EXPECT_GE(t.head.tilt, opt.robot.tiltMin - 1e-9);
  EXPECT_LE(t.head.tilt, opt.robot.tiltMax + 1e-9);

  const cp::Camera cam = cameraAt(opt, t.pose, t.head);
  const cp::ModelProjection mp = cp::projectModel(w, cam);
  const int visible = mp.visibleArea(t.region);
  const bool carpet = w.objects[r.objectIndex].kind == cp::ObjectKind::Carpet;
  if (!carpet) {
    // Centred: the region's centre projects near the image centre horizontally.
    auto c = cam.project(r.center);
    ASSERT_TRUE(c.has_value()) << "region centre behind the camera";
    EXPECT_LT(std::abs(c->x() - k.cx()), 0.15 * k.width) << "centre column " << c->x();
    EXPECT_GE(c->y(), 0.0);
    EXPECT_LT(c->y(), k.height) << "centre row";
    // Unoccluded: most of the in-image polygon is the visible surface.
    const int inImage = inImagePolygonArea(cp::projectRegionPolygon(r, cam), k);
    ASSERT_GT(inImage, 0);
    EXPECT_GE(visible, 0.8 * inImage) << "visible " << visible << " of " << inImage;
  }
  // Useful size: big enough to learn from, not wider than the image.
  EXPECT_GE(visible, opt.search.minArea);
  EXPECT_GE(visible, 0.005 * k.width * k.height) << "too small to learn from";
  if (!carpet) {
    EXPECT_LE(visible, 0.9 * k.width * k.height) << "too close: fills the frame";
    const cv::Rect box = cv::boundingRect(mp.maskOfRegion(t.region));
    EXPECT_GE(box.height, 0.08 * k.height) << "region too short in the image";
  } else {
    EXPECT_GE(visible, 0.3 * k.width * k.height) << "the carpet view should be mostly carpet";
  }
  std::printf("  %-6s region %d of %s at (%.2f %.2f %.0fdeg) tilt %.2f: %d px visible\n", color.c_str(), t.region,
              w.objects[r.objectIndex].id.c_str(), t.pose.x, t.pose.y, t.pose.theta * 180 / kPi, t.head.tilt, visible);
}

TEST(PlannerTargetPose, ChosenPoseSeesTheRegionCentredUnoccludedAndAtAUsefulSize) {
  const cp::World w = defaultWorld();
  cp::PlannerOptions opt;
  cp::Planner p(w, opt, 1);
  const std::vector<bool> none(w.colors.size(), false);
  for (const cp::Pose2& from : {w.start, cp::Pose2{1.2, 0.8, -2.0}, cp::Pose2{-1.5, -0.9, 1.0}}) {
    expectGoodView(w, p, "yellow", from, none);
    expectGoodView(w, p, "blue", from, none);
    expectGoodView(w, p, "green", from, none);
    expectGoodView(w, p, "white", from, knownSet(w, {"green"}));
    expectGoodView(w, p, "pink", from, knownSet(w, {"green", "white", "yellow", "blue"}));
  }
}

// Two goals side by side; `otherWidth` and `otherColor` make the neighbour the
// same dimensions (0.6 x 0.3) or not.
cp::World twoGoalWorld(double otherWidth) {
  const std::string json = R"({
  "name": "two-goals",
  "colors": [
    {"name": "green",  "reflectance": [0.10, 0.36, 0.12]},
    {"name": "yellow", "reflectance": [0.80, 0.68, 0.08]},
    {"name": "blue",   "reflectance": [0.06, 0.22, 0.62]}
  ],
  "learn": {"colors": ["green", "yellow", "blue"]},
  "start": {"x": -1.2, "y": 0, "theta_deg": 0},
  "objects": [
    {"id": "carpet", "kind": "carpet", "pose": {"x": 0, "y": 0},
     "regions": [{"color": "green", "tilt_deg": 90, "width": 5.1, "height": 3.6}]},
    {"id": "goal_a", "kind": "goal", "pose": {"x": 1.0, "y": 0.0, "yaw_deg": 180},
     "regions": [{"color": "yellow", "offset": [0, 0, 0.15], "width": 0.6, "height": 0.3}]},
    {"id": "goal_b", "kind": "goal", "pose": {"x": 1.0, "y": 0.70, "yaw_deg": 180},
     "regions": [{"color": "blue", "offset": [0, 0, 0.15], "width": OTHER_W, "height": 0.3}]}
  ]
})";
  std::string text = json;
  text.replace(text.find("OTHER_W"), 7, std::to_string(otherWidth));
  return cp::parseWorld(text, "two-goals");
}

struct ViewShare {
  int target = 0, other = 0;
};
ViewShare viewShare(const cp::World& w, const cp::PlannerOptions& opt, const cp::Planner::TargetChoice& t) {
  const cp::ModelProjection mp = cp::projectModel(w, cameraAt(opt, t.pose, t.head));
  ViewShare s;
  s.target = mp.visibleArea(t.region);
  s.other = cv::countNonZero(mp.maskOfColor(w.colorIndex("blue")));
  return s;
}

TEST(PlannerTargetPose, SameDimensionUnknownSingleColorObjectInViewRejectsThePose) {
  cp::PlannerOptions opt;
  const cp::World same = twoGoalWorld(0.6), different = twoGoalWorld(0.4);
  const cp::Pose2 from = same.start;
  const int yellow = same.colorIndex("yellow");
  const std::vector<bool> none(same.colors.size(), false);
  std::vector<bool> blueKnown = none;
  blueKnown[same.colorIndex("blue")] = true;

  cp::Planner ps(same, opt, 1), pd(different, opt, 1);
  const auto tDiff = pd.bestTargetPose(yellow, from, none);
  const auto tKnown = ps.bestTargetPose(yellow, from, blueKnown);
  const auto tSame = ps.bestTargetPose(yellow, from, none);
  ASSERT_TRUE(tDiff.ok) << tDiff.reason;
  ASSERT_TRUE(tKnown.ok) << tKnown.reason;
  // Precondition of the construction: without the heuristic applying (the neighbour
  // differs in size, or its color is known), the cheapest pose sees the neighbour a lot.
  const ViewShare vDiff = viewShare(different, opt, tDiff), vKnown = viewShare(same, opt, tKnown);
  std::printf("  different size: target %d px, neighbour %d px; neighbour known: %d / %d px\n", vDiff.target,
              vDiff.other, vKnown.target, vKnown.other);
  ASSERT_GT(vKnown.other, 0.3 * vKnown.target) << "construction: neighbour should be in the preferred view";
  EXPECT_GT(vDiff.other, 0) << "construction: neighbour should be in the preferred view";

  // Same dimensions and unknown: that pose is rejected; any pose chosen keeps the neighbour out.
  if (tSame.ok) {
    const ViewShare vSame = viewShare(same, opt, tSame);
    std::printf("  same size, unknown: target %d px, neighbour %d px at (%.2f %.2f)\n", vSame.target, vSame.other,
                tSame.pose.x, tSame.pose.y);
    EXPECT_LE(vSame.other, 0.3 * vSame.target);
    EXPECT_GT(tSame.cost, tKnown.cost) << "the rejected pose was the cheapest";
  } else {
    EXPECT_FALSE(tSame.reason.empty());
  }
}

// --------------------------------------------- end of turn: Ang_th / Time ---

// Drives a Planner with synthetic frames: random-noise images (nothing has a
// homogeneous color, so no target region is ever found) and odometry that
// reports exactly the commanded motion.
struct TurnEnd {
  bool ended = false;
  std::string color, failure;
  double rotationBefore = 0, rotationAtEnd = 0;  // accumulated rotation before/at the ending frame
  double elapsed = 0;                            // robot seconds of the turn
  double timeLimit = 0;
};

TurnEnd driveFirstColor(const cp::World& w, double maxSeconds) {
  cp::PlannerOptions opt;
  opt.recovery = false;
  cp::Planner p(w, opt, 7);
  const cp::CameraIntrinsics& k = opt.robot.camera;
  cv::Mat noise(k.height, k.width, CV_8UC3);
  cv::RNG rng(12345);
  rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
  const double dt = 1.0 / k.fps;
  cp::WalkCommand cmd;
  cp::Pose2 odo = w.start;
  TurnEnd out;
  int current = -1;
  double startT = 0;
  for (int i = 0; i * dt < maxSeconds; ++i) {
    cp::Frame f;
    f.index = static_cast<uint64_t>(i);
    f.timestamp = i * dt;
    if (i > 0) {
      f.odometry.dx = std::clamp(cmd.forward, -opt.robot.maxForward, opt.robot.maxForward) * dt;
      f.odometry.dy = std::clamp(cmd.sideways, -opt.robot.maxSideways, opt.robot.maxSideways) * dt;
      f.odometry.dtheta = std::clamp(cmd.turn, -opt.robot.maxTurn, opt.robot.maxTurn) * dt;
    }
    odo = cp::compose(odo, f.odometry);
    f.odometryPose = odo;
    f.head = cmd.headTarget;
    if (p.wantsImage() || i == 0) f.image = noise;
    const double rotBefore = p.state().rotation;
    cmd = p.step(f);
    const auto& s = p.state();
    if (current < 0 && s.colorIndex >= 0) {
      current = s.colorIndex;
      startT = f.timestamp;
      out.color = w.colors[current].name;
      out.timeLimit = s.timeLimit;
    }
    if (current >= 0) {
      for (const auto& pr : p.progress())
        if (pr.colorIndex == current && pr.gaveUp) {
          out.ended = true;
          out.failure = pr.failure;
          out.rotationBefore = rotBefore;
          out.rotationAtEnd = rotBefore + std::abs(f.odometry.dtheta);
          out.elapsed = f.timestamp - startT;
          EXPECT_FALSE(pr.learnt) << "noise must never be learnt as " << pr.name;
          return out;
        }
      for (const auto& pr : p.progress())
        if (pr.colorIndex == current) {
          EXPECT_FALSE(pr.learnt) << "noise must never be learnt as " << pr.name;
        }
    }
  }
  return out;
}

cp::World withSchedule(double rotationDeg, double timeLimit) {
  cp::World w = defaultWorld();
  w.schedule.rotationThreshold = rotationDeg * kPi / 180;
  for (auto& t : w.schedule.timeLimit) t = timeLimit;
  return w;
}

TEST(PlannerTurnEnd, RotationSearchEndsAtTheWorldsRotationThreshold) {
  for (double deg : {360.0, 200.0}) {
    SCOPED_TRACE("Ang_th " + std::to_string(deg) + " deg");
    const cp::World w = withSchedule(deg, 1e6);
    const double th = w.schedule.rotationThreshold;
    const TurnEnd e = driveFirstColor(w, 300);
    ASSERT_TRUE(e.ended) << "the first color's turn never ended";
    std::printf("  Ang_th %.0f deg: %s ended after %.1f s, rotation %.3f -> %.3f rad: %s\n", deg, e.color.c_str(),
                e.elapsed, e.rotationBefore, e.rotationAtEnd, e.failure.c_str());
    EXPECT_NE(e.failure.find("rotation"), std::string::npos) << e.failure;
    EXPECT_GE(e.rotationAtEnd, th - 1e-9) << "ended before Ang_th";
    EXPECT_LT(e.rotationBefore, th) << "kept searching after Ang_th was reached";
    EXPECT_LT(e.elapsed, 1e5);
  }
}

TEST(PlannerTurnEnd, TimeLimitEndsTheTurnWhenTheRotationThresholdIsHuge) {
  for (double limit : {12.0, 25.0}) {
    SCOPED_TRACE("Time[color] " + std::to_string(limit) + " s");
    const cp::World w = withSchedule(1e9, limit);
    const TurnEnd e = driveFirstColor(w, 200);
    ASSERT_TRUE(e.ended) << "the first color's turn never ended";
    std::printf("  Time %.0f s: %s ended after %.2f s (rotation %.2f rad): %s\n", limit, e.color.c_str(), e.elapsed,
                e.rotationAtEnd, e.failure.c_str());
    EXPECT_DOUBLE_EQ(e.timeLimit, limit);
    EXPECT_NE(e.failure.find("time"), std::string::npos) << e.failure;
    EXPECT_GE(e.elapsed, limit - 1e-9);
    EXPECT_LE(e.elapsed, limit + 2.0 / 30) << "the turn ran past Time[color]";
  }
}

}  // namespace

// The carpet is learnt from a view where it fills at least half the image: facing a
// wall 20 cm away (worlds/adversarial/a09) the robot turns in place first; in the
// open it keeps its heading.
TEST(PlannerTargetPose, CarpetViewTurnsAwayFromANearbyWall) {
  const cp::World w = defaultWorld();
  cp::PlannerOptions opt;
  cp::Planner p(w, opt, 1);
  const std::vector<bool> none(w.colors.size(), false);
  const int green = w.colorIndex("green");
  auto carpetShare = [&](const cp::Planner::TargetChoice& t) {
    const cp::Camera cam(opt.robot.camera, cp::CameraPose::fromRobot(t.pose, t.head, opt.robot.head));
    const cp::ModelProjection mp = cp::projectModel(w, cam);
    return cv::countNonZero(mp.maskOfColor(green)) / double(opt.robot.camera.width * opt.robot.camera.height);
  };
  const cp::Pose2 atWall{-1.6, -1.6, -kPi / 2};  // 20 cm from the south wall, facing it
  const auto t = p.bestTargetPose(green, atWall, none);
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_GT(std::abs(cp::wrapAngle(t.pose.theta - atWall.theta)), 0.5);
  EXPECT_GE(carpetShare(t), 0.5);
  const cp::Pose2 open{0.3, 0.2, 0.4};
  const auto u = p.bestTargetPose(green, open, none);
  ASSERT_TRUE(u.ok);
  EXPECT_NEAR(u.pose.theta, open.theta, 1e-9);
  EXPECT_GE(carpetShare(u), 0.5);
}
