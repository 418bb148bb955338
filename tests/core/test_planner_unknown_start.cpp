// Unknown start (issue 13): the planner is not told the start, bootstraps the floor and
// line colors without a pose and localizes globally; known-start runs are unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "chromaplan/localization/particle_modes.hpp"
#include "chromaplan/plan/path_planner.hpp"
#include "chromaplan/plan/planner.hpp"
#include "chromaplan/run/learning_run.hpp"
#include "chromaplan/run/unknown_start.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/world_generator.hpp"
#include "chromaplan/world/world_io.hpp"
#include "cli_test_support.hpp"

namespace fs = std::filesystem;

namespace {

cp::World defaultWorld() {
  return cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / "tmp_unknown_start" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

bool sameParticles(const cp::Planner& a, const cp::Planner& b) {
  const auto& pa = a.localization().particles();
  const auto& pb = b.localization().particles();
  if (pa.size() != pb.size()) return false;
  for (size_t i = 0; i < pa.size(); ++i)
    if (pa[i].pose.x != pb[i].pose.x || pa[i].pose.y != pb[i].pose.y || pa[i].pose.theta != pb[i].pose.theta ||
        pa[i].weight != pb[i].weight)
      return false;
  return true;
}

// A learning run from an unknown start: the robot put at a random legal pose of `w`.
cp::LearnRunResult unknownStartRun(cp::World w, uint64_t startSeed, uint64_t simSeed, double maxRobotTime) {
  w.start = cp::randomLegalStart(w, startSeed);
  cp::LearnRunOptions opt;
  opt.sim.seed = simSeed;
  opt.planner.unknownStart = true;
  opt.maxRobotTime = maxRobotTime;
  return cp::runLearning(w, opt);
}

}  // namespace

TEST(UnknownStart, PlannerInitialBeliefDoesNotDependOnTheWorldStart) {
  cp::World a = defaultWorld(), b = defaultWorld();
  b.start = cp::Pose2{1.3, -0.7, 2.0};
  cp::PlannerOptions opt;
  opt.unknownStart = true;
  const cp::Planner pa(a, opt, 7), pb(b, opt, 7);
  EXPECT_TRUE(sameParticles(pa, pb));
  EXPECT_EQ(pa.world().start.x, 0);
  EXPECT_EQ(pb.world().start.x, 0);  // the planner's copy holds no start at all
  EXPECT_EQ(pb.world().start.theta, 0);
  EXPECT_EQ(pa.state().phase, cp::PlannerPhase::Bootstrap);
  // The cloud covers the carpet: its position spread is metres, not centimetres.
  const Eigen::Matrix3d c = pa.localization().covariance();
  EXPECT_GT(std::sqrt(c(0, 0) + c(1, 1)), 1.0);
  // A known start is trusted: there the belief does depend on it.
  opt.unknownStart = false;
  const cp::Planner ka(a, opt, 7), kb(b, opt, 7);
  EXPECT_FALSE(sameParticles(ka, kb));
}

TEST(UnknownStart, WorldsWithoutCarpetOrLinesAreRefused) {
  const cp::World w = defaultWorld();
  EXPECT_EQ(cp::Planner::unknownStartProblem(w), "");
  cp::World noLines = w;
  noLines.objects.erase(std::remove_if(noLines.objects.begin(), noLines.objects.end(),
                                       [](const cp::WorldObject& o) { return o.kind == cp::ObjectKind::Line; }),
                        noLines.objects.end());
  EXPECT_NE(cp::Planner::unknownStartProblem(noLines).find("no field lines"), std::string::npos);
  cp::World noCarpet = w;
  noCarpet.objects.erase(std::remove_if(noCarpet.objects.begin(), noCarpet.objects.end(),
                                        [](const cp::WorldObject& o) { return o.kind == cp::ObjectKind::Carpet; }),
                         noCarpet.objects.end());
  EXPECT_NE(cp::Planner::unknownStartProblem(noCarpet).find("no carpet"), std::string::npos);
  const cp::World home = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/home_room.json");
  EXPECT_NE(cp::Planner::unknownStartProblem(home), "");
}

TEST(UnknownStart, ParticleModesSeparatesTwoClusters) {
  std::vector<cp::Particle> ps;
  for (int i = 0; i < 60; ++i) ps.push_back({cp::Pose2{1.0 + 0.01 * (i % 5), 0.5, 0.1}, 1.0});
  for (int i = 0; i < 40; ++i) ps.push_back({cp::Pose2{-1.0, -0.5 - 0.01 * (i % 4), 0.1 + cp::kPi}, 1.0});
  const auto modes = cp::particleModes(ps);
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_NEAR(modes[0].weight, 0.6, 1e-9);
  EXPECT_NEAR(modes[1].weight, 0.4, 1e-9);
  EXPECT_NEAR(modes[0].pose.x, 1.02, 0.01);
  EXPECT_NEAR(modes[1].pose.x, -1.0, 0.01);
  EXPECT_LT(modes[0].sdXY, 0.05);
  // The transform between the modes maps one onto the other.
  const cp::PlaneTransform T = cp::transformBetween(modes[0].pose, modes[1].pose);
  const cp::Pose2 q = T.apply(modes[0].pose);
  EXPECT_NEAR(q.x, modes[1].pose.x, 1e-9);
  EXPECT_NEAR(q.y, modes[1].pose.y, 1e-9);
  const cp::Pose2 back = T.inverse().apply(q);
  EXPECT_NEAR(back.x, modes[0].pose.x, 1e-9);
  EXPECT_NEAR(back.theta, modes[0].pose.theta, 1e-9);
}

TEST(UnknownStart, RandomStartsAreLegalAndSeeded) {
  const cp::World w = defaultWorld();
  const cp::PathPlanner paths(w);
  double spread = 0;
  for (uint64_t s = 1; s <= 20; ++s) {
    const cp::Pose2 p = cp::randomLegalStart(w, s);
    EXPECT_TRUE(paths.free(Eigen::Vector2d(p.x, p.y), paths.robotRadius())) << s;
    const cp::Pose2 again = cp::randomLegalStart(w, s);
    EXPECT_EQ(p.x, again.x);
    EXPECT_EQ(p.theta, again.theta);
    spread += std::hypot(p.x - w.start.x, p.y - w.start.y);
  }
  EXPECT_GT(spread / 20, 0.5);  // not the world's start
}

TEST(UnknownStart, KnownStartLogIsTheOneWithoutTheOption) {
  // The option off must be exactly the behaviour without it: same log bytes, and no
  // unknown-start record in it.
  const cp::World w = defaultWorld();
  const fs::path dir = scratch("known");
  cp::LearnRunOptions a;
  a.sim.seed = 3;
  a.maxRobotTime = 20;
  a.logPath = (dir / "a.cplog").string();
  cp::LearnRunOptions b = a;
  b.planner.unknownStart = false;
  b.logPath = (dir / "b.cplog").string();
  cp::runLearning(w, a);
  cp::runLearning(w, b);
  const std::string la = slurp(a.logPath), lb = slurp(b.logPath);
  ASSERT_FALSE(la.empty());
  EXPECT_EQ(la, lb);
  EXPECT_EQ(la.find("unknown_start"), std::string::npos);
  EXPECT_EQ(la.find("bootstrap"), std::string::npos);
}

TEST(UnknownStart, BootstrapLearnsFloorAndLinesAndTakesAFixOnAGeneratedWorld) {
  // A generated world (not a bundled one), the robot put at a random legal pose.
  const cp::LearnRunResult r = unknownStartRun(cp::generateWorld(424242, 0).world, 99, 5, 60);
  ASSERT_TRUE(r.unknownStart);
  for (const auto& c : r.colors)
    if (c.name == "green" || c.name == "white") {
      EXPECT_TRUE(c.learnt) << c.name << ": " << c.failure;
    }
  const cp::FixOutcome o = cp::fixOutcome(r);
  ASSERT_TRUE(o.fixed) << r.bootstrap.note;
  EXPECT_LE(o.fixTime, 45);
  std::printf("  fix at %.1f s, error %.3f m / %.1f deg, %d mode(s), symmetric %d\n", o.fixTime, o.errorXY,
              o.errorTheta * 180 / cp::kPi, r.bootstrap.modesAtFix, r.bootstrap.symmetric);
  // The fix is either right or one of the modes the planner keeps as a hypothesis.
  if (o.wrongMode) {
    EXPECT_FALSE(r.bootstrap.hypotheses.empty());
  } else {
    EXPECT_LT(o.errorXY, 0.15);
  }
}

TEST(UnknownStartCli, BadInputExitsTwoBeforeAnyRun) {
  using cp::test::quote;
  const fs::path dir = cp::test::scratchDir("unknown_start_cli");
  const std::string world = std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json";
  // With a static camera: refused.
  auto r = cp::test::runCli("learn " + quote(world) + " --unknown-start --camera " + quote(dir / "none.png") +
                                " --camera-pose 0,0,1,0,0,0 --out " + quote(dir / "cam"),
                            dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--unknown-start"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "cam"));
  // A world with nothing to bootstrap from (no field lines): refused before any run.
  const std::string home = std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/home_room.json";
  r = cp::test::runCli("learn " + quote(home) + " --unknown-start --out " + quote(dir / "home"), dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("home_room.json: --unknown-start:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "home"));
  r = cp::test::runCli("eval " + quote(home) + " --unknown-start --trials 1 --json " + quote(dir / "e.json"), dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir / "e.json"));
}

TEST(UnknownStart, ReplayOfAnUnknownStartLogReproducesTheRun) {
  // The log says the start was unknown; a replay must not trust the world's start either.
  const cp::World w = cp::generateWorld(424243, 1).world;
  const fs::path dir = scratch("replay");
  cp::LearnRunOptions opt;
  opt.sim.seed = 8;
  opt.planner.unknownStart = true;
  opt.maxRobotTime = 40;
  opt.logPath = (dir / "run.cplog").string();
  const cp::LearnRunResult live = cp::runLearning(w, opt);
  const cp::LearnRunResult again = cp::replayLearning(w, opt.logPath);
  ASSERT_TRUE(again.unknownStart);
  EXPECT_EQ(again.bootstrap.fixAt, live.bootstrap.fixAt);
  EXPECT_EQ(again.bootstrap.fixPose.x, live.bootstrap.fixPose.x);
  ASSERT_EQ(again.colors.size(), live.colors.size());
  for (size_t i = 0; i < live.colors.size(); ++i) {
    EXPECT_EQ(again.colors[i].learnt, live.colors[i].learnt) << live.colors[i].name;
    EXPECT_EQ(again.colors[i].pixelsAccepted, live.colors[i].pixelsAccepted) << live.colors[i].name;
  }
  EXPECT_NE(slurp(opt.logPath).find("\"unknown_start\""), std::string::npos);
}

TEST(UnknownStart, TrulySymmetricWorldIsReportedAmbiguousAndItsColorsAreRight) {
  // Geometry and colors the same under a half turn (both goals yellow, beacons mirrored, no
  // clutter): nothing can tell the pose from its mirror. The run must say so, keep the mirror
  // alive, and learn every color only where both poses agree on it.
  const cp::LearnRunResult r = unknownStartRun(
      cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/tests/data/symmetric_field.json"), 31, 12, 200);
  ASSERT_TRUE(r.unknownStart);
  EXPECT_TRUE(r.bootstrap.symmetric);
  const cp::FixOutcome o = cp::fixOutcome(r);
  ASSERT_TRUE(o.fixed) << r.bootstrap.note;
  EXPECT_TRUE(o.ambiguous);
  EXPECT_TRUE(r.bootstrap.switches.empty());
  // Every alive hypothesis reads each learnt color as itself: nothing was learnt where the modes disagree.
  for (const auto& h : r.bootstrap.hypotheses) {
    if (!h.alive) continue;
    for (const auto& c : r.colors) {
      if (c.learnt) {
        EXPECT_EQ(h.relabel[c.colorIndex], c.colorIndex) << c.name;
      }
    }
  }
  int learnt = 0;
  for (const auto& c : r.colors) learnt += c.learnt;
  EXPECT_GE(learnt, 3);
  // The report says the world is ambiguous and claims no single pose.
  const nlohmann::json j = cp::unknownStartJson(r);
  EXPECT_TRUE(j.at("ambiguous_at_end").get<bool>());
  EXPECT_FALSE(j.at("pose_claimed").get<bool>());
  EXPECT_NE(cp::unknownStartSection(r).find("ambiguous"), std::string::npos);
}

TEST(UnknownStart, FloorAndLineColorsComeFromTheWorldModelNotTheirNames) {
  // The default field with its carpet and line colors renamed: still a field to bootstrap
  // from, and the line distance field is the one of the original names.
  const cp::World w = defaultWorld();
  cp::World renamed = w;
  renamed.colors[static_cast<size_t>(w.colorIndex("green"))].name = "turf";
  renamed.colors[static_cast<size_t>(w.colorIndex("white"))].name = "chalk";
  EXPECT_EQ(cp::Planner::unknownStartProblem(renamed), "");
  const cp::ParticleFilter a(w, cp::ParticleFilterOptions{}, 1), b(renamed, cp::ParticleFilterOptions{}, 1);
  for (double x = -2.0; x <= 2.0; x += 0.37)
    for (double y = -1.5; y <= 1.5; y += 0.41) EXPECT_EQ(a.lineDistance(x, y), b.lineDistance(x, y)) << x << ", " << y;
  // A room without lines (home_room) is refused with the reason.
  const cp::World home = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/home_room.json");
  EXPECT_NE(cp::Planner::unknownStartProblem(home).find("no field lines"), std::string::npos);
}

TEST(UnknownStart, AColorLearntFromAnotherLearntColorsSurfaceIsNotKept) {
  // A generated world (development seeds of session 11: worlds 91823, eval 17389, trial of
  // gen_91823_6) whose fix is the mirror of the truth: the chosen mode puts the yellow goal where
  // the robot in fact sees carpet, and the base code learnt "yellow" from the carpet (Valid()
  // passed on its second try) and kept it to the end. A color learnt alike another learnt color
  // came from that color's surface; it must not be kept.
  // Through its file, as `worlds generate` writes it and eval reads it.
  const fs::path file = scratch("alike") / "gen_91823_6.json";
  cp::saveWorld(cp::generateWorld(91823, 6).world, file.string());
  cp::World w = cp::loadWorld(file.string());
  w.start = cp::Pose2{-3.1485509229350885, 2.7789490955192337, 1.0792961796400773};
  cp::LearnRunOptions opt;
  opt.sim.seed = 886724790809066521ull;
  opt.planner.unknownStart = true;
  const cp::LearnRunResult r = cp::runLearning(w, opt);
  ASSERT_TRUE(r.unknownStart);
  int learnt = 0;
  for (const auto& a : r.colors) {
    if (!a.learnt) continue;
    ++learnt;
    const cp::color::GaussStats& x = r.models.at(static_cast<cp::color::Label>(a.colorIndex + 1)).stats;
    for (const auto& b : r.colors) {
      if (!b.learnt || b.colorIndex <= a.colorIndex) continue;
      const cp::color::GaussStats& y = r.models.at(static_cast<cp::color::Label>(b.colorIndex + 1)).stats;
      const bool alike =
          std::hypot(x.mean(1) - y.mean(1), x.mean(2) - y.mean(2)) <= 12 && std::abs(x.mean(0) - y.mean(0)) <= 40;
      EXPECT_FALSE(alike) << a.name << " and " << b.name << " were both kept, learnt alike";
    }
  }
  EXPECT_GE(learnt, 2);  // the floor and the lines at least
}

TEST(UnknownStart, AColorWhoseLabelsContradictThePoseInUseIsForgottenNotKept) {
  // Development trial gen_91823_3 (worlds 91823, eval 17389): the fix is the mirror of the truth
  // and the settling turn drops the true mode, so the run goes on in the mirror: "blue" is learnt
  // from the yellow goal. Base kept it to the end. Its labels then fall mostly where the pose in
  // use has no blue region (the beacons are not mirrored): it must be forgotten, reported, and
  // not learnt again from the same goal.
  const fs::path file = scratch("contradicted") / "gen_91823_3.json";
  cp::saveWorld(cp::generateWorld(91823, 3).world, file.string());
  cp::World w = cp::loadWorld(file.string());
  w.start = cp::Pose2{-0.47878942827881676, 0.39152580673362625, -2.8955054129048534};
  cp::LearnRunOptions opt;
  opt.sim.seed = 8482868520719455591ull;
  opt.planner.unknownStart = true;
  const cp::LearnRunResult r = cp::runLearning(w, opt);
  ASSERT_TRUE(r.unknownStart);
  ASSERT_TRUE(cp::fixOutcome(r).finalWrongMode);  // the scenario: the run ends in the mirror mode
  bool blueContradicted = false;
  for (const auto& c : r.bootstrap.contradicted) {
    blueContradicted |= c.color == "blue";
    EXPECT_LT(c.onRegion, 0.3) << c.color;
    EXPECT_GE(c.pixels, 2000) << c.color;
  }
  EXPECT_TRUE(blueContradicted);
  for (const auto& c : r.colors)
    if (c.name == "blue") {
      EXPECT_FALSE(c.learnt) << "blue, learnt from the yellow goal under the mirror mode, was kept";
    }
  EXPECT_NE(cp::unknownStartSection(r).find("color contradicted"), std::string::npos);
  EXPECT_FALSE(cp::unknownStartJson(r).at("colors_contradicted").empty());
}
