// Beyond the paper: the planner's change-of-light monitor, relearning and
// geometry-gated refinement, in closed loop with the simulator. The light is
// changed here by dimming every frame from a given time on (the simulator's own
// illumination schedule is tested with the simulator); the planner only sees pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>

#include "chromaplan/color/online_update.hpp"
#include "chromaplan/perception/known_regions.hpp"
#include "chromaplan/plan/light_monitor.hpp"
#include "chromaplan/plan/planner.hpp"
#include "chromaplan/stream/sim_source.hpp"
#include "chromaplan/world/world_generator.hpp"

namespace {

// Dimmer and less saturated, as when half the lights go off.
void dim(cv::Mat& ycbcr) {
  for (int y = 0; y < ycbcr.rows; ++y) {
    uint8_t* p = ycbcr.ptr<uint8_t>(y);
    for (int x = 0; x < ycbcr.cols; ++x, p += 3) {
      p[0] = cv::saturate_cast<uint8_t>(16 + (p[0] - 16) * 0.55);
      p[1] = cv::saturate_cast<uint8_t>(128 + (p[1] - 128) * 0.8);
      p[2] = cv::saturate_cast<uint8_t>(128 + (p[2] - 128) * 0.8);
    }
  }
}

struct Outcome {
  double learntAt = -1;  // every color first had its turn
  double changeAt = -1;  // the light changed (-1: never)
  std::vector<cp::RelearnEpisode> relearns;
  std::vector<cp::ColorProgress> colors;
  int refineUpdates = 0;
  double end = 0;
  std::string lastEvent;  // the planner's phase and last event when the run ended
};

// Runs until Done; with `changeAfter`, the light dims that many seconds after
// every color had its first turn (`changeAt` absolute instead, if given).
Outcome run(const cp::World& w, uint64_t seed, std::optional<double> changeAfter, std::optional<double> changeAt = {},
            double watch = 40) {
  cp::PlannerOptions po;
  po.watchTime = watch;
  po.refine = true;
  cp::SimSourceConfig sc;
  sc.seed = seed;
  po.robot = sc.robot;
  cp::Planner p(w, po, seed);
  cp::SimSource src(w, sc);
  Outcome o;
  if (changeAt) o.changeAt = *changeAt;
  cp::Frame f;
  bool first = true;
  while (true) {
    src.setRenderImage(first || p.wantsImage());  // as runLearning does: vision only when asked for
    first = false;
    if (!src.next(f) || f.timestamp > 420) break;
    if (o.learntAt < 0 && (p.state().phase == cp::PlannerPhase::Watch || p.done())) {
      o.learntAt = f.timestamp;
      if (changeAfter) o.changeAt = f.timestamp + *changeAfter;
    }
    if (o.changeAt >= 0 && f.timestamp >= o.changeAt && !f.image.empty()) dim(f.image);
    src.command(p.step(f));
    if (p.done()) break;
  }
  o.relearns = p.relearns();
  o.colors = p.progress();
  o.refineUpdates = p.state().refineUpdates;
  o.end = f.timestamp;
  o.lastEvent = std::string(cp::toString(p.state().phase)) + ": " + p.state().lastEvent;
  return o;
}

cp::World generated(int index) {
  return cp::generateWorld(86420, index).world;
}

}  // namespace

TEST(LightMonitor, NeedsASustainedRunOfDivergingFrames) {
  cp::LightMonitor m;
  const std::vector<cp::ColorEvidence> bad{{"green", 1000, 900}, {"white", 300, 250}},
      good{{"green", 1000, 100}, {"white", 300, 10}}, tiny{{"green", 10, 10}, {"white", 5, 5}},
      alone{{"green", 1000, 900}};
  EXPECT_FALSE(m.observe(0.0, bad));  // never matched: not armed, no evidence
  EXPECT_FALSE(m.observe(0.3, bad));
  EXPECT_FALSE(m.observe(0.6, bad));
  EXPECT_FALSE(m.observe(1.9, bad));
  EXPECT_FALSE(m.observe(2.0, good));  // now armed
  EXPECT_FALSE(m.observe(2.5, bad));
  EXPECT_FALSE(m.observe(2.7, good));  // a calm frame ends the run
  EXPECT_FALSE(m.observe(3.0, bad));
  EXPECT_FALSE(m.observe(3.5, tiny));   // no evidence either way
  EXPECT_FALSE(m.observe(3.6, alone));  // one color alone is no evidence either
  EXPECT_FALSE(m.observe(3.8, bad));
  EXPECT_TRUE(m.observe(4.1, bad));  // 1.1 s and 3 frames
  EXPECT_NE(m.trigger().find("green 90% outside"), std::string::npos) << m.trigger();
  EXPECT_FALSE(m.observe(4.5, bad));  // once per run
}

TEST(LightMonitor, ADarkerSceneDivergesEvenInsideTheBound) {
  cp::LightMonitor m;
  // Few pixels outside 3.5 sigma, but every color 45% darker (Y above black).
  auto ev = [](double factor) {
    return std::vector<cp::ColorEvidence>{{"green", 1000, 50, 1000 * (16 + 80 * factor), 96},
                                          {"white", 300, 20, 300 * (16 + 180 * factor), 196}};
  };
  EXPECT_FALSE(m.observe(0, ev(1.0)));
  bool raised = false;
  for (double t = 0.3; t < 2; t += 0.3) raised = raised || m.observe(t, ev(0.55));
  EXPECT_TRUE(raised);
  EXPECT_NE(m.trigger().find("Y x0.55"), std::string::npos) << m.trigger();
  // One color darker and another brighter is no change of light.
  cp::LightMonitor mixed;
  EXPECT_FALSE(mixed.observe(0, ev(1.0)));
  const std::vector<cp::ColorEvidence> opposite{{"green", 1000, 50, 1000 * (16 + 80 * 0.6), 96},
                                                {"white", 300, 20, 300 * (16 + 180 * 1.5), 196}};
  bool mixedRaised = false;
  for (double t = 0.3; t < 2; t += 0.3) mixedRaised = mixedRaised || mixed.observe(t, opposite);
  EXPECT_FALSE(mixedRaised);
}

TEST(LightMonitor, AColorAlwaysDarkerThanItsModelIsJudgedFromItsCalmLevel) {
  // Lines are darker than the wall white was learnt from, every time (Y x0.55 of the model,
  // few pixels outside the ray's bound); green matches. That is no change of light, however
  // long it lasts; a step from there is.
  auto ev = [](double white, double green) {
    return std::vector<cp::ColorEvidence>{{"green", 1000, 50, 1000 * (16 + 80 * green), 96},
                                          {"white", 300, 20, 300 * (16 + 180 * white), 196}};
  };
  cp::LightMonitor m;
  for (double t = 0; t < 20; t += 0.3) EXPECT_FALSE(m.observe(t, ev(0.55, 1.0))) << t;
  // A far, dimmer part of the field: green darker, the lines no darker than they always were
  // (judged against white's model, both would be off, and that was a false alarm).
  for (double t = 20; t < 23; t += 0.3) EXPECT_FALSE(m.observe(t, ev(0.55, 0.75))) << t;
  bool raised = false;
  for (double t = 23; t < 26; t += 0.3) raised = raised || m.observe(t, ev(0.3, 0.55));
  EXPECT_TRUE(raised);
}

TEST(LightMonitor, OneColorOffIsNoChangeOfLight) {
  cp::LightMonitor m;
  const std::vector<cp::ColorEvidence> calm{{"green", 1000, 50}, {"yellow", 300, 20}};
  const std::vector<cp::ColorEvidence> yellowOff{{"green", 1000, 50}, {"yellow", 300, 290}};
  const std::vector<cp::ColorEvidence> bothOff{{"green", 1000, 800}, {"yellow", 300, 290}};
  EXPECT_FALSE(m.observe(0, calm));
  for (double t = 0.3; t < 3; t += 0.3) EXPECT_FALSE(m.observe(t, yellowOff)) << t;  // a shadow, a pose error
  bool raised = false;
  for (double t = 3; t < 5; t += 0.3) raised = raised || m.observe(t, bothOff);
  EXPECT_TRUE(raised);
  // Armed colors stop counting once they have not matched for calmWindow.
  cp::LightMonitor late;
  EXPECT_FALSE(late.observe(0, calm));
  bool lateRaised = false;
  for (double t = 11; t < 14; t += 0.3) lateRaised = lateRaised || late.observe(t, bothOff);
  EXPECT_FALSE(lateRaised);
}

// A change of light soon after learning, before the robot looked at known regions again:
// the colors were armed by their learning, and the first frames are all darker than the
// models. Those frames are not where the colors "always are" (no calm level from them).
TEST(LightMonitor, ColorsArmedByLearningJudgeTheFirstFramesAfterIt) {
  const std::vector<cp::ColorEvidence> dark{{"green", 1000, 50, 1000 * (16 + 80 * 0.55), 96},
                                            {"white", 300, 20, 300 * (16 + 180 * 0.55), 196}};
  cp::LightMonitor armed;
  armed.arm("green");
  armed.arm("white");
  bool raised = false;
  for (double t = 30; t < 32; t += 0.3) raised = raised || armed.observe(t, dark);  // the window starts when seen
  EXPECT_TRUE(raised);
  // Never armed (no calm frame, no learning): no evidence however long it lasts.
  cp::LightMonitor unarmed;
  for (double t = 30; t < 40; t += 0.3) EXPECT_FALSE(unarmed.observe(t, dark)) << t;
}

// A frame whose regions show other learnt colors is a pose error: it neither raises the
// alarm nor ends a run that a change of light began.
TEST(LightMonitor, AFrameShowingOtherLearntColorsIsAPoseErrorNotALightChange) {
  const std::vector<cp::ColorEvidence> calm{{"green", 1000, 50}, {"white", 300, 20}};
  std::vector<cp::ColorEvidence> misplaced{{"green", 1000, 800}, {"white", 300, 290}};
  misplaced[1].otherColor = 200;  // the carpet where a line should be
  cp::LightMonitor m;
  EXPECT_FALSE(m.observe(0, calm));
  for (double t = 0.3; t < 5; t += 0.3) EXPECT_FALSE(m.observe(t, misplaced)) << t;
  // The same frames without the other color are a change of light.
  misplaced[1].otherColor = 0;
  bool raised = false;
  for (double t = 5; t < 7; t += 0.3) raised = raised || m.observe(t, misplaced);
  EXPECT_TRUE(raised);
}

TEST(OnlineUpdate, ForgetsOldViewsAndWeighsEachBatchAtMostTheRest) {
  cp::color::GaussStats old = cp::color::GaussStats::fromMoments(200000, {100, 110, 120}, {64, 16, 16});
  cp::color::GaussStats batch = cp::color::GaussStats::fromMoments(500000, {110, 110, 120}, {64, 16, 16});
  cp::color::OnlineUpdateOptions o;
  const cp::color::GaussStats u = cp::color::updatedStats(old, batch, o);
  EXPECT_NEAR(u.mean(0), 101.0, 0.01);  // 90% old (capped weight), 10% new, however large the batch
  EXPECT_EQ(u.count(), o.maxWeight);
  EXPECT_GT(u.variance(0), 64.0);  // two views apart: wider than either
  o.minPixels = 1000000;
  EXPECT_EQ(cp::color::updatedStats(old, batch, o).mean(0), 100.0);  // too few pixels: no change
}

TEST(OnlineUpdate, GatedVarianceIsWidenedForTheCut) {
  // Cut at 3 sigma, a 3D Gaussian keeps 91.8% of its per-channel variance.
  EXPECT_NEAR(cp::color::truncationVarianceFactor(3.0), 0.918, 0.001);
  EXPECT_NEAR(cp::color::truncationVarianceFactor(100.0), 1.0, 1e-9);
}

TEST(KnownRegions, UncertaintyShrinksTheSampledRegions) {
  const cp::World w = generated(0);
  const cp::RobotConfig rc;
  std::vector<bool> known(w.colors.size(), true);
  const cp::PoseUncertainty sure{w.start, 0, 0, 0}, unsure{w.start, 0.05, 0.05, 0.05};
  const auto a = cp::knownRegionSamples(w, rc.camera, rc.head, {0, -0.4}, sure, known);
  const auto b = cp::knownRegionSamples(w, rc.camera, rc.head, {0, -0.4}, unsure, known);
  ASSERT_FALSE(a.empty());
  int pa = 0, pb = 0;
  for (const auto& s : a) pa += s.pixels;
  for (const auto& s : b) pb += s.pixels;
  EXPECT_LT(pb, pa);
  // Unknown colors are never sampled.
  const auto none = cp::knownRegionSamples(w, rc.camera, rc.head, {0, -0.4}, sure, std::vector<bool>(w.colors.size()));
  EXPECT_TRUE(none.empty());
}

void expectNoAlarm(int world, uint64_t seed, int* updates) {
  const Outcome o = run(generated(world), seed, std::nullopt);
  EXPECT_TRUE(o.relearns.empty()) << "world " << world
                                  << ": false alarm: " << (o.relearns.empty() ? "" : o.relearns[0].trigger);
  *updates += o.refineUpdates;
}

TEST(PlannerLight, NoAlarmWhenTheLightStaysAndRefinementUpdatesColors) {
  int updates = 0;
  expectNoAlarm(1, 4101, &updates);
  expectNoAlarm(2, 4102, &updates);
  EXPECT_GT(updates, 0);
}

// Once a false alarm (issue 10): on generated world 0 with seed 4100, with no
// change, white and green come out x0.64 and x0.79 as bright as their models
// for over a second during the watch, both at once and both darker. The monitor
// now compares a color with its calm level as well as with its model.
TEST(PlannerLight, NoAlarmOnGeneratedWorldZero) {
  int updates = 0;
  expectNoAlarm(0, 4100, &updates);
}

TEST(PlannerLight, DimmingAfterLearningIsDetectedAndRelearntWithoutLosingTheMap) {
  int detected = 0, all = 0;
  for (int i = 0; i < 3; ++i) {
    const Outcome o = run(generated(i), 5200 + i, 3.0);
    ASSERT_GE(o.changeAt, 0) << "world " << i << ": learning never ended";
    ASSERT_FALSE(o.relearns.empty()) << "world " << i << ": the change at " << o.changeAt << " s was not detected";
    const cp::RelearnEpisode& e = o.relearns.front();
    std::printf(
        "world %d: learnt %.1f s, change %.1f s, detected %.1f s (%s), relearnt %.1f s, %zu relearnt, %zu "
        "failed; ended %.1f s in %s\n",
        i, o.learntAt, o.changeAt, e.detectedAt, e.trigger.c_str(), e.relearntAt, e.relearnt.size(), e.failed.size(),
        o.end, o.lastEvent.c_str());
    EXPECT_GE(e.detectedAt, o.changeAt);
    detected += e.detectedAt - o.changeAt <= 5.0;
    all += e.relearntAt >= 0;
    // Whatever was not relearnt is named and no longer called valid; the old model stays in use.
    for (const auto& c : o.colors) {
      const bool relearnt = std::find(e.relearnt.begin(), e.relearnt.end(), c.name) != e.relearnt.end();
      const bool failed = std::find(e.failed.begin(), e.failed.end(), c.name) != e.failed.end();
      if (e.relearntAt >= 0 || !e.failed.empty()) {
        EXPECT_NE(relearnt, failed) << c.name;
      }
      if (failed) {
        EXPECT_FALSE(c.valid) << c.name;
        EXPECT_NE(c.failure.find("not relearnt after the change of light"), std::string::npos) << c.failure;
      }
    }
  }
  EXPECT_EQ(detected, 3);
  EXPECT_GE(all, 1);  // measured: 1 of these 3 relearns every color (docs/results/illumination-change.md)
}
