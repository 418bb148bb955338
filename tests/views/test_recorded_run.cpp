// RecordedRun (views/run/recorded_run.hpp) without any GL: a live learning run is
// recorded deterministically and with bounded memory, lookups find the planner's
// events, and a replay of the run's own log reproduces it frame by frame. Built on
// the GUI-free chromaplan_views_run, so it runs with label "core" (sanitizers too).
#include <gtest/gtest.h>

#include <filesystem>

#include "chromaplan/views/run/recorded_run.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp::views {
namespace {

World defaultWorld() {
  return loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

// A live run recorded with its log in a fresh scratch directory `name`.
struct LoggedRun {
  std::filesystem::path dir;
  LiveRunRequest req;
  std::unique_ptr<RecordedRun> live;
  ~LoggedRun() { std::filesystem::remove_all(dir); }
};
std::unique_ptr<LoggedRun> recordWithLog(const World& w, const char* name, uint64_t seed, double maxRobotTime = 420) {
  auto r = std::make_unique<LoggedRun>();
  r->dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(r->dir);
  std::filesystem::create_directories(r->dir);
  r->req.seed = seed;
  r->req.maxRobotTime = maxRobotTime;
  r->req.logPath = (r->dir / "run.cplog").string();
  r->live = recordLearningRun(w, r->req);
  return r;
}

TEST(RecordedRun, LiveRunIsDeterministicBoundedAndSearchable) {
  const World w = defaultWorld();
  LiveRunRequest req;
  req.seed = 1;
  auto a = recordLearningRun(w, req);
  auto b = recordLearningRun(w, req);
  ASSERT_GT(a->frameCount(), 30);
  ASSERT_EQ(a->frameCount(), b->frameCount());
  for (int f = 0; f < a->frameCount(); ++f) {
    const auto& x = a->frames()[f];
    const auto& y = b->frames()[f];
    ASSERT_EQ(x.phase, y.phase) << f;
    ASSERT_EQ(x.estimate.x, y.estimate.x) << f;
    ASSERT_EQ(x.estimate.theta, y.estimate.theta) << f;
  }
  // Memory: particles subsampled, images only on some frames.
  int imageFrames = 0, kept = 0;
  for (const auto& f : a->frames()) {
    EXPECT_LE(f.particles.size(), 100u);
    imageFrames += f.hadImage;
    kept += f.image >= 0;
    if (f.image >= 0) {
      EXPECT_TRUE(f.hadImage);
    }
  }
  EXPECT_LT(kept, imageFrames);
  EXPECT_LT(a->memoryBytes(), 60u * 1000 * 1000);
  // Every scheduled color that was learnt has an "after" frame and a learning frame.
  for (const auto& c : a->result.colors) {
    if (!c.learnt) continue;
    const int after = a->frameAfterColor(c.name), during = a->frameLearning(c.name);
    EXPECT_GE(after, 0) << c.name;
    EXPECT_GE(during, 0) << c.name;
    EXPECT_LT(during, after) << c.name;
    const RunState s = a->state(during);
    EXPECT_FALSE(s.camera.ycbcr.empty()) << c.name;
    EXPECT_FALSE(s.camera.accepted.empty()) << c.name;
    EXPECT_TRUE(s.camera.foundRegion.has_value()) << c.name;
    EXPECT_EQ(s.currentColor, c.name);
  }
  EXPECT_EQ(a->frameAfterColor("no-such-color"), -1);
  // Phase stepping walks forward and ends.
  int f = 0, steps = 0;
  while ((f = a->nextPhaseFrame(f)) >= 0) ++steps;
  EXPECT_GT(steps, 5);
  EXPECT_EQ(a->frameAtTime(1e9), a->frameCount() - 1);
  const RunState end = a->state(a->frameCount() - 1);
  EXPECT_EQ(end.gaussians.size(), w.schedule.colors.size());
  EXPECT_FALSE(end.samples.empty());
}

TEST(RecordedRun, ReplayOfItsOwnLogMatches) {
  const World w = defaultWorld();
  const auto run = recordWithLog(w, "chromaplan_recorded_run_test", 3);
  const auto& live = run->live;
  auto replay = recordReplay(w, run->req.logPath);
  EXPECT_EQ(replay->frameCount(), live->frameCount());
  EXPECT_EQ(replay->logMismatches(), 0);
  EXPECT_GT(replay->loggedEvents(), 0);
  const int n = std::min(replay->frameCount(), live->frameCount());
  for (int f = 0; f < n; ++f) ASSERT_EQ(replay->frames()[f].phase, live->frames()[f].phase) << f;
  EXPECT_TRUE(replay->result.map == live->result.map);
  EXPECT_EQ(findWorldForLog(run->req.logPath, "", {CHROMAPLAN_SOURCE_DIR}),
            (std::filesystem::path(CHROMAPLAN_SOURCE_DIR) / "worlds" / "default.json").lexically_normal().string());
}

TEST(RecordedRun, ReplayOfACutRunExplainsEveryColorItNeverLearnt) {
  // Regression: the replay recorder used to copy the planner's progress without the
  // run's closing step, so colors the run never reached had no failure text.
  const World w = defaultWorld();
  // 4 robot seconds: the run ends during its first colors.
  const auto run = recordWithLog(w, "chromaplan_recorded_run_cut", 2, 4);
  const auto& live = run->live;
  auto replay = recordReplay(w, run->req.logPath);
  ASSERT_EQ(replay->result.colors.size(), live->result.colors.size());
  int unreached = 0;
  for (size_t i = 0; i < live->result.colors.size(); ++i) {
    const auto& c = replay->result.colors[i];
    EXPECT_EQ(c.failure, live->result.colors[i].failure) << c.name;
    if (!c.learnt) {
      EXPECT_FALSE(c.failure.empty()) << c.name;
    }
    unreached += c.attempts == 0;
  }
  EXPECT_GT(unreached, 0) << "the cut run reached every color; shorten it";
  EXPECT_EQ(replay->frameCount(), live->frameCount());
  EXPECT_EQ(replay->logMismatches(), 0);
  // Every replayed frame got its logged event (the last one from the log's tail).
  EXPECT_EQ(replay->loggedEvents(), replay->frameCount());
  EXPECT_FALSE(replay->result.success);
}

// Issue 13 item 4: an unknown start's pose modes are recorded on Bootstrap frames only, the
// chosen one first at the estimate; a replay of the run's log shows the same; a known start
// has none. Seed 3141 (development seed of this test, not used for any reported figure).
TEST(RecordedRun, UnknownStartRecordsPoseModesOnlyWhileBootstrapping) {
  const World w = defaultWorld();
  auto run = std::make_unique<LoggedRun>();
  run->dir = std::filesystem::temp_directory_path() / "chromaplan_recorded_modes";
  std::filesystem::remove_all(run->dir);
  std::filesystem::create_directories(run->dir);
  run->req.seed = 3141;
  run->req.unknownStart = true;
  run->req.logPath = (run->dir / "run.cplog").string();
  run->live = recordLearningRun(w, run->req);
  const RecordedRun& r = *run->live;
  const int mid = r.frameShowingModes();
  ASSERT_GE(mid, 0) << "the default field is symmetric: the fix keeps at least its half-turn mode";
  int withModes = 0;
  for (const RecordedFrame& f : r.frames()) {
    if (f.modes.empty()) continue;
    ++withModes;
    EXPECT_EQ(f.phase, PlannerPhase::Bootstrap) << "frame " << f.index;
    ASSERT_GE(f.modes.size(), 2u);
    EXPECT_TRUE(f.modes[0].chosen);
    EXPECT_EQ(f.modes[0].pose.x, f.estimate.x);
    EXPECT_EQ(f.modes[0].pose.y, f.estimate.y);
    for (size_t i = 1; i < f.modes.size(); ++i) EXPECT_FALSE(f.modes[i].chosen);
  }
  EXPECT_GT(withModes, 0);
  EXPECT_EQ(r.state(mid).field.modes.size(), r.frames()[mid].modes.size());
  EXPECT_TRUE(r.state(r.frameCount() - 1).field.modes.empty()) << "no modes after the bootstrap";
  // The replay steps a fresh planner over the log (unknown_start: on): the same modes.
  const auto replay = recordReplay(w, run->req.logPath);
  ASSERT_EQ(replay->frameShowingModes(), mid);
  EXPECT_EQ(replay->frames()[mid].modes.size(), r.frames()[mid].modes.size());
  EXPECT_EQ(replay->frames()[mid].modes.back().label, r.frames()[mid].modes.back().label);

  LiveRunRequest known;
  known.seed = 3141;
  known.maxRobotTime = 5;  // a few seconds are enough to see that none is recorded
  EXPECT_EQ(recordLearningRun(w, known)->frameShowingModes(), -1);
}

}  // namespace
}  // namespace cp::views
