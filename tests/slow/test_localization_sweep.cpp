// Slow localization statistics: many simulated 20 s runs (cp::RobotModel with
// slippage and slip events, rendered frames, ground-truth labels -> recognition
// -> particle filter), plus recovery from a wrong initial pose.
// The printed numbers are the ones quoted in docs/localization.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "../core/sim_observe_support.hpp"
#include "chromaplan/localization/localization.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

using cp::kPi;
constexpr double kDeg = kPi / 180;

cp::WalkCommand command(double t) {
  cp::WalkCommand c;
  if (t < 5) {
    c.forward = 0.25;
  } else if (t < 8) {
    c.forward = 0.15;
    c.turn = 0.6;
  } else if (t < 13) {
    c.forward = 0.25;
    c.turn = 0.05;
  } else if (t < 16) {
    c.forward = 0.1;
    c.turn = 0.9;
  } else {
    c.forward = 0.25;
    c.sideways = 0.05;
  }
  c.headTarget.pan = 1.0 * std::sin(2 * kPi * t / 4.0);
  c.headTarget.tilt = -0.25;
  return c;
}

struct Stats {
  double ex = 0, ey = 0, eth = 0;  // mean absolute errors over all frames after the first second
  int n = 0;
  double finalXY = 0, finalTh = 0, drXY = 0, maxXY = 0;
  double convergeTime = -1;  // first time the error stayed < 10 cm for the rest of the run
};

Stats run(const cp::World& w, uint64_t seed, const cp::Pose2& filterStart, double sigmaXY, double sigmaTh,
          double seconds = 20) {
  cp::RobotConfig rc;
  cp::RobotModel robot(rc, w.start);
  std::mt19937_64 rng(seed);
  cp::CameraSimulator sim(w, w.illuminations.front(), cp::SimulatorConfig{});
  cp::ParticleFilter pf(w, {}, seed + 1000);
  pf.reset(filterStart, sigmaXY, sigmaTh);
  const std::vector<bool> known(w.colors.size(), true);
  const double dt = 1.0 / 30;
  Stats s;
  double lastBad = 0;
  for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
    const double t = k * dt;
    const cp::HeadAngles prev = robot.head();
    pf.predict(robot.step(command(t), dt, rng));
    if (k % 3 != 0) continue;
    pf.update(cp::test::observeAfterStep(w, sim, robot, prev, dt, seed * 7919 + k, known));
    const cp::Pose2 e = pf.estimate(), g = robot.truePose();
    const double exy = std::hypot(e.x - g.x, e.y - g.y);
    if (std::getenv("CP_LOC_TRACE") && std::strtoull(std::getenv("CP_LOC_TRACE"), nullptr, 10) == seed)
      std::printf("t %5.2f true %5.2f %5.2f %6.1f est %5.2f %5.2f %6.1f err %5.1f ess %.0f inj %d wf %.3f ws %.3f\n", t,
                  g.x, g.y, g.theta / kDeg, e.x, e.y, e.theta / kDeg, 100 * exy, pf.effectiveSampleSize(),
                  pf.injectedCount(), pf.likelihoodFast(), pf.likelihoodSlow());
    if (exy >= 0.10) lastBad = t;
    if (t < 1) continue;
    s.ex += std::abs(e.x - g.x);
    s.ey += std::abs(e.y - g.y);
    s.eth += std::abs(cp::wrapAngle(e.theta - g.theta));
    s.maxXY = std::max(s.maxXY, exy);
    ++s.n;
  }
  const cp::Pose2 e = pf.estimate(), g = robot.truePose(), o = robot.odometryPose();
  s.finalXY = std::hypot(e.x - g.x, e.y - g.y);
  s.finalTh = std::abs(cp::wrapAngle(e.theta - g.theta));
  s.drXY = std::hypot(o.x - g.x, o.y - g.y);
  s.convergeTime = lastBad;
  return s;
}

}  // namespace

TEST(LocalizationSlow, TwentyFourRuns) {
  const cp::World w = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  double ex = 0, ey = 0, eth = 0, fin = 0, dr = 0, worstFinal = 0;
  int n = 0, runs = 0, goodFinal = 0;
  for (uint64_t seed = 1; seed <= 24; ++seed) {
    const Stats s = run(w, seed, w.start, 0.02, 0.02);
    ex += s.ex;
    ey += s.ey;
    eth += s.eth;
    n += s.n;
    fin += s.finalXY;
    dr += s.drXY;
    worstFinal = std::max(worstFinal, s.finalXY);
    goodFinal += s.finalXY < 0.10 && s.finalTh < 10 * kDeg;
    ++runs;
    std::printf("  seed %2d: final %.1f cm / %.1f deg, max %.1f cm, dead reckoning %.1f cm\n", static_cast<int>(seed),
                100 * s.finalXY, s.finalTh / kDeg, 100 * s.maxXY, 100 * s.drXY);
  }
  std::printf("  mean |error| over all frames: x %.1f cm, y %.1f cm, theta %.1f deg\n", 100 * ex / n, 100 * ey / n,
              eth / n / kDeg);
  std::printf("  final: mean %.1f cm, worst %.1f cm, %d/%d runs < 10 cm & 10 deg; dead reckoning mean %.1f cm\n",
              100 * fin / runs, 100 * worstFinal, goodFinal, runs, 100 * dr / runs);
  EXPECT_LT(ex / n, 0.06);
  EXPECT_LT(ey / n, 0.06);
  EXPECT_LT(eth / n, 5 * kDeg);
  EXPECT_GE(goodFinal, runs - 1);
  EXPECT_LT(fin / runs, 0.5 * dr / runs);
}

TEST(LocalizationSlow, RecoversFromAWrongInitialPose) {
  const cp::World w = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  int recovered = 0, runs = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    // The filter believes it starts 40 cm and 17 degrees away from the truth.
    const cp::Pose2 wrong{w.start.x + 0.3, w.start.y - 0.25, w.start.theta + 0.3};
    const Stats s = run(w, seed, wrong, 0.3, 0.3);
    std::printf("  seed %d: error < 10 cm from t = %.1f s on, final %.1f cm / %.1f deg\n", static_cast<int>(seed),
                s.convergeTime, 100 * s.finalXY, s.finalTh / kDeg);
    recovered += s.finalXY < 0.10 && s.convergeTime < 10;
    ++runs;
  }
  EXPECT_GE(recovered, runs - 1);
}
