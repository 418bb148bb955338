// The timeline's events (views/run/timeline_events.hpp): which changes between frames
// become which ticks, where a tick sits on the slider, and what the mouse is near;
// then the events of a recorded run agree with the run's own lookups.
#include <gtest/gtest.h>

#include <algorithm>

#include "chromaplan/views/run/recorded_run.hpp"
#include "chromaplan/views/run/timeline_events.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp::views {
namespace {

using K = TimelineEventKind;
using P = PlannerPhase;

// Two schedule colors; `active` is the one whose turn it is (-1: none).
TimelineFrame frame(P phase, int active, bool greenLearnt = false, bool pinkGaveUp = false, bool relearning = false,
                    std::string event = {}) {
  TimelineFrame f;
  f.phase = phase;
  f.event = std::move(event);
  f.relearning = relearning;
  ColorProgressView green, pink;
  green.name = "green";
  green.rgb = {0, 200, 0};
  green.learnt = green.valid = greenLearnt;
  green.active = active == 0;
  pink.name = "pink";
  pink.rgb = {255, 100, 200};
  pink.gaveUp = pinkGaveUp;
  pink.active = active == 1;
  f.progress = {green, pink};
  return f;
}

TEST(TimelineEvents, EveryKindFromTheFramesThatShowIt) {
  std::vector<TimelineFrame> fs = {
      frame(P::SelectColor, -1),                                            // 0
      frame(P::PlanTarget, 0, false, false, false, "next color: green"),    // 1 phase
      frame(P::Walk, 0),                                                    // 2 phase
      frame(P::Relocalize, 0, false, false, false, "lost (spread 0.9 m)"),  // 3 lost
      frame(P::PlanTarget, 0, false, false, false, "re-localized"),         // 4 relocalized
      frame(P::PlanTarget, 0),                                              // 5 nothing
      frame(P::Validate, 0),                                                // 6 phase
      frame(P::Search, 0, false, false, false, "Valid() failed"),           // 7 green failed Valid()
      frame(P::Validate, 0),                                                // 8 phase
      frame(P::SelectColor, -1, true, false, false, "learnt green"),        // 9 green learnt
      frame(P::PlanTarget, 1, true),                                        // 10 phase
      frame(P::SelectColor, -1, true, true, false, "gave up on pink"),      // 11 pink failed
      frame(P::SelectColor, -1, true, true, true, "change of light"),       // 12 relearn
      frame(P::Validate, 0, true, true, true),                              // 13 phase
      frame(P::SelectColor, -1, true, true, true, "learnt green"),          // 14 green relearnt
      frame(P::Watch, -1, true, true, false, "every color relearnt"),       // 15 relearn end + phase
  };
  for (size_t i = 0; i < fs.size(); ++i) fs[i].time = 0.1 * i;
  const auto ev = timelineEvents(fs);
  const std::vector<std::pair<int, K>> want = {
      {1, K::Phase},       {2, K::Phase},  {3, K::Lost},         {4, K::Relocalized}, {6, K::Phase},
      {7, K::ColorFailed}, {8, K::Phase},  {9, K::ColorLearnt},  {10, K::Phase},      {11, K::ColorFailed},
      {12, K::Relearn},    {13, K::Phase}, {14, K::ColorLearnt}, {15, K::RelearnEnd}, {15, K::Phase},
  };
  ASSERT_EQ(ev.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(ev[i].frame, want[i].first) << i;
    EXPECT_EQ(ev[i].kind, want[i].second) << i << ": " << ev[i].label;
    EXPECT_DOUBLE_EQ(ev[i].time, fs[ev[i].frame].time);
  }
  EXPECT_EQ(ev[2].label, "lost (spread 0.9 m)");  // the event text says it already
  EXPECT_EQ(ev[5].color, "green");
  EXPECT_EQ(ev[5].label, "green failed Valid(): Valid() failed");
  EXPECT_EQ(ev[7].label, "learnt green");
  EXPECT_EQ(ev[3].label, "re-localization ended: re-localized");
  EXPECT_EQ(ev[7].rgb, (Rgb{0, 200, 0}));  // a color's tick in its display color
  EXPECT_EQ(ev[9].color, "pink");
  EXPECT_EQ(ev[12].label, "relearnt green: learnt green");
  EXPECT_EQ(ev[14].label, "phase watch: every color relearnt");
}

TEST(TimelineEvents, NoneWithoutChanges) {
  EXPECT_TRUE(timelineEvents({}).empty());
  EXPECT_TRUE(timelineEvents({frame(P::Walk, 0)}).empty());
  EXPECT_TRUE(timelineEvents({frame(P::Walk, 0), frame(P::Walk, 0), frame(P::Walk, 0)}).empty());
}

TEST(TimelineEvents, TicksSitWhereTheSliderPutsItsGrab) {
  // 204 px wide: 200 px inside ImGui's 2 px padding; 10 frames give a 20 px grab.
  EXPECT_FLOAT_EQ(timelineTickX(0, 10, 100, 204, 10), 112);
  EXPECT_FLOAT_EQ(timelineTickX(9, 10, 100, 204, 10), 292);
  EXPECT_FLOAT_EQ(timelineTickX(3, 10, 100, 204, 10), 172);
  EXPECT_FLOAT_EQ(timelineTickX(99, 10, 100, 204, 10), 292);  // clamped
  // Many frames: the grab is its minimum size.
  EXPECT_FLOAT_EQ(timelineTickX(0, 1001, 0, 204, 10), 7);
  EXPECT_FLOAT_EQ(timelineTickX(1000, 1001, 0, 204, 10), 197);
  EXPECT_FLOAT_EQ(timelineTickX(0, 1, 0, 204, 10), timelineTickX(5, 1, 0, 204, 10));  // one frame

  std::vector<TimelineEvent> ev(3);
  ev[0].frame = 2;  // x 152
  ev[1].frame = 3;  // x 172
  ev[2].frame = 9;  // x 292
  EXPECT_EQ(eventsNear(ev, 170, 4, 10, 100, 204, 10), std::vector<int>{1});
  EXPECT_EQ(eventsNear(ev, 160, 12, 10, 100, 204, 10), (std::vector<int>{0, 1}));  // nearest first
  EXPECT_EQ(eventsNear(ev, 163, 12, 10, 100, 204, 10), (std::vector<int>{1, 0}));
  EXPECT_TRUE(eventsNear(ev, 230, 4, 10, 100, 204, 10).empty());
}

// A real run (the default world, seed 1): the ticks match the run's own lookups.
TEST(TimelineEvents, ARecordedRunsEventsMatchItsPhaseAndColorLookups) {
  const World w = loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  LiveRunRequest req;
  req.seed = 1;
  const auto run = recordLearningRun(w, req);
  ASSERT_NE(run->events(), nullptr);
  const auto& ev = *run->events();
  ASSERT_FALSE(ev.empty());
  // Every phase change is exactly one event (of some kind), in frame order, except where
  // relearning starts (that event stands for it).
  std::vector<int> relearnFrames, eventFrames, phaseFrames;
  for (size_t i = 0; i < ev.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(ev[i - 1].frame, ev[i].frame);
    }
    if (ev[i].kind == K::Relearn) relearnFrames.push_back(ev[i].frame);
    if (ev[i].kind != K::Relearn && ev[i].kind != K::RelearnEnd) eventFrames.push_back(ev[i].frame);
    EXPECT_DOUBLE_EQ(ev[i].time, run->timeOf(ev[i].frame));
    EXPECT_FALSE(ev[i].label.empty());
  }
  for (int f = run->nextPhaseFrame(0); f >= 0; f = run->nextPhaseFrame(f))
    if (std::find(relearnFrames.begin(), relearnFrames.end(), f) == relearnFrames.end()) phaseFrames.push_back(f);
  EXPECT_EQ(eventFrames, phaseFrames);
  // Each schedule color's first turn-end tick (learnt, or failed with the turn over) is
  // where RecordedRun::frameAfterColor says its turn ended.
  int outcomes = 0;
  for (const std::string& c : w.schedule.colors) {
    const int end = run->frameAfterColor(c);
    const TimelineEvent* first = nullptr;
    for (const auto& e : ev)
      if (!first && e.color == c && (e.kind == K::ColorLearnt || e.kind == K::ColorFailed) &&
          run->frames()[e.frame].colorIndex != w.colorIndex(c))
        first = &e;
    if (end < 0) continue;
    ASSERT_NE(first, nullptr) << c;
    EXPECT_EQ(first->frame, end) << c;
    ++outcomes;
  }
  EXPECT_GT(outcomes, 0);
}

}  // namespace
}  // namespace cp::views
