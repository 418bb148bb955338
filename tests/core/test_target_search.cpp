// TargetRegionFound on rendered frames: at a target pose the region is found
// with a good score; with the expected mask moved far away, or with the
// region's pixels already known, it is not.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>

#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/perception/target_search.hpp"
#include "chromaplan/plan/planner.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

cp::World defaultWorld() {
  return cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

struct Scene {
  cv::Mat ycc, labels, expected;
  int colorIndex = -1;
};

// Renders the view from the planner's target pose for `color` and the planner's
// expected mask (every region of the target object with that color).
Scene sceneAtTargetPose(const cp::World& w, const std::string& color, const std::vector<bool>& known) {
  cp::PlannerOptions opt;
  cp::Planner p(w, opt, 1);
  Scene s;
  s.colorIndex = w.colorIndex(color);
  const auto t = p.bestTargetPose(s.colorIndex, w.start, known);
  EXPECT_TRUE(t.ok) << t.reason;
  const cp::Camera cam(opt.robot.camera, cp::CameraPose::fromRobot(t.pose, t.head, opt.robot.head));
  cp::CameraSimulator sim(w, w.illuminations.front());
  sim.render(cam, cp::CameraMotion{}, 11, s.ycc, &s.labels);
  const cp::ModelProjection mp = cp::projectModel(w, cam);
  s.expected = cv::Mat(s.ycc.size(), CV_8UC1, cv::Scalar(0));
  const int obj = mp.regions[t.region].objectIndex;
  for (size_t i = 0; i < mp.regions.size(); ++i)
    if (mp.regions[i].objectIndex == obj && mp.regions[i].colorIndex == s.colorIndex)
      s.expected |= mp.maskOfRegion(static_cast<int>(i));
  return s;
}

cv::Mat shifted(const cv::Mat& m, int dx, int dy) {
  cv::Mat out;
  const cv::Mat T = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
  cv::warpAffine(m, out, T, m.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

void expectFoundAndMovedNotFound(const cp::World& w, const std::string& color, const std::vector<bool>& known,
                                 const cv::Mat& knownLabels) {
  SCOPED_TRACE(color);
  const Scene s = sceneAtTargetPose(w, color, known);
  const cv::Mat kl = knownLabels.empty() ? cv::Mat(s.ycc.size(), CV_8UC1, cv::Scalar(0)) : knownLabels;
  const cp::TargetSearchOptions opt;
  const cp::CandidateRegion c = cp::findTargetRegion(s.ycc, kl, s.expected, opt);
  std::printf("  %-6s expected %d px, found=%d score %.3f area %d\n", color.c_str(), c.expectedArea, c.found, c.score,
              c.area);
  ASSERT_TRUE(c.found) << c.reason;
  EXPECT_GE(c.score, opt.minScore);
  EXPECT_LE(c.score, 1.0);
  ASSERT_FALSE(c.mask.empty());
  // The pixels to learn from are the target color (ground truth), and none are known pixels.
  const cv::Mat truth = s.labels == s.colorIndex + 1;
  const int n = cv::countNonZero(c.mask), good = cv::countNonZero(c.mask & truth);
  EXPECT_GE(n, opt.minArea / 2);
  EXPECT_GE(good, 0.95 * n) << good << " of " << n << " mask pixels are " << color;
  EXPECT_EQ(cv::countNonZero(c.mask & (kl != 0)), 0);
  EXPECT_EQ(c.expectedArea, cv::countNonZero(s.expected));

  // Moved far away (onto other surfaces): not found.
  for (const auto& [dx, dy] : std::vector<std::pair<int, int>>{{-95, 55}, {95, 55}, {0, -70}}) {
    const cv::Mat moved = shifted(s.expected, dx, dy);
    if (cv::countNonZero(moved) < opt.minArea) continue;
    const cp::CandidateRegion m = cp::findTargetRegion(s.ycc, kl, moved, opt);
    EXPECT_FALSE(m.found) << "moved by (" << dx << "," << dy << "): score " << m.score;
    EXPECT_FALSE(m.reason.empty());
  }
  // The region's own pixels already labelled known: it is never entered.
  cv::Mat allKnown = kl.clone();
  allKnown.setTo(1, truth);
  const cp::CandidateRegion k = cp::findTargetRegion(s.ycc, allKnown, s.expected, opt);
  EXPECT_FALSE(k.found) << "score " << k.score;
  // An expected region below minArea is rejected outright.
  cv::Mat tiny(s.ycc.size(), CV_8UC1, cv::Scalar(0));
  tiny(cv::Rect(100, 70, 4, 4)).setTo(255);
  EXPECT_FALSE(cp::findTargetRegion(s.ycc, kl, tiny, opt).found);
}

TEST(TargetSearch, FindsTheGoalAtItsTargetPoseAndNotWhenTheMaskIsMoved) {
  const cp::World w = defaultWorld();
  const std::vector<bool> none(w.colors.size(), false);
  expectFoundAndMovedNotFound(w, "yellow", none, {});
  expectFoundAndMovedNotFound(w, "blue", none, {});
}

TEST(TargetSearch, FindsAWallWithTheCarpetKnown) {
  const cp::World w = defaultWorld();
  std::vector<bool> known(w.colors.size(), false);
  known[w.colorIndex("green")] = true;
  // Known labels: what a perfect green map would segment.
  const Scene s = sceneAtTargetPose(w, "white", known);
  cv::Mat kl(s.labels.size(), CV_8UC1, cv::Scalar(0));
  kl.setTo(1, s.labels == w.colorIndex("green") + 1);
  expectFoundAndMovedNotFound(w, "white", known, kl);
}

TEST(TargetSearch, ScoreIsOneForAPerfectMatchAndFallsWithShiftAndSize) {
  const cv::Rect eb(50, 40, 60, 30);
  const int ea = 60 * 30;
  EXPECT_NEAR(cp::scoreCandidate(eb, ea, eb, ea, 24), 1.0, 1e-9);
  const double shifted = cp::scoreCandidate(cv::Rect(80, 40, 60, 30), ea, eb, ea, 24);
  const double farther = cp::scoreCandidate(cv::Rect(120, 40, 60, 30), ea, eb, ea, 24);
  EXPECT_LT(shifted, 1.0);
  EXPECT_LT(farther, shifted);
  EXPECT_LT(cp::scoreCandidate(cv::Rect(50, 40, 120, 60), 120 * 60, eb, ea, 24), 0.75);
  EXPECT_LT(cp::scoreCandidate(eb, ea / 4, eb, ea, 24), 0.75);
  EXPECT_EQ(cp::scoreCandidate(cv::Rect(), 0, eb, ea, 24), 0.0);
}

}  // namespace

// A narrow region seen off its expected place by less than the (widened) search
// radius, beside the expected box, is found: the expected row is seeded out to the
// radius, not only at the 3x3 corners of it.
TEST(TargetSearch, FindsANarrowRegionShiftedSidewaysWithinTheSearchRadius) {
  cv::Mat ycc(160, 208, CV_8UC3, cv::Scalar(120, 128, 128));  // plain grey backdrop
  const cv::Rect band(104 + 32, 70, 14, 20);                  // the region, 32 px right of centre
  ycc(band).setTo(cv::Scalar(90, 170, 110));
  cv::Mat expected(ycc.size(), CV_8UC1, cv::Scalar(0));
  expected(cv::Rect(104 - 8, 70, 16, 20)).setTo(255);  // where the model puts it
  const cv::Mat none(ycc.size(), CV_8UC1, cv::Scalar(0));
  cp::TargetSearchOptions opt;
  opt.searchRadius = 60;  // the recovery's widened search
  const cp::CandidateRegion c = cp::findTargetRegion(ycc, none, expected, opt);
  ASSERT_TRUE(c.found) << c.reason;
  EXPECT_EQ(c.box & band, c.box);  // inside the region (smoothing softens its edge pixels)
  EXPECT_GE(c.box.area(), 0.7 * band.area());
  // With the default radius the same shift is too far.
  EXPECT_FALSE(cp::findTargetRegion(ycc, none, expected, cp::TargetSearchOptions{}).found);
}

// A split expected mask is matched against its largest 8-connected part, the one
// OpenCV's labelling picks (the lowest label on a tie of areas).
TEST(TargetSearch, SplitExpectedMaskIsMatchedAgainstItsLargestPart) {
  const cv::Mat ycc(160, 208, CV_8UC3, cv::Scalar(120, 128, 128));
  const cv::Mat none(ycc.size(), CV_8UC1, cv::Scalar(0));
  auto largest = [](const cv::Mat& mask, int* area) {
    cv::Mat cc, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, cc, stats, centroids, 8, CV_32S);
    int best = 1;
    for (int k = 2; k < n; ++k)
      if (stats.at<int>(k, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = k;
    *area = stats.at<int>(best, cv::CC_STAT_AREA);
    return cv::boundingRect(cc == best);
  };
  cv::Mat split(ycc.size(), CV_8UC1, cv::Scalar(0));
  split(cv::Rect(20, 30, 30, 20)).setTo(255);   // 600 px ...
  split(cv::Rect(50, 50, 10, 10)).setTo(255);   // ... and 100 touching it diagonally: one part
  split(cv::Rect(120, 20, 40, 16)).setTo(255);  // 640 px, the second largest
  cv::Mat tie(ycc.size(), CV_8UC1, cv::Scalar(0));
  tie(cv::Rect(150, 100, 20, 20)).setTo(255);
  tie(cv::Rect(30, 101, 20, 20)).setTo(255);  // the same area, first in raster order of rows below
  for (const cv::Mat& mask : {split, tie}) {
    int area = 0;
    const cv::Rect box = largest(mask, &area);
    const cp::CandidateRegion c = cp::findTargetRegion(ycc, none, mask, cp::TargetSearchOptions{});
    EXPECT_EQ(c.expectedArea, area);
    EXPECT_EQ(c.expectedBox, box);
  }
  int area = 0;
  EXPECT_EQ(largest(split, &area), cv::Rect(20, 30, 40, 30));
  EXPECT_EQ(area, 700);
}
