// SimSource: determinism for a seed, closed-loop commands, and bit-identical
// replay of a recorded simulator run through RunLogWriter / LogSource.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "chromaplan/stream/log_source.hpp"
#include "chromaplan/stream/run_log.hpp"
#include "chromaplan/stream/sim_source.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/world_io.hpp"

namespace fs = std::filesystem;
using namespace cp;

namespace {

const char* kWorld = R"({
  "name": "stream-test",
  "colors": [
    {"name": "green",  "reflectance": [0.10, 0.45, 0.12]},
    {"name": "orange", "reflectance": [0.90, 0.40, 0.08]},
    {"name": "white",  "reflectance": [0.90, 0.90, 0.90]},
    {"name": "yellow", "reflectance": [0.85, 0.80, 0.10]}
  ],
  "learn": {"colors": ["orange", "yellow"]},
  "start": {"x": -0.5, "y": 0, "theta_deg": 0},
  "illumination": [{"name": "bright", "ambient": 0.6}, {"name": "dim", "ambient": 0.3, "intensity": 0.5}],
  "objects": [
    {"id": "carpet", "kind": "carpet", "pose": {"x": 0, "y": 0},
     "regions": [{"color": "green", "tilt_deg": 90, "width": 5.0, "height": 3.5}]},
    {"id": "ball", "kind": "ball", "pose": {"x": 0.3, "y": 0.0},
     "regions": [{"color": "orange", "offset": [0, 0, 0.05], "width": 0.1, "height": 0.1, "billboard": true}]},
    {"id": "goal", "kind": "goal", "pose": {"x": 1.5, "y": 0.0, "yaw_deg": 180},
     "regions": [{"color": "yellow", "offset": [0, 0, 0.15], "width": 0.6, "height": 0.3}]},
    {"id": "line", "kind": "line", "pose": {"x": 0.6, "y": 0.0},
     "regions": [{"color": "white", "offset": [0, 0, 0.001], "tilt_deg": 90, "width": 0.05, "height": 2.0}]}
  ]
})";

World testWorld() {
  return parseWorld(kWorld, "stream-test.json");
}

WalkCommand walk(int i) {
  WalkCommand c;
  c.forward = 0.15;
  c.turn = 0.4;
  c.headTarget.pan = 0.5 * std::sin(i * 0.3);
  c.headTarget.tilt = -0.3;
  return c;
}

bool sameMat(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int r = 0; r < a.rows; ++r)
    if (std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()) != 0) return false;
  return true;
}

uint64_t bits(double d) {
  uint64_t v;
  std::memcpy(&v, &d, 8);
  return v;
}

std::vector<Frame> runSim(uint64_t seed, int n, const std::string& illum = "") {
  SimSourceConfig cfg;
  cfg.seed = seed;
  cfg.illumination = illum;
  SimSource src(testWorld(), cfg);
  std::vector<Frame> out;
  for (int i = 0; i < n; ++i) {
    src.command(walk(i));
    Frame f;
    EXPECT_TRUE(src.next(f));
    out.push_back(f);
  }
  return out;
}

}  // namespace

TEST(StreamSim, FramesCarryEverything) {
  SimSource src(testWorld(), SimSourceConfig{});
  EXPECT_TRUE(src.acceptsCommands());
  EXPECT_NE(src.describe().find("stream-test"), std::string::npos);
  Frame f0, f1;
  src.command(walk(0));
  ASSERT_TRUE(src.next(f0));
  ASSERT_TRUE(src.next(f1));
  EXPECT_EQ(f0.index, 0u);
  EXPECT_EQ(f1.index, 1u);
  EXPECT_DOUBLE_EQ(f0.timestamp, 0);
  EXPECT_NEAR(f1.timestamp, 1.0 / 30, 1e-12);
  EXPECT_EQ(f0.image.type(), CV_8UC3);
  EXPECT_EQ(f0.image.cols, 208);
  EXPECT_EQ(f0.image.rows, 160);
  EXPECT_EQ(f0.labels.type(), CV_8UC1);
  EXPECT_EQ(f0.labels.size(), f0.image.size());
  ASSERT_TRUE(f0.truePose && f0.cameraPose && f1.truePose);
  EXPECT_DOUBLE_EQ(f0.truePose->x, -0.5);
  EXPECT_EQ(f0.odometry.dx, 0);
  EXPECT_NEAR(f1.odometry.dx, 0.15 / 30, 1e-9);  // odometry reports the command
  EXPECT_GT(f1.truePose->x, -0.5);
  EXPECT_EQ(src.robot().truePose().x, f1.truePose->x);
  EXPECT_EQ(src.framesProduced(), 2u);
  double minL = 255, maxL = 0;
  cv::minMaxLoc(f0.labels, &minL, &maxL);
  EXPECT_GT(maxL, 0) << "the carpet at least must be labelled";
}

TEST(StreamSim, SameSeedSameBytesDifferentSeedDifferent) {
  const auto a = runSim(7, 6), b = runSim(7, 6), c = runSim(8, 6);
  bool anyDiff = false;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(sameMat(a[i].image, b[i].image)) << "frame " << i;
    EXPECT_TRUE(sameMat(a[i].labels, b[i].labels)) << "frame " << i;
    EXPECT_EQ(bits(a[i].truePose->x), bits(b[i].truePose->x));
    EXPECT_EQ(bits(a[i].truePose->theta), bits(b[i].truePose->theta));
    anyDiff |= !sameMat(a[i].image, c[i].image);
  }
  EXPECT_TRUE(anyDiff) << "a different seed must give different pixels";
  EXPECT_NE(bits(a.back().truePose->x), bits(c.back().truePose->x)) << "different slippage";
  EXPECT_NE(simFrameSeed(1, 0), simFrameSeed(1, 1));
  EXPECT_NE(simFrameSeed(1, 0), simFrameSeed(2, 0));
}

TEST(StreamSim, IlluminationByName) {
  const auto bright = runSim(3, 1, "bright"), dim = runSim(3, 1, "dim");
  EXPECT_GT(cv::mean(bright[0].image)[0], cv::mean(dim[0].image)[0]);
  SimSourceConfig cfg;
  cfg.illumination = "no-such-light";
  EXPECT_THROW(SimSource(testWorld(), cfg), InputError);
}

TEST(StreamSim, RecordedRunReplaysBitIdentical) {
  const fs::path dir = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / "tmp_stream_sim";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "sim.cplog").string();
  SimSourceConfig cfg;
  cfg.seed = 42;
  SimSource src(testWorld(), cfg);
  std::vector<Frame> frames;
  {
    RunLogMetadata meta;
    meta.source = src.describe();
    meta.intrinsics = src.intrinsics();
    meta.world = src.world().name;
    meta.extra = {{"seed", 42}};
    RunLogWriter w(path, meta);
    for (int i = 0; i < 12; ++i) {
      src.command(walk(i));
      Frame f;
      src.next(f);
      w.writeEvent(nlohmann::json({{"frame", i}, {"pan", walk(i).headTarget.pan}}).dump());
      w.writeFrame(f);
      frames.push_back(f);
    }
    w.close();
  }
  LogSource log(path);
  EXPECT_EQ(log.metadata().source, src.describe());
  EXPECT_EQ(log.metadata().world, "stream-test");
  EXPECT_EQ(log.intrinsics().width, src.intrinsics().width);
  EXPECT_EQ(bits(log.intrinsics().hfov), bits(src.intrinsics().hfov));
  EXPECT_EQ(bits(log.intrinsics().vfov), bits(src.intrinsics().vfov));
  EXPECT_EQ(bits(log.intrinsics().fps), bits(src.intrinsics().fps));
  Frame g;
  for (size_t i = 0; i < frames.size(); ++i) {
    ASSERT_TRUE(log.next(g)) << i;
    const Frame& f = frames[i];
    EXPECT_EQ(f.index, g.index);
    EXPECT_EQ(bits(f.timestamp), bits(g.timestamp));
    EXPECT_EQ(bits(f.odometry.dx), bits(g.odometry.dx));
    EXPECT_EQ(bits(f.odometry.dy), bits(g.odometry.dy));
    EXPECT_EQ(bits(f.odometry.dtheta), bits(g.odometry.dtheta));
    EXPECT_EQ(bits(f.odometryPose.x), bits(g.odometryPose.x));
    EXPECT_EQ(bits(f.odometryPose.y), bits(g.odometryPose.y));
    EXPECT_EQ(bits(f.odometryPose.theta), bits(g.odometryPose.theta));
    EXPECT_EQ(bits(f.head.pan), bits(g.head.pan));
    EXPECT_EQ(bits(f.head.tilt), bits(g.head.tilt));
    ASSERT_TRUE(g.truePose && g.cameraPose);
    EXPECT_EQ(bits(f.truePose->x), bits(g.truePose->x));
    EXPECT_EQ(bits(f.truePose->y), bits(g.truePose->y));
    EXPECT_EQ(bits(f.truePose->theta), bits(g.truePose->theta));
    for (int r = 0; r < 3; ++r) {
      EXPECT_EQ(bits(f.cameraPose->t(r)), bits(g.cameraPose->t(r)));
      for (int c = 0; c < 3; ++c) EXPECT_EQ(bits(f.cameraPose->R(r, c)), bits(g.cameraPose->R(r, c)));
    }
    EXPECT_TRUE(sameMat(f.image, g.image)) << "image of frame " << i;
    EXPECT_TRUE(sameMat(f.labels, g.labels)) << "labels of frame " << i;
    ASSERT_EQ(log.eventsBeforeLastFrame().size(), 1u);
    EXPECT_EQ(nlohmann::json::parse(log.eventsBeforeLastFrame()[0])["frame"], static_cast<int>(i));
  }
  EXPECT_FALSE(log.next(g));
  EXPECT_TRUE(log.reader().complete());
}
