// The simulator under an illumination schedule (issue 10, item 4): frames darken
// through a ramp into `dim`, monotonically; after the change a frame is exactly what
// the new preset renders; same seed, same frames; no schedule renders as before.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "chromaplan/stream/sim_source.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/world_io.hpp"

using namespace cp;

namespace {

World defaultWorld() {
  return loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

// A camera standing still over the field, looking along +x and down at the carpet and the goal.
SimSourceConfig staticConfig(uint64_t seed) {
  SimSourceConfig c;
  c.seed = seed;
  c.fixedCamera = CameraPose::fromEuler(Eigen::Vector3d(-0.5, 0.1, 0.3), 0.0, -15 * kDegToRad, 0.0);
  return c;
}

double meanY(const cv::Mat& ycbcr) {
  return cv::mean(ycbcr)[0];
}

// Mean Y of every frame of `src` up to `frames`.
std::vector<double> lumaSeries(SimSource& src, int frames) {
  std::vector<double> y;
  Frame f;
  for (int i = 0; i < frames; ++i) {
    src.next(f);
    y.push_back(meanY(f.image));
  }
  return y;
}

}  // namespace

TEST(SimLightChange, RampDarkensMonotonicallyIntoDim) {
  const World w = defaultWorld();
  SimSourceConfig c = staticConfig(7);
  c.illumination = "lab";
  // At 30 fps: frames 0-29 before the change, 30-59 within the ramp, 60 on after it.
  c.illuminationSchedule = std::vector<IlluminationChange>{{1.0, "dim", 1.0}};
  SimSource src(w, c);
  const std::vector<double> y = lumaSeries(src, 75);
  const double before = y[10], after = y[70];
  EXPECT_LT(after, before - 20) << "dim must be clearly darker than lab";
  // Before the change the light is steady (noise only), after the ramp too.
  EXPECT_NEAR(y[29], before, 1.0);
  EXPECT_NEAR(y[61], after, 1.0);
  // Within the ramp: strictly between, and darker every few frames (noise moves the
  // mean by far less than 5 frames of the ramp do).
  EXPECT_LT(y[45], before - 5);
  EXPECT_GT(y[45], after + 5);
  for (int i = 30; i + 5 <= 60; i += 5) EXPECT_LT(y[i + 5], y[i]) << "frame " << i;
  EXPECT_EQ(src.currentLight(), "dim");
  EXPECT_NE(src.describe().find("schedule=1:dim:1"), std::string::npos) << src.describe();
}

TEST(SimLightChange, AfterTheChangeFramesAreExactlyTheNewPreset) {
  const World w = defaultWorld();
  SimSourceConfig changed = staticConfig(11), plain = staticConfig(11);
  changed.illumination = "lab";
  changed.illuminationSchedule = std::vector<IlluminationChange>{{0.5, "dim", 0.2}};
  plain.illumination = "dim";
  plain.illuminationSchedule = std::vector<IlluminationChange>{};
  SimSource a(w, changed), b(w, plain);
  Frame fa, fb;
  bool differedBefore = false;
  for (int i = 0; i < 40; ++i) {
    a.next(fa);
    b.next(fb);
    const bool same = cv::norm(fa.image, fb.image, cv::NORM_INF) == 0;
    if (fa.timestamp < 0.5) differedBefore |= !same;
    if (fa.timestamp >= 0.7 + 1e-9) {
      EXPECT_TRUE(same) << "frame " << i << " after the ramp differs from a run under dim";
    }
  }
  EXPECT_TRUE(differedBefore);
}

TEST(SimLightChange, SameSeedSameFramesAndNoScheduleRendersAsBefore) {
  const World w = defaultWorld();
  SimSourceConfig c = staticConfig(3);
  c.illuminationSchedule = std::vector<IlluminationChange>{{0.2, "warm_venue", 0.5}};
  SimSource a(w, c), b(w, c);
  Frame fa, fb;
  for (int i = 0; i < 30; ++i) {
    a.next(fa);
    b.next(fb);
    ASSERT_EQ(cv::norm(fa.image, fb.image, cv::NORM_INF), 0) << "frame " << i;
  }
  // The world's own (empty) schedule and an explicitly empty one give the default light's frames.
  SimSourceConfig none = staticConfig(3), empty = staticConfig(3);
  empty.illuminationSchedule = std::vector<IlluminationChange>{};
  SimSource n(w, none), e(w, empty);
  for (int i = 0; i < 5; ++i) {
    n.next(fa);
    e.next(fb);
    ASSERT_EQ(cv::norm(fa.image, fb.image, cv::NORM_INF), 0);
  }
}

TEST(SimLightChange, TheWorldsScheduleAppliesByDefault) {
  World w = defaultWorld();
  w.illuminationSchedule = {{0.5, "dim", 0}};
  SimSource src(w, staticConfig(5));
  const std::vector<double> y = lumaSeries(src, 30);
  EXPECT_LT(y[25], y[5] - 20) << "the world's schedule was ignored";
  EXPECT_EQ(src.illuminationSchedule().size(), 1u);
  // An override replaces it.
  SimSourceConfig c = staticConfig(5);
  c.illuminationSchedule = std::vector<IlluminationChange>{};
  SimSource steady(w, c);
  const std::vector<double> ys = lumaSeries(steady, 30);
  EXPECT_NEAR(ys[25], ys[5], 1.0);
}

TEST(SimLightChange, AScheduleTheWorldCannotShowIsRefused) {
  const World w = defaultWorld();
  SimSourceConfig c = staticConfig(1);
  c.illuminationSchedule = std::vector<IlluminationChange>{{5, "candlelight", 0}};
  EXPECT_THROW(SimSource(w, c), InputError);
  c.illuminationSchedule = std::vector<IlluminationChange>{{5, "dim", 0}, {4, "lab", 0}};
  EXPECT_THROW(SimSource(w, c), InputError);
}
