// Localization on a recorded run: a simulator run with slippage is written to a
// run log, then the log alone (frames, odometry, head angles, ground-truth
// labels as a perfect segmentation) is replayed through recognition and the
// particle filter. The filter must converge and beat dead reckoning.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "chromaplan/localization/localization.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/stream/log_source.hpp"
#include "chromaplan/stream/run_log.hpp"
#include "chromaplan/stream/sim_source.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

cp::WalkCommand scripted(double t) {
  cp::WalkCommand c;
  c.forward = t < 6 ? 0.25 : 0.2;
  c.turn = (t > 6 && t < 9) ? 0.7 : (t > 14 && t < 16 ? -0.8 : 0.0);
  c.headTarget.pan = std::sin(2 * M_PI * t / 4.0);
  c.headTarget.tilt = -0.25;
  return c;
}

std::string recordRun(const cp::World& w, uint64_t seed, const std::string& path) {
  cp::SimSourceConfig sc;
  sc.seed = seed;
  cp::SimSource src(w, sc);
  cp::RunLogMetadata meta;
  meta.source = src.describe();
  meta.world = w.name;
  meta.intrinsics = src.intrinsics();
  cp::RunLogWriter log(path, meta);
  cp::Frame f;
  for (int k = 0; k < 20 * 30; ++k) {
    src.setRenderImage(k % 3 == 0);  // vision at 10 Hz, odometry every frame
    src.next(f);
    log.writeFrame(f);
    src.command(scripted(f.timestamp));
  }
  log.close();
  return path;
}

}  // namespace

TEST(LocalizationReplay, ConvergesOnARecordedRun) {
  const cp::World w = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  const auto dir = std::filesystem::path(CHROMAPLAN_TEST_BINARY_DIR) / "tmp_localization_replay";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Seed 3 drifts: dead reckoning ends well away from the truth.
  const std::string path = recordRun(w, 3, (dir / "run.cplog").string());

  cp::LogSource src(path);
  cp::ParticleFilter pf(w, cp::ParticleFilterOptions{}, 11);
  pf.reset(w.start, 0.02, 0.02);
  const cp::RobotConfig rc;
  const std::vector<bool> known(w.colors.size(), true);
  cp::Frame f;
  int images = 0, updates = 0;
  double lateMax = 0;
  cp::Pose2 truth, odo;
  while (src.next(f)) {
    pf.predict(f.odometry);
    ASSERT_TRUE(f.truePose.has_value());
    truth = *f.truePose;
    odo = f.odometryPose;
    if (f.image.empty()) continue;
    ++images;
    ASSERT_FALSE(f.labels.empty());
    const cp::Camera rel(rc.camera, cp::CameraPose::fromRobot(cp::Pose2{}, f.head, rc.head));
    updates += pf.update(cp::recognizeObjects(w, known, f.labels, rel));
    if (f.timestamp > 15) lateMax = std::max(lateMax, std::hypot(pf.estimate().x - truth.x, pf.estimate().y - truth.y));
  }
  const cp::Pose2 e = pf.estimate();
  const double err = std::hypot(e.x - truth.x, e.y - truth.y), errTh = std::abs(cp::wrapAngle(e.theta - truth.theta));
  const double dr = std::hypot(odo.x - truth.x, odo.y - truth.y);
  std::printf(
      "  %d images, %d updates; final error %.1f cm / %.1f deg, dead reckoning %.1f cm, worst after 15 s %.1f cm\n",
      images, updates, 100 * err, errTh * 180 / M_PI, 100 * dr, 100 * lateMax);
  EXPECT_EQ(images, 200);
  EXPECT_GT(updates, 150);
  EXPECT_LT(err, 0.10);
  EXPECT_LT(errTh, 10 * M_PI / 180);
  EXPECT_LT(lateMax, 0.20);
  EXPECT_LT(err, dr) << "the filter must beat dead reckoning on this seed";
  std::filesystem::remove_all(dir);
}
