// LocalizationPipeline (core/localization/localization_pipeline.hpp): odometry is
// batched until an image (or 10 frames) and then applied as one composed
// increment; image frames are segmented, recognized and fed to the filter. Checked
// against a particle filter driven by hand with the same seed.
#include <gtest/gtest.h>

#include "chromaplan/color/segment.hpp"
#include "chromaplan/eval/evaluation.hpp"
#include "chromaplan/localization/localization_pipeline.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/stream/sim_source.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp {
namespace {

World defaultWorld() {
  return loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

void expectSameParticles(const ParticleFilter& a, const ParticleFilter& b) {
  ASSERT_EQ(a.particles().size(), b.particles().size());
  for (size_t i = 0; i < a.particles().size(); ++i) {
    ASSERT_EQ(a.particles()[i].pose.x, b.particles()[i].pose.x) << i;
    ASSERT_EQ(a.particles()[i].pose.y, b.particles()[i].pose.y) << i;
    ASSERT_EQ(a.particles()[i].pose.theta, b.particles()[i].pose.theta) << i;
    ASSERT_EQ(a.particles()[i].weight, b.particles()[i].weight) << i;
  }
}

TEST(LocalizationPipeline, BatchesOdometryUntilAnImageOrTenFrames) {
  const World w = defaultWorld();
  const RobotConfig robot;
  LocalizationPipeline loc(w, ParticleFilterOptions{}, robot, 11);
  ParticleFilter ref(w, ParticleFilterOptions{}, 11);
  loc.filter().reset(w.start, 0.02, 0.02);
  ref.reset(w.start, 0.02, 0.02);
  const ParticleFilter start = ref;
  const color::ColorMap empty;
  const std::vector<bool> known(w.colors.size(), true);

  Frame f;
  f.odometry = OdometryDelta{0.01, 0.002, 0.03};
  Pose2 pending{0, 0, 0};
  for (int k = 1; k < LocalizationPipeline::kMaxPendingFrames; ++k) {
    loc.step(f, empty, known);
    pending = compose(pending, f.odometry);
    expectSameParticles(loc.filter(), start);  // nothing applied yet
    EXPECT_TRUE(loc.lastObservations().empty());
  }
  loc.step(f, empty, known);  // the 10th frame without an image
  pending = compose(pending, f.odometry);
  ref.predict(OdometryDelta{pending.x, pending.y, pending.theta});
  expectSameParticles(loc.filter(), ref);
  EXPECT_GT(loc.estimate().x - start.estimate().x, 0.05);  // 10 x 1 cm forward, turning
}

TEST(LocalizationPipeline, ImageFramesSegmentRecognizeAndUpdate) {
  const World w = defaultWorld();
  SimSourceConfig sc;
  sc.seed = 3;
  SimSource src(w, sc);
  std::vector<Frame> frames(4);
  for (auto& f : frames) {
    src.setRenderImage(true);
    ASSERT_TRUE(src.next(f));
    WalkCommand c;
    c.forward = 0.1;
    c.headTarget = HeadAngles{0.3, -0.2};
    src.command(c);
  }
  // A map fitted to the ground truth of the frames, every color known.
  std::vector<DriveFrame> truth;
  for (const auto& f : frames) truth.push_back(DriveFrame{f.image, f.labels, cv::Mat(), 0, Pose2{}});
  color::ColorMap map;
  color::buildColorMap(supervisedModels(w, truth, color::ModelParams{}), map);
  const std::vector<bool> known(w.colors.size(), true);

  LocalizationPipeline loc(w, ParticleFilterOptions{}, sc.robot, 5);
  ParticleFilter ref(w, ParticleFilterOptions{}, 5);
  loc.filter().reset(w.start, 0.02, 0.02);
  ref.reset(w.start, 0.02, 0.02);
  size_t seen = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    Frame f = frames[i];
    if (i == 1) f.image = cv::Mat();  // one frame without an image: its odometry waits
    loc.step(f, map, known);
    if (f.image.empty()) {
      EXPECT_TRUE(loc.lastObservations().empty());
      continue;
    }
    // By hand: the pending odometry (this frame's, plus the image-less one before it), then vision.
    Pose2 odo{frames[i].odometry.dx, frames[i].odometry.dy, frames[i].odometry.dtheta};
    if (i == 2)
      odo = compose(Pose2{frames[1].odometry.dx, frames[1].odometry.dy, frames[1].odometry.dtheta}, frames[2].odometry);
    ref.predict(OdometryDelta{odo.x, odo.y, odo.theta});
    cv::Mat labels;
    color::segment(map, f.image, labels);
    const Camera rel(sc.robot.camera, CameraPose::fromRobot(Pose2{}, f.head, sc.robot.head));
    const Observations obs = recognizeObjects(w, known, labels, rel);
    ref.update(obs);
    EXPECT_EQ(cv::countNonZero(labels != loc.lastSegmentation()), 0) << i;
    EXPECT_EQ(loc.lastObservations().landmarks.size(), obs.landmarks.size()) << i;
    EXPECT_EQ(loc.lastObservations().lines.points.size(), obs.lines.points.size()) << i;
    seen += obs.landmarks.size() + obs.lines.points.size();
    expectSameParticles(loc.filter(), ref);
  }
  EXPECT_GT(seen, 0u) << "nothing recognized: the test checks nothing of recognition";
}

}  // namespace
}  // namespace cp
