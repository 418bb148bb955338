// Static-camera mode end to end: simulator frames from a fixed camera, written
// as BGR PNGs, learnt by the real `chromaplan learn --camera DIR --camera-pose`.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/run/run_outputs.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/world/world_io.hpp"
#include "cli_test_support.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

std::string worldPath() {
  return std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json";
}

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / "tmp_planner_static" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

using Result = cp::test::CliResult;
using cp::test::slurp;

Result run(const fs::path& dir, const std::string& args) {
  return cp::test::runCli(args, dir);
}

struct StaticPose {
  double x, y, z, yawDeg, pitchDeg, rollDeg;
  std::string arg() const {
    char b[160];
    std::snprintf(b, sizeof b, "%g,%g,%g,%g,%g,%g", x, y, z, yawDeg, pitchDeg, rollDeg);
    return b;
  }
};

// Renders `n` frames (different noise each) from the fixed pose into dir as BGR PNGs.
// Returns the ground-truth labels of the first frame.
cv::Mat writeFrames(const cp::World& w, const StaticPose& p, const fs::path& dir, int n) {
  const cp::Camera cam(
      cp::CameraIntrinsics{},
      cp::CameraPose::fromEuler(Eigen::Vector3d(p.x, p.y, p.z), p.yawDeg * kDeg, p.pitchDeg * kDeg, p.rollDeg * kDeg));
  cp::CameraSimulator sim(w, w.illuminations.front());
  cv::Mat first;
  for (int i = 0; i < n; ++i) {
    cv::Mat ycc, labels;
    sim.render(cam, cp::CameraMotion{}, 1000 + static_cast<uint64_t>(i), ycc, &labels);
    if (i == 0) first = labels.clone();
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03d.png", i);
    EXPECT_TRUE(cv::imwrite((dir / name).string(), cp::color::ycbcrToBgr(ycc)));
  }
  return first;
}

// Renders 10 frames from `pose`, runs `chromaplan learn --camera` on them and checks
// that every color in `visible` is learnt and the others are not, per summary.json.
void learnFromFixedCamera(const std::string& name, const StaticPose& pose, const std::vector<std::string>& visible,
                          const std::vector<std::string>& absent) {
  const cp::World w = cp::loadWorld(worldPath());
  const fs::path base = scratch(name);
  const fs::path frames = base / "frames", out = base / "out";
  fs::create_directories(frames);
  const cv::Mat labels = writeFrames(w, pose, frames, 10);
  for (const auto& c : visible)
    ASSERT_GT(cv::countNonZero(labels == w.colorIndex(c) + 1), 150) << "construction: " << c << " not in view";

  const Result r = run(base, "learn '" + worldPath() + "' --camera '" + frames.string() + "' --camera-pose " +
                                 pose.arg() + " --out '" + out.string() + "'");
  std::printf("%s%s", r.out.c_str(), r.err.c_str());
  ASSERT_TRUE(r.code == 0 || r.code == 1) << "exit " << r.code << ": " << r.err;
  ASSERT_TRUE(fs::exists(out / "summary.json")) << r.err;
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(s.value("mode", ""), "static-camera");
  EXPECT_EQ(s.value("frames_read", 0), 10);
  for (const auto& c : visible) {
    ASSERT_TRUE(s["colors"].contains(c)) << c;
    EXPECT_TRUE(s["colors"][c].value("learnt", false)) << c << ": " << s["colors"][c].value("note", "");
  }
  // Colors not in view are not learnt, with a note saying why.
  for (const auto& c : absent) {
    ASSERT_TRUE(s["colors"].contains(c)) << c;
    EXPECT_FALSE(s["colors"][c].value("learnt", true)) << c;
    EXPECT_FALSE(s["colors"][c].value("note", "").empty()) << c;
  }
  if (!absent.empty()) {
    EXPECT_EQ(r.code, 1) << "some colors are not visible, so not every color is learnt";
  }
  for (const std::string& f : cp::colorMapExportFiles()) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "run.cplog")) << "no log in camera mode";
}

// Beside the yellow goal, looking along the north wall: carpet, goal and an unoccluded wall.
TEST(StaticCamera, CliLearnsTheColorsAFixedCameraSees) {
  learnFromFixedCamera("wall_view", StaticPose{1.4, 0.9, 0.30, -10.0, -10.0, 0.0}, {"green", "yellow", "white"},
                       {"blue", "pink"});
}

// KNOWN BUG (reported to the lead, test kept failing on purpose): from the field
// centre looking at the yellow goal, slightly downward, the white wall is in view
// on both sides of the goal, but the goal splits it into two disconnected strips.
// learnStatic scores each strip against the whole wall's expected box, and the
// shift penalty (centre offset >> searchRadius) rejects every candidate
// ("best candidate scores 0.02 < 0.40"), so white is never learnt.
TEST(StaticCamera, FromTheFieldCentreLearnsTheWallBehindTheGoal) {
  learnFromFixedCamera("centre_view", StaticPose{0.0, 0.0, 0.30, 0.0, -6.0, 0.0}, {"green", "yellow", "white"},
                       {"blue", "pink"});
}

TEST(StaticCamera, BadCameraInputIsAnInputErrorAndCreatesNothing) {
  const fs::path base = scratch("bad");
  const fs::path out = base / "out";
  const Result r = run(base, "learn '" + worldPath() + "' --camera '" + (base / "no_such_dir").string() +
                                 "' --camera-pose 0,0,0.3,0,-8,0 --out '" + out.string() + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const Result r2 = run(base, "learn '" + worldPath() + "' --camera '" + base.string() +
                                  "' --camera-pose 0,0,0.3,0,-8 --out '" + out.string() + "'");
  EXPECT_EQ(r2.code, 2) << "camera-pose needs six numbers";
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
