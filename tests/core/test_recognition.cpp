// Object recognition on rendered frames: the simulator's ground-truth label
// images (perfect segmentations) are the input labels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "chromaplan/localization/localization.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

cp::World defaultWorld() {
  return cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

int objectIndex(const cp::World& w, const std::string& id) {
  for (size_t i = 0; i < w.objects.size(); ++i)
    if (w.objects[i].id == id) return static_cast<int>(i);
  return -1;
}

struct Frame {
  cv::Mat labels;
  cp::Camera robotCam;
};

Frame render(const cp::World& renderWorld, const cp::Pose2& pose, const cp::HeadAngles& head, uint64_t seed = 1) {
  cp::SimulatorConfig cfg;
  cp::CameraSimulator sim(renderWorld, renderWorld.illuminations.front(), cfg);
  const cp::HeadGeometry geo;
  const cp::Camera cam(cp::CameraIntrinsics{}, cp::CameraPose::fromRobot(pose, head, geo));
  cv::Mat ycc;
  Frame f;
  sim.render(cam, cp::CameraMotion{}, seed, ycc, &f.labels);
  f.robotCam = cp::Camera(cp::CameraIntrinsics{}, cp::CameraPose::fromRobot(cp::Pose2{0, 0, 0}, head, geo));
  return f;
}

std::vector<bool> allKnown(const cp::World& w) {
  return std::vector<bool>(w.colors.size(), true);
}

const cp::LandmarkObservation* find(const cp::Observations& o, int objectIndex) {
  for (const auto& l : o.landmarks)
    if (l.objectIndex == objectIndex) return &l;
  return nullptr;
}

void expectMatches(const cp::World& w, const cp::Pose2& pose, const cp::LandmarkObservation& o, int obj) {
  double b, d;
  cp::ParticleFilter::predictLandmark(cp::landmarkPoint(w, obj), pose, &b, &d);
  const double eb = std::abs(cp::wrapAngle(o.bearing - b)) / kDeg;
  const double ed = std::abs(o.distance - d) / d;
  std::printf("  %-20s pose (%.2f %.2f %.0fdeg): bearing err %.2f deg, distance %.3f vs %.3f (%.1f%%), sd %.3f\n",
              w.objects[obj].id.c_str(), pose.x, pose.y, pose.theta / kDeg, eb, o.distance, d, 100 * ed,
              o.sigmaDistance);
  EXPECT_LT(eb, 3.0);
  EXPECT_LT(ed, 0.15);
  // The error is within a few of the reported sigmas.
  EXPECT_LT(std::abs(o.distance - d), 3 * o.sigmaDistance + 0.02);
}

}  // namespace

TEST(Recognition, YellowGoalFromSeveralPoses) {
  const cp::World w = defaultWorld();
  const int goal = objectIndex(w, "goal_yellow");
  ASSERT_GE(goal, 0);
  const cp::Pose2 poses[] = {{1.0, 0.0, 0.0}, {0.0, 0.3, -0.1}, {1.4, -0.5, 0.35}, {-0.5, -0.4, 0.05}};
  for (const auto& p : poses) {
    const Eigen::Vector2d lm = cp::landmarkPoint(w, goal);
    const double toGoal = std::atan2(lm.y() - p.y, lm.x() - p.x) - p.theta;
    const Frame f = render(w, p, cp::HeadAngles{cp::wrapAngle(toGoal), 0.0});
    const cp::Observations o = cp::recognizeObjects(w, allKnown(w), f.labels, f.robotCam);
    const auto* g = find(o, goal);
    ASSERT_NE(g, nullptr) << "pose " << p.x << "," << p.y;
    EXPECT_EQ(g->kind, cp::ObjectKind::Goal);
    expectMatches(w, p, *g, goal);
  }
}

TEST(Recognition, BlueGoalAndBeacons) {
  const cp::World w = defaultWorld();
  struct Case {
    std::string id;
    cp::Pose2 pose;
  } cases[] = {{"goal_blue", {-1.0, 0.2, 3.0}},
               {"beacon_pink_yellow", {0.5, 0.9, 0.9}},
               {"beacon_yellow_pink", {0.3, -0.8, -0.7}},
               {"beacon_pink_blue", {-0.2, 0.6, 2.3}},
               {"beacon_blue_pink", {-1.6, -0.6, -1.2}}};
  for (const auto& c : cases) {
    const int obj = objectIndex(w, c.id);
    ASSERT_GE(obj, 0);
    const Eigen::Vector2d lm = cp::landmarkPoint(w, obj);
    const double to = std::atan2(lm.y() - c.pose.y, lm.x() - c.pose.x) - c.pose.theta;
    const Frame f = render(w, c.pose, cp::HeadAngles{cp::wrapAngle(to), 0.0});
    const cp::Observations o = cp::recognizeObjects(w, allKnown(w), f.labels, f.robotCam);
    const auto* l = find(o, obj);
    ASSERT_NE(l, nullptr) << c.id;
    expectMatches(w, c.pose, *l, obj);
    // No other beacon is reported at the same place with another identity.
    for (const auto& other : o.landmarks) {
      if (other.kind == cp::ObjectKind::Beacon && other.objectIndex != obj) {
        EXPECT_GT(std::abs(cp::wrapAngle(other.bearing - l->bearing)), 5 * kDeg) << c.id;
      }
    }
  }
}

TEST(Recognition, UnknownColorIsNotDetected) {
  const cp::World w = defaultWorld();
  const int goal = objectIndex(w, "goal_yellow");
  const cp::Pose2 p{1.0, 0.0, 0.0};
  const Frame f = render(w, p, {});
  std::vector<bool> known = allKnown(w);
  ASSERT_NE(find(cp::recognizeObjects(w, known, f.labels, f.robotCam), goal), nullptr);
  known[w.colorIndex("yellow")] = false;
  const cp::Observations o = cp::recognizeObjects(w, known, f.labels, f.robotCam);
  EXPECT_EQ(find(o, goal), nullptr);
  for (const auto& l : o.landmarks) {
    EXPECT_NE(l.colorIndex, w.colorIndex("yellow"));
    EXPECT_NE(l.colorIndex2, w.colorIndex("yellow"));
  }
  // Beacons need both band colors.
  const cp::Pose2 pb{0.5, 0.9, 0.9};
  const Frame fb = render(w, pb, {});
  const int beacon = objectIndex(w, "beacon_pink_yellow");
  ASSERT_NE(find(cp::recognizeObjects(w, allKnown(w), fb.labels, fb.robotCam), beacon), nullptr);
  std::vector<bool> noPink = allKnown(w);
  noPink[w.colorIndex("pink")] = false;
  EXPECT_EQ(find(cp::recognizeObjects(w, noPink, fb.labels, fb.robotCam), beacon), nullptr);
  // Lines need white and green.
  std::vector<bool> noWhite = allKnown(w);
  noWhite[w.colorIndex("white")] = false;
  EXPECT_TRUE(cp::recognizeObjects(w, noWhite, f.labels, f.robotCam).lines.points.empty());
}

TEST(Recognition, SwappedBandOrderIdentifiesTheOtherBeacon) {
  const cp::World w = defaultWorld();
  const int pinkYellow = objectIndex(w, "beacon_pink_yellow");
  const int yellowPink = objectIndex(w, "beacon_yellow_pink");
  // Render a world where the beacon at pink_yellow's place has its bands swapped.
  cp::World swapped = w;
  auto& regs = swapped.objects[pinkYellow].regions;
  ASSERT_EQ(regs.size(), 3u);
  std::swap(regs[1].color, regs[2].color);
  std::swap(regs[1].colorIndex, regs[2].colorIndex);
  const cp::Pose2 p{0.5, 0.9, 0.9};
  const Frame f = render(swapped, p, {});
  const cp::Observations o = cp::recognizeObjects(w, allKnown(w), f.labels, f.robotCam);
  EXPECT_EQ(find(o, pinkYellow), nullptr);
  const auto* l = find(o, yellowPink);
  ASSERT_NE(l, nullptr);
  // ...seen where the pink-yellow beacon stands.
  double b, d;
  cp::ParticleFilter::predictLandmark(cp::landmarkPoint(w, pinkYellow), p, &b, &d);
  EXPECT_LT(std::abs(cp::wrapAngle(l->bearing - b)), 3 * kDeg);
}

// Robot-frame ground points seen from `pose`, scored by their world-frame distance
// to a distance field (lines, or where the green ends).
struct PointTally {
  int total = 0, within = 0;  // within: closer than 5 cm
  double sum = 0;
  template <class Distance>
  void add(const cp::Pose2& pose, const std::vector<Eigen::Vector2d>& pts, Distance distance) {
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    for (const auto& q : pts) {
      const double d = distance(pose.x + c * q.x() - s * q.y(), pose.y + s * q.x() + c * q.y());
      ++total;
      within += d < 0.05;
      sum += d;
    }
  }
  void print(const char* what) const {
    std::printf("  %s: %d, within 5 cm: %.1f%%, mean distance %.1f cm\n", what, total, 100.0 * within / total,
                100 * sum / total);
  }
};

TEST(Recognition, LinePointsLieOnLines) {
  const cp::World w = defaultWorld();
  cp::ParticleFilter pf(w, {}, 1);  // for its line distance field
  const cp::Pose2 poses[] = {{-0.5, -0.4, 0.0}, {1.5, 0.9, 0.6}, {-1.8, -1.0, -2.4}, {0.2, 0.2, 1.57}};
  PointTally t;
  for (const auto& p : poses) {
    const Frame f = render(w, p, cp::HeadAngles{0.0, -0.35});
    const cp::Observations o = cp::recognizeObjects(w, allKnown(w), f.labels, f.robotCam);
    EXPECT_GE(o.lines.points.size(), 5u);
    EXPECT_LE(o.lines.points.size(), 40u);
    for (const auto& q : o.lines.points) EXPECT_LE(q.norm(), 2.0 + 1e-9);
    t.add(p, o.lines.points, [&](double x, double y) { return pf.lineDistance(x, y); });
  }
  t.print("line points");
  EXPECT_GE(t.within, 0.9 * t.total);
}

// With only green known, the carpet-edge points lie where the green ends: on the
// carpet's boundary or at the base of something standing on the floor.
TEST(Recognition, CarpetEdgePointsLieWhereTheGreenEnds) {
  const cp::World w = defaultWorld();
  cp::ParticleFilter pf(w, {}, 1);  // for its carpet-edge distance field
  std::vector<bool> greenOnly(w.colors.size(), false);
  greenOnly[w.colorIndex("green")] = true;
  const cp::Pose2 poses[] = {
      {-0.5, -0.4, 0.0}, {1.5, 0.9, 0.6}, {-1.8, -1.0, -2.4}, {0.2, 0.2, 1.57}, {-2.1, -1.3, -2.3}};
  PointTally t;
  for (const auto& p : poses) {
    const Frame f = render(w, p, cp::HeadAngles{0.0, -0.2});
    const cp::Observations o = cp::recognizeObjects(w, greenOnly, f.labels, f.robotCam);
    EXPECT_TRUE(o.lines.points.empty());  // white is unknown: no line points
    t.add(p, o.carpetEdge.points, [&](double x, double y) { return pf.carpetEdgeDistance(x, y); });
  }
  t.print("carpet-edge points");
  EXPECT_GE(t.total, 40);
  EXPECT_GE(t.within, 0.9 * t.total);
  // Once white is known the walls are lines: no carpet-edge points.
  const Frame f = render(w, poses[0], cp::HeadAngles{0.0, -0.2});
  EXPECT_TRUE(cp::recognizeObjects(w, allKnown(w), f.labels, f.robotCam).carpetEdge.points.empty());
}

TEST(Recognition, EmptyOrWrongTypeLabels) {
  const cp::World w = defaultWorld();
  const cp::Camera cam(cp::CameraIntrinsics{}, cp::CameraPose::fromRobot(cp::Pose2{}, {}, cp::HeadGeometry{}));
  EXPECT_TRUE(cp::recognizeObjects(w, allKnown(w), cv::Mat(), cam).empty());
  EXPECT_TRUE(cp::recognizeObjects(w, allKnown(w), cv::Mat::zeros(160, 208, CV_8UC1), cam).empty());
}
