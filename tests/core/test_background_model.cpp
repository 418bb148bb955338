// Background evidence (beyond the paper): what the world model shows as nothing
// modelled is sampled, and the learnt map leaves unknown the cells where that
// background is denser than the color the Gaussians give them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "chromaplan/color/background_model.hpp"
#include "chromaplan/perception/known_regions.hpp"
#include "chromaplan/robot/robot.hpp"
#include "chromaplan/run/learning_run.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/stream/log_source.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/world_generator.hpp"

namespace {

cv::Mat uniformImage(int rows, int cols, cv::Vec3b ycbcr) {
  return cv::Mat(rows, cols, CV_8UC3, cv::Scalar(ycbcr[0], ycbcr[1], ycbcr[2]));
}

// A white learnt from bright pixels, with the planner's intensity ray: its Gaussian
// reaches down the grey axis, where a room floor lies.
cp::color::ColorModelSet whiteSet(double varY = 30, double varC = 4) {
  cp::color::ColorModelSet set;
  set.params.intensitySpread = 0.15;
  set.params.lumaVarianceFloor = 64;
  const cp::color::Label w = set.add("white", {255, 255, 255});
  set.at(w).stats = cp::color::GaussStats::fromMoments(5000, {200, 128, 128}, {varY, varC, varC});
  return set;
}

}  // namespace

TEST(BackgroundModel, DensityIsNormalisedOverColorSpace) {
  cp::color::BackgroundModel bg;
  const cv::Mat img = uniformImage(40, 50, {90, 120, 133});
  bg.add(img, cv::Mat(img.size(), CV_8UC1, cv::Scalar(255)), 1);
  EXPECT_EQ(bg.pixels(), 2000u);
  EXPECT_EQ(bg.count(90 >> 3, 120 >> 3, 133 >> 3), 2000u);
  double sum = 0;
  constexpr int n = cp::color::BackgroundModel::kBins;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) sum += bg.density(a, b, c) * 512.0;
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_NEAR(bg.density(11, 15, 16), 1.0 / 512, 1e-12);  // every pixel in one bin of 8^3 code values
  EXPECT_EQ(bg.density(12, 15, 16), 0.0);
  // Masked-out pixels and the stride count nothing.
  cp::color::BackgroundModel strided;
  strided.add(img, cv::Mat(img.size(), CV_8UC1, cv::Scalar(255)), 2);
  EXPECT_EQ(strided.pixels(), 20u * 25u);
  bg.clear();
  EXPECT_EQ(bg.pixels(), 0u);
  EXPECT_EQ(bg.density(11, 15, 16), 0.0);
}

TEST(BackgroundModel, ClearsTheGreyFloorFromWhiteButKeepsWhitesCore) {
  const cp::color::ColorModelSet set = whiteSet();
  cp::color::ColorMap map;
  cp::color::buildColorMap(set, map);
  // The grey room floor is "white seen darker": the Gaussian alone labels it white.
  ASSERT_EQ(map.lookup(120, 128, 128), 1);
  ASSERT_EQ(map.lookup(200, 128, 128), 1);

  cp::color::BackgroundModel bg;
  const cv::Mat floor = uniformImage(100, 100, {120, 128, 128});
  bg.add(floor, cv::Mat(floor.size(), CV_8UC1, cv::Scalar(255)), 1);
  cp::color::BackgroundOptions opt;
  cp::color::ColorMap cleared = map;
  const int64_t n = cp::color::clearBackgroundCells(set, bg, opt, cleared);
  EXPECT_GT(n, 0);
  EXPECT_EQ(cleared.lookup(120, 128, 128), 0);  // the floor is background now
  EXPECT_EQ(cleared.lookup(200, 128, 128), 1);  // white's own pixels stay white
  EXPECT_EQ(cleared.lookup(150, 128, 128), 1);  // no background sampled there

  // Too few background pixels: a spiky density would cut holes, so nothing changes.
  opt.minPixels = bg.pixels() + 1;
  cp::color::ColorMap untouched = map;
  EXPECT_EQ(cp::color::clearBackgroundCells(set, bg, opt, untouched), 0);
  EXPECT_TRUE(untouched == map);
}

TEST(BackgroundSamples, AreNeverALabelledColorInTheRenderedTruth) {
  // Generated worlds (not the bundled ones): the robot at its start, looking at several
  // headings. Every sampled pixel must be ground-truth background; with an uncertain
  // estimate the sample shrinks.
  int sampled = 0;
  for (int index = 0; index < 3; ++index) {
    const cp::World w = cp::generateWorld(52041, index).world;
    const cp::RobotConfig rc;
    cp::SimulatorConfig sc;
    const cp::CameraSimulator sim(w, w.illuminations.front(), sc);
    for (double turn = 0; turn < 6.28; turn += 0.785) {
      const cp::Pose2 pose{w.start.x, w.start.y, w.start.theta + turn};
      const cp::HeadAngles head{0, -0.15};
      const cp::PoseUncertainty sure{pose, 0, 0, 0}, unsure{pose, 0.03, 0.03, 0.03};
      const cv::Mat m = cp::backgroundSamples(w, rc.camera, rc.head, head, sure);
      const cv::Mat u = cp::backgroundSamples(w, rc.camera, rc.head, head, unsure);
      if (m.empty()) continue;
      EXPECT_LE(u.empty() ? 0 : cv::countNonZero(u), cv::countNonZero(m));
      const cp::Camera cam(rc.camera, cp::CameraPose::fromRobot(pose, head, rc.head));
      cv::Mat ycc, labels;
      sim.render(cam, cp::CameraMotion{}, 7 + index, ycc, &labels);
      const int n = cv::countNonZero(m);
      const int labelled = cv::countNonZero(labels & m);
      EXPECT_EQ(labelled, 0) << "world " << index << " turn " << turn << ": " << labelled << " of " << n
                             << " sampled pixels are a labelled color";
      sampled += n;
    }
  }
  EXPECT_GT(sampled, 2000);  // the room beyond the walls is in view from some heading
}

TEST(BackgroundModel, NeverClearsTheCoreOfAColorAsItWasSeen) {
  // Background sampled on white itself (a frame taken at a wrong pose): the cells of
  // white's single-view cluster stay white; only its ray's reach may go. A broad white,
  // so that the background is denser than white even at white's mean.
  const cp::color::ColorModelSet set = whiteSet(400, 25);
  cp::color::ColorMap map;
  cp::color::buildColorMap(set, map);
  cp::color::BackgroundModel bg;
  for (int y : {200, 150}) {
    const cv::Mat img = uniformImage(100, 100, {static_cast<uint8_t>(y), 128, 128});
    bg.add(img, cv::Mat(img.size(), CV_8UC1, cv::Scalar(255)), 1);
  }
  cp::color::BackgroundOptions opt;
  cp::color::ColorMap kept = map;
  cp::color::clearBackgroundCells(set, bg, opt, kept);
  EXPECT_EQ(kept.lookup(200, 128, 128), 1);  // within 2 sd of the seen Gaussian
  EXPECT_EQ(kept.lookup(150, 128, 128), 0);  // 2.5 sd below it: the ray's reach
  opt.protectBound = 0;
  cp::color::ColorMap unprotected = map;
  cp::color::clearBackgroundCells(set, bg, opt, unprotected);
  EXPECT_EQ(unprotected.lookup(200, 128, 128), 0);
}

TEST(BackgroundModel, APlannedRunsMapIsItsGaussiansMapWithCellsCleared) {
  // The option end to end on a generated world (not a bundled one): the run's final map is
  // the map of its own learnt Gaussians with some cells left unknown, never relabelled.
  // (Whether every color is still learnt is measured by eval, not asserted here: on this
  // world yellow is not found with the model on; docs/results/README.md.)
  const cp::World w = cp::generateWorld(52041, 1).world;
  cp::LearnRunOptions on;
  on.sim.seed = 7;
  on.planner.backgroundModel = true;
  const cp::LearnRunResult r = cp::runLearning(w, on);
  cp::color::ColorMap plain;
  cp::color::buildColorMap(r.models, plain);
  int64_t cleared = 0, relabelled = 0;
  for (size_t c = 0; c < cp::color::ColorMap::kCells; ++c) {
    const uint8_t got = r.map.data()[c], gauss = plain.data()[c];
    cleared += got == 0 && gauss != 0;
    relabelled += got != 0 && got != gauss;
  }
  EXPECT_GT(cleared, 0) << "the background model cleared nothing";
  EXPECT_EQ(relabelled, 0);
  cp::LearnRunOptions off = on;
  off.planner.backgroundModel = false;
  const cp::LearnRunResult o = cp::runLearning(w, off);
  cp::color::ColorMap plainOff;
  cp::color::buildColorMap(o.models, plainOff);
  EXPECT_TRUE(o.map == plainOff) << "without the model the map is its Gaussians' map";
}

// Whether the model was on is part of what a replay needs: a run records it in the log's
// metadata either way, a replay follows the log (a log without the key was made with it
// off, the default before session 13), and an ill-formed value is an error naming the log.
TEST(BackgroundModel, TheLogSaysWhetherItWasOnAndTheReplayFollowsIt) {
  const cp::World w = cp::generateWorld(52041, 1).world;
  const std::filesystem::path dir = std::filesystem::path(CHROMAPLAN_TEST_BINARY_DIR) / "tmp_background_log";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (bool on : {true, false}) {
    cp::LearnRunOptions opt;
    opt.sim.seed = 7;
    opt.maxRobotTime = 20;
    opt.planner.backgroundModel = on;
    opt.logPath = (dir / (on ? "on.cplog" : "off.cplog")).string();
    const cp::LearnRunResult live = cp::runLearning(w, opt);
    const cp::RunLogMetadata meta = cp::LogSource(opt.logPath).metadata();
    ASSERT_TRUE(meta.extra.contains("background_model"));
    EXPECT_EQ(cp::loggedRunSettings(meta, opt.logPath).backgroundModel, on);
    cp::ReplayOptions ro;
    ro.planner.backgroundModel = !on;  // the log, not the caller's default, decides
    const cp::LearnRunResult again = cp::replayLearning(w, opt.logPath, ro);
    EXPECT_TRUE(live.map == again.map) << (on ? "on" : "off");
  }
  cp::RunLogMetadata m;
  EXPECT_FALSE(cp::loggedRunSettings(m, "x.cplog").backgroundModel);
  for (const char* bad : {"", "yes", "1", "ON"}) {
    m.extra["background_model"] = bad;
    try {
      cp::loggedRunSettings(m, "x.cplog");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const cp::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("x.cplog: metadata: bad background_model"), std::string::npos) << e.what();
    }
  }
}
