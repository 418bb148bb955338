// The planner on worlds that go wrong: a robot kidnapped mid-run (its body moved by
// 1 m and 60 degrees without telling anyone) still learns every color, re-localizing
// before it re-plans; a color whose only object cannot be seen from anywhere the
// robot can stand fails at once as "no view"; and view poses and paths keep the
// clearance the estimate's uncertainty asks for. Generated worlds: seed 880017.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "chromaplan/plan/path_planner.hpp"
#include "chromaplan/run/learning_run.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/collision.hpp"
#include "chromaplan/world/world_generator.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

using cp::kPi;

cp::World defaultWorld() {
  return cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

// After `at` s of robot time, once: the body 1 m and 60 degrees away where it can stand
// and is well inside the carpet (the first legal direction).
std::function<std::optional<cp::Pose2>(const cp::Frame&)> kidnapAt(const cp::World& w, double at, bool* done) {
  auto body = std::make_shared<cp::BodyCollider>(w, cp::RobotConfig{}.body);
  const cp::PathPlanner paths(w);
  return [=](const cp::Frame& f) -> std::optional<cp::Pose2> {
    if (*done || f.timestamp < at || !f.truePose) return std::nullopt;
    const cp::Pose2 p0 = *f.truePose;
    for (int k = 0; k < 16; ++k) {
      const double a = p0.theta + k * kPi / 8;
      const cp::Pose2 p{p0.x + std::cos(a), p0.y + std::sin(a), cp::wrapAngle(p0.theta + (k % 2 ? -1 : 1) * kPi / 3)};
      if (paths.free(Eigen::Vector2d(p.x, p.y)) && !body->collides(p)) {
        *done = true;
        return p;
      }
    }
    return std::nullopt;
  };
}

void printRun(const cp::LearnRunResult& r) {
  std::printf("  robot %.1f s, %d recoveries, %d re-localizations, %d blocked\n", r.robotTime, r.recoveries,
              r.relocalizations, r.blockedEvents);
  for (const auto& c : r.colors)
    std::printf("    %-7s learnt=%d t=%.1f s %s\n", c.name.c_str(), c.learnt, c.timeToLearn, c.failure.c_str());
}

void expectLearnsDespiteKidnap(const cp::World& w, uint64_t seed, double at) {
  cp::LearnRunOptions opt;
  opt.sim.seed = seed;
  bool done = false;
  opt.kidnap = kidnapAt(w, at, &done);
  const cp::LearnRunResult r = cp::runLearning(w, opt);
  std::printf("%s seed %d, kidnapped at %.0f s:\n", w.name.c_str(), static_cast<int>(seed), at);
  printRun(r);
  ASSERT_TRUE(done) << w.name << ": the run ended before the kidnap";
  EXPECT_GE(r.relocalizations, 1) << w.name << ": the planner never stopped to re-localize";
  for (const auto& c : r.colors) EXPECT_TRUE(c.learnt) << w.name << " " << c.name << ": " << c.failure;
  EXPECT_TRUE(r.success) << w.name;
}

TEST(PlannerRecovery, MidRunKidnapStillLearnsEveryColor) {
  expectLearnsDespiteKidnap(defaultWorld(), 1, 15.0);
}

TEST(PlannerRecovery, MidRunKidnapOnAGeneratedWorld) {
  expectLearnsDespiteKidnap(cp::generateWorld(880017, 2).world, 3, 20.0);
}

// Kidnapped again and again: every `period` s once `*armed` is set, 1 m and 60 degrees
// away as kidnapAt does, so the filter is lost nearly all the time.
std::function<std::optional<cp::Pose2>(const cp::Frame&)> kidnapEvery(const cp::World& w,
                                                                      std::shared_ptr<const bool> armed, double period,
                                                                      int* count) {
  auto next = std::make_shared<double>(-1.0);
  return [=](const cp::Frame& f) -> std::optional<cp::Pose2> {
    if (!*armed) return std::nullopt;
    if (*next < 0) *next = f.timestamp;
    if (f.timestamp < *next) return std::nullopt;
    bool done = false;
    const std::optional<cp::Pose2> p = kidnapAt(w, 0.0, &done)(f);
    if (p) ++*count, *next = f.timestamp + period;
    return p;
  };
}

TEST(PlannerRecovery, RepeatedRelocalizationsCannotKeepATurnAlive) {
  // Each re-localization gives its time back to the color's clock (the robot did not
  // search while it stood and scanned). Uncapped, a robot that is lost again as soon as
  // it has re-localized never reached its time limit, and the run went on to the
  // robot-time budget. The credit is now at most the turn's own limit: a turn lasts
  // at most twice its limit.
  cp::World w = defaultWorld();
  for (double& limit : w.schedule.timeLimit) limit = 10;
  cp::LearnRunOptions opt;
  opt.sim.seed = 2;
  int kidnaps = 0;
  // The kidnaps begin once a landmark color is known (more than the carpet and the lines):
  // only then can the planner re-localize, so every kidnap can start an episode whichever
  // path the robot took until then.
  auto armed = std::make_shared<bool>(false);
  opt.onFrame = [armed](const cp::Frame&, const cp::Planner& p) {
    const std::vector<bool> known = p.knownColors();
    *armed = *armed || std::count(known.begin(), known.end(), true) >= 3;
  };
  opt.kidnap = kidnapEvery(w, armed, 4.0, &kidnaps);
  const cp::LearnRunResult r = cp::runLearning(w, opt);
  printRun(r);
  std::printf("  %d kidnaps\n", kidnaps);
  ASSERT_GE(r.relocalizations, 3) << "the kidnaps did not make the planner re-localize";
  double budget = 0;
  for (const auto& c : r.colors) budget += c.attempts * 2 * 10.0;
  EXPECT_LT(r.robotTime, opt.maxRobotTime) << "a turn ran to the run's budget";
  EXPECT_LE(r.robotTime, budget + 5.0) << "the turns took longer than twice their limits";
  for (const auto& c : r.colors) EXPECT_GE(c.endTime, 0.0) << c.name << ": its turn never ended";
}

// A generated world with a ball (orange); four panels box the ball in, so no pose the
// robot can walk to sees it.
cp::World boxedBallWorld() {
  nlohmann::json j = nlohmann::json::parse(cp::generateWorld(880017, 0).json);
  nlohmann::json* ball = nullptr;
  for (auto& o : j["objects"])
    if (o["kind"] == "ball") ball = &o;
  EXPECT_NE(ball, nullptr);
  const double bx = (*ball)["pose"]["x"], by = (*ball)["pose"]["y"];
  const double off[4][3] = {{0.3, 0, 0}, {-0.3, 0, 0}, {0, 0.3, 90}, {0, -0.3, 90}};  // a region faces +x at yaw 0
  for (int k = 0; k < 4; ++k) {
    nlohmann::json panel = {{"id", "box_" + std::to_string(k)},
                            {"kind", "clutter"},
                            {"pose", {{"x", bx + off[k][0]}, {"y", by + off[k][1]}, {"yaw_deg", off[k][2]}}},
                            {"regions",
                             {{{"color", "denim"},
                               {"width", 0.7},
                               {"height", 0.8},
                               {"offset", {0.0, 0.0, 0.4}},
                               {"tilt_deg", 0.0},
                               {"yaw_deg", 0.0}}}}};
    j["objects"].push_back(panel);
  }
  return cp::parseWorld(j.dump(), "boxed ball");
}

TEST(PlannerRecovery, ColorWithoutAnyViewFailsAtOnceAsNoView) {
  const cp::World w = boxedBallWorld();
  cp::LearnRunOptions opt;
  opt.sim.seed = 2;
  opt.maxRobotTime = 3;  // the verdict comes on the first frame; the rest of the run does not matter here
  const cp::LearnRunResult r = cp::runLearning(w, opt);
  bool sawOrange = false;
  for (const auto& c : r.colors) {
    if (c.name != "orange") continue;
    sawOrange = true;
    EXPECT_FALSE(c.learnt);
    EXPECT_EQ(c.failure.rfind("no view: ", 0), 0u) << c.failure;
    EXPECT_LE(c.endTime, 0.1) << "not at once";
    EXPECT_EQ(c.attempts, 1) << "re-queued although nothing can change";
  }
  ASSERT_TRUE(sawOrange);
  bool event = false;
  for (const auto& e : r.plan) event = event || e.event.find("no view") != std::string::npos;
  EXPECT_TRUE(event) << "the plan events do not say why";
  // The unboxed world has a view of the ball: the verdict is about the box, not the color.
  const cp::World open = cp::generateWorld(880017, 0).world;
  const cp::Planner p(open, cp::PlannerOptions{}, 1);
  EXPECT_TRUE(p.bestTargetPose(open.colorIndex("orange"), open.start, std::vector<bool>(open.colors.size(), true)).ok);
}

TEST(PlannerRecovery, ViewPosesAndPathsKeepClearanceFromSolidThings) {
  // Every generated world: each color's chosen view pose, from the start with every other
  // color known, keeps the robot radius from every wall and object and is reachable.
  for (int i = 0; i < 6; ++i) {
    const cp::World w = cp::generateWorld(880017, i).world;
    const cp::PathPlanner paths(w);
    const cp::Planner p(w, cp::PlannerOptions{}, 1);
    const std::vector<bool> all(w.colors.size(), true);
    for (const auto& name : w.schedule.colors) {
      const auto t = p.bestTargetPose(w.colorIndex(name), w.start, all);
      if (!t.ok) continue;
      const Eigen::Vector2d at(t.pose.x, t.pose.y);
      EXPECT_GE(paths.clearanceAt(at), paths.robotRadius() - 0.05) << w.name << " " << name;
      EXPECT_TRUE(paths.connected(Eigen::Vector2d(w.start.x, w.start.y), at)) << w.name << " " << name;
      const auto path = paths.plan(Eigen::Vector2d(w.start.x, w.start.y), at, paths.robotRadius() + 0.1);
      for (size_t k = 1; k + 1 < path.size(); ++k)
        EXPECT_GE(paths.clearanceAt(path[k]), paths.robotRadius() + 0.1 - 0.05) << w.name << " " << name;
    }
  }
}

TEST(PlannerRecovery, WiderClearanceKeepsThePathFartherFromWalls) {
  // Along a wall: the path asked for 0.35 m keeps at least that, the one at the radius may come closer.
  const cp::World w = defaultWorld();
  const cp::PathPlanner paths(w);
  const double hy = w.field.width / 2 + w.field.border;
  const Eigen::Vector2d a(-1.5, hy - 0.4), b(1.5, hy - 0.4);
  EXPECT_FALSE(paths.free(a, 0.45));
  const auto wide = paths.plan(a, b, 0.45);
  ASSERT_FALSE(wide.empty());
  double minWide = 1e9;
  for (size_t k = 0; k + 1 < wide.size(); ++k)
    for (int s = 0; s <= 20; ++s) {
      const Eigen::Vector2d q = wide[k] + (wide[k + 1] - wide[k]) * (s / 20.0);
      if (k == 0 && (q - a).norm() < 0.2) continue;  // leaving the too-close start
      minWide = std::min(minWide, paths.clearanceAt(q));
    }
  EXPECT_GE(minWide, 0.45 - 0.05);
}

}  // namespace
