// The model projection (geometry only) agrees with the camera simulator's
// ground-truth labels (rendered pixels) for the same camera.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

cp::World defaultWorld() {
  return cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  const int inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
  return uni == 0 ? 1.0 : static_cast<double>(inter) / uni;
}

struct View {
  cp::Camera cam;
  cv::Mat labels;
  cp::ModelProjection mp;
};

View view(const cp::World& w, const cp::Pose2& pose, const cp::HeadAngles& head) {
  View v;
  v.cam = cp::Camera(cp::CameraIntrinsics{}, cp::CameraPose::fromRobot(pose, head, cp::HeadGeometry{}));
  cp::CameraSimulator sim(w, w.illuminations.front());
  cv::Mat ycc;
  sim.render(v.cam, cp::CameraMotion{}, 3, ycc, &v.labels);
  v.mp = cp::projectModel(w, v.cam);
  return v;
}

void expectColorIou(const cp::World& w, const View& v, const std::string& color, double minIou, int minPixels) {
  const int ci = w.colorIndex(color);
  const cv::Mat truth = v.labels == ci + 1;
  const cv::Mat pred = v.mp.maskOfColor(ci);
  const double j = iou(truth, pred);
  std::printf("  %-7s truth %5d px, projected %5d px, IoU %.3f\n", color.c_str(), cv::countNonZero(truth),
              cv::countNonZero(pred), j);
  EXPECT_GE(cv::countNonZero(truth), minPixels) << color << " should be in view";
  EXPECT_GE(j, minIou) << color;
}

TEST(ModelProjection, GoalMaskMatchesTheRenderersLabels) {
  const cp::World w = defaultWorld();
  for (const auto& [pose, head] :
       std::vector<std::pair<cp::Pose2, cp::HeadAngles>>{{{1.0, 0.0, 0.0}, {0.0, -0.05}},
                                                         {{1.3, 0.5, -20 * kDeg}, {0.1, -0.1}},
                                                         {{-1.1, -0.3, 175 * kDeg}, {0.0, 0.0}}}) {
    SCOPED_TRACE("pose " + std::to_string(pose.x) + "," + std::to_string(pose.y));
    const View v = view(w, pose, head);
    const std::string goal = pose.x > 0 ? "yellow" : "blue";
    expectColorIou(w, v, goal, 0.9, 800);
    // Region by region: the goal's regions together equal its color mask here.
    const int oi = [&] {
      for (size_t i = 0; i < w.objects.size(); ++i)
        if (w.objects[i].id == "goal_" + goal) return static_cast<int>(i);
      return -1;
    }();
    cv::Mat regions(v.labels.size(), CV_8UC1, cv::Scalar(0));
    for (size_t i = 0; i < v.mp.regions.size(); ++i)
      if (v.mp.regions[i].objectIndex == oi) regions |= v.mp.maskOfRegion(static_cast<int>(i));
    EXPECT_GE(iou(regions, v.labels == w.colorIndex(goal) + 1), 0.9);
    // Visible areas add up to the region masks.
    for (size_t i = 0; i < v.mp.regions.size(); ++i)
      EXPECT_EQ(v.mp.visibleArea(static_cast<int>(i)), cv::countNonZero(v.mp.maskOfRegion(static_cast<int>(i))));
  }
}

TEST(ModelProjection, CarpetAndBeaconMatchTheRenderersLabels) {
  const cp::World w = defaultWorld();
  // Looking down at the carpet near the centre.
  {
    const View v = view(w, {0.3, -0.2, 0.4}, {0.0, -0.75});
    expectColorIou(w, v, "green", 0.9, 10000);
  }
  // A two-band beacon (billboards) from 0.6 m.
  {
    const View v = view(w, {1.1, 1.0, 90 * kDeg}, {0.0, 0.05});
    expectColorIou(w, v, "pink", 0.8, 150);
    expectColorIou(w, v, "yellow", 0.8, 150);
  }
}

TEST(ModelProjection, RegionPolygonIsEmptyBehindTheCameraAndHorizonMaskIsBelowTheHorizon) {
  const cp::World w = defaultWorld();
  const auto regions = w.placedRegions();
  // Facing away from the yellow goal: its polygon is behind the camera.
  const cp::Camera away(cp::CameraIntrinsics{},
                        cp::CameraPose::fromRobot({1.0, 0.0, 180 * kDeg}, {0, 0}, cp::HeadGeometry{}));
  const cp::ModelProjection mp = cp::projectModel(w, away);
  for (size_t i = 0; i < regions.size(); ++i)
    if (w.objects[regions[i].objectIndex].id == "goal_yellow") {
      EXPECT_TRUE(cp::projectRegionPolygon(regions[i], away).empty());
      EXPECT_EQ(mp.visibleArea(static_cast<int>(i)), 0);
    }
  // Level camera: the horizon is near the middle row; the bottom row is below it, the top row is not.
  const cp::Camera level(cp::CameraIntrinsics{}, cp::CameraPose::fromEuler({0, 0, 0.2}, 0, 0, 0));
  const cv::Mat below = cp::belowHorizonMask(level);
  EXPECT_EQ(cv::countNonZero(below.row(below.rows - 1)), below.cols);
  EXPECT_EQ(cv::countNonZero(below.row(0)), 0);
  const double frac = cv::countNonZero(below) / static_cast<double>(below.total());
  EXPECT_NEAR(frac, 0.5, 0.05);
}

}  // namespace
