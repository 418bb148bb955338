// `worlds generate`: random legal worlds, deterministic per seed, covering the
// documented distributions, with bad input refused before anything is written.
#include <gtest/gtest.h>

#include <set>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/constraints.hpp"
#include "chromaplan/world/world_generator.hpp"
#include "chromaplan/world/world_io.hpp"
#include "cli_test_support.hpp"

namespace {

using cp::test::quote;
using cp::test::runCli;
using cp::test::scratchDir;

TEST(WorldGenerator, SameSeedAndIndexGiveTheSameWorldAndIndicesDiffer) {
  const auto a = cp::generateWorld(42, 3), b = cp::generateWorld(42, 3);
  EXPECT_EQ(a.json, b.json);
  EXPECT_NE(a.json, cp::generateWorld(42, 4).json);
  EXPECT_NE(a.json, cp::generateWorld(43, 3).json);
}

TEST(WorldGenerator, EveryWorldLoadsAndSatisfiesTheConstraintsAndTheDistributionsAreCovered) {
  std::set<int> beaconCounts;
  std::set<std::string> lights, layouts;
  double minLength = 1e9, maxLength = 0;
  int balls = 0, nearWall = 0;
  for (int i = 0; i < 150; ++i) {
    const auto g = cp::generateWorld(2026, i);
    const cp::World w = cp::parseWorld(g.json, "world " + std::to_string(i));  // an independent re-load
    ASSERT_TRUE(cp::checkConstraints(w).empty()) << g.world.description;
    int beacons = 0;
    for (const auto& o : w.objects) {
      beacons += o.kind == cp::ObjectKind::Beacon;
      balls += o.kind == cp::ObjectKind::Ball;
    }
    beaconCounts.insert(beacons);
    lights.insert(w.illuminations.front().name);
    minLength = std::min(minLength, w.field.length);
    maxLength = std::max(maxLength, w.field.length);
    for (const char* l : {"goals at the ends", "goals on the sides", "goals in opposite corners"})
      if (w.description.find(l) != std::string::npos) layouts.insert(l);
    const double cx = w.field.length / 2 + w.field.border, cy = w.field.width / 2 + w.field.border;
    EXPECT_LE(std::abs(w.start.x), cx - 0.2 + 1e-9);
    EXPECT_LE(std::abs(w.start.y), cy - 0.2 + 1e-9);
    nearWall += std::min(cx - std::abs(w.start.x), cy - std::abs(w.start.y)) < 0.5;
    EXPECT_NE(w.description.find("of seed 2026"), std::string::npos);
  }
  EXPECT_EQ(beaconCounts, (std::set<int>{2, 3, 4, 5, 6}));
  EXPECT_EQ(lights.size(), 5u);
  EXPECT_EQ(layouts.size(), 3u);
  EXPECT_LT(minLength, 5.0);
  EXPECT_GT(maxLength, 8.4);
  EXPECT_GT(balls, 10);
  EXPECT_GT(nearWall, 10);  // corners and walls are part of the start distribution
}

TEST(WorldGenerator, AnImpossibleDistributionSaysHowManyDrawsFailedAndWhy) {
  cp::WorldGeneratorOptions opt;
  opt.maxLength = opt.minLength;
  opt.maxWidth = opt.minWidth;
  opt.minBeacons = opt.maxBeacons = 20;  // 20 beacons 600 mm apart do not fit on 5 x 3.6 m
  opt.maxDraws = 30;
  try {
    cp::generateWorld(1, 0, opt);
    FAIL() << "expected an error";
  } catch (const cp::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("impossible distribution"), std::string::npos) << m;
    EXPECT_NE(m.find("all 30 draws"), std::string::npos) << m;
    EXPECT_NE(m.find("600 mm rule"), std::string::npos) << m;
  }
}

TEST(WorldsGenerateCli, WritesTheWorldsAndAManifestThatEvalSkips) {
  const auto dir = scratchDir("worlds_cli");
  const auto out = dir / "gen";
  const auto r = runCli("worlds generate --count 5 --seed 9 --out " + quote(out), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  int json = 0;
  for (const auto& e : cp::test::fs::directory_iterator(out)) json += e.path().extension() == ".json";
  EXPECT_EQ(json, 5);
  EXPECT_TRUE(cp::test::fs::exists(out / "generated.md"));
  EXPECT_EQ(cp::test::slurp(out / "gen_9_2.json"), cp::generateWorld(9, 2).json);
  // A second run over it needs --force, and then gives the same files.
  EXPECT_EQ(runCli("worlds generate --count 5 --seed 9 --out " + quote(out), dir).code, 2);
  EXPECT_EQ(runCli("worlds generate --count 3 --seed 9 --out " + quote(out) + " --force", dir).code, 0);
  EXPECT_FALSE(cp::test::fs::exists(out / "gen_9_4.json"));
  EXPECT_EQ(cp::test::slurp(out / "gen_9_2.json"), cp::generateWorld(9, 2).json);
}

TEST(WorldsGenerateCli, BadInputExitsTwoAndWritesNothing) {
  const auto dir = scratchDir("worlds_cli");
  const auto out = dir / "gen";
  for (const std::string bad : {"--count 0 --seed 1", "--count -3 --seed 1", "--count abc --seed 1",
                                "--count 2 --seed x", "--count 2", "--count 2 --seed 1 --beacons 5:2",
                                "--count 2 --seed 1 --length 4.4:4.4 --width 2.9:2.9 --beacons 20:20 --max-draws 5"}) {
    const auto r = runCli("worlds generate " + bad + " --out " + quote(out), dir);
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.err;
    EXPECT_FALSE(cp::test::fs::exists(out)) << bad;
    EXPECT_FALSE(r.err.empty()) << bad;
  }
  // A non-empty directory that this command did not write is never replaced, even with --force.
  cp::test::fs::create_directories(out);
  { std::ofstream(out / "mine.txt") << "keep"; }
  EXPECT_EQ(runCli("worlds generate --count 1 --seed 1 --out " + quote(out), dir).code, 2);
  const auto forced = runCli("worlds generate --count 1 --seed 1 --out " + quote(out) + " --force", dir);
  EXPECT_EQ(forced.code, 2);
  EXPECT_NE(forced.err.find("generated.md"), std::string::npos) << forced.err;
  EXPECT_EQ(cp::test::slurp(out / "mine.txt"), "keep");
}

}  // namespace
