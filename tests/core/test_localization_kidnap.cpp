// The kidnapped robot: in the middle of a simulated walk (cp::RobotModel in the
// solid world, rendered labels, every color known) the true pose jumps by 1 m and
// 60 degrees without telling the filter. The filter must notice that it is lost and
// re-localize by sensor resetting to within 10 cm and 5 degrees within 10 s of robot
// time once two known landmarks have been seen. Worlds: the default one and
// generated ones (seed 880017), never tuned on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "chromaplan/localization/localization.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/collision.hpp"
#include "chromaplan/world/world_generator.hpp"
#include "chromaplan/world/world_io.hpp"
#include "sim_observe_support.hpp"

namespace {

using cp::kPi;
constexpr double kDeg = kPi / 180;
constexpr double kKidnapAt = 6.0, kMaxAfter = 30.0;

// A slow circle with the head scanning wide: the robot stays near where it is.
cp::WalkCommand command(double t) {
  cp::WalkCommand c;
  c.forward = 0.08;
  c.turn = 0.25;
  c.headTarget.pan = 1.3 * std::sin(2 * kPi * t / 5.0);
  c.headTarget.tilt = -0.2;
  return c;
}

// Whether the body can drive the whole circle of command() from `p` without touching anything
// (a robot pinned against a wall while its odometry turns is the blocked case, not this one).
bool circleFree(const cp::BodyCollider& body, const cp::Pose2& p) {
  const double radius = 0.08 / 0.25;
  const Eigen::Vector2d c(p.x - radius * std::sin(p.theta), p.y + radius * std::cos(p.theta));
  for (int k = 0; k < 24; ++k) {
    const double a = p.theta - kPi / 2 + k * kPi / 12;
    if (body.collides(cp::Pose2{c.x() + radius * std::cos(a), c.y() + radius * std::sin(a), a + kPi / 2})) return false;
  }
  return true;
}

// The pose 1 m and 60 degrees away that the body can stand and walk at (first legal direction).
std::optional<cp::Pose2> kidnapPose(const cp::World& w, const cp::BodyCollider& body, const cp::Pose2& from) {
  const double hx = w.field.length / 2 + w.field.border - 0.3, hy = w.field.width / 2 + w.field.border - 0.3;
  for (int k = 0; k < 16; ++k) {
    const double a = from.theta + k * kPi / 8;
    const cp::Pose2 p{from.x + std::cos(a), from.y + std::sin(a),
                      cp::wrapAngle(from.theta + (k % 2 ? -1 : 1) * kPi / 3)};
    if (std::abs(p.x) < hx && std::abs(p.y) < hy && circleFree(body, p)) return p;
  }
  return std::nullopt;
}

struct KidnapResult {
  bool kidnapped = false;
  bool lostBefore = false;          // a false alarm before the kidnap
  bool noticed = false;             // lost() after the kidnap
  double twoSeen = -1;              // first time after the kidnap that two known landmarks had been sighted
  double recovered = -1;            // from then on the error stayed within 10 cm and 5 degrees for 2 s
  double cleared = -1;              // after the kidnap, the first time the filter stopped calling itself lost
  bool clearedWrong = false;        // ... while its estimate was more than 30 cm or 10 degrees off
  double finalXY = 0, finalTh = 0;  // at the end of the walk, for the record
};

KidnapResult runKidnap(const cp::World& w, uint64_t seed) {
  cp::RobotConfig rc;
  cp::BodyCollider body(w, rc.body);
  cp::RobotModel robot(rc, w.start);
  robot.setCollider(&body);
  std::mt19937_64 rng(seed);
  cp::CameraSimulator sim(w, w.illuminations.front(), cp::SimulatorConfig{});
  cp::ParticleFilter pf(w, {}, seed + 1000);
  pf.reset(w.start, 0.02, 0.02);
  const std::vector<bool> known(w.colors.size(), true);
  const double dt = 1.0 / 30;
  KidnapResult r;
  std::set<int> seen;
  std::vector<std::pair<double, bool>> track;  // after the kidnap: (time, within 10 cm and 5 degrees)
  for (int k = 0;; ++k) {
    const double t = k * dt;
    // Walk on until 12 s after two known landmarks were seen (at most kMaxAfter after the kidnap).
    if (t > kKidnapAt + kMaxAfter || (r.twoSeen >= 0 && t > r.twoSeen + 12.0)) break;
    if (!r.kidnapped && t >= kKidnapAt) {
      const auto p = kidnapPose(w, body, robot.truePose());
      if (!p) return r;
      robot.setTruePose(*p);  // the filter is not told
      r.kidnapped = true;
    }
    const cp::HeadAngles prev = robot.head();
    const bool wasBlocked = robot.blocked();
    pf.predict(robot.step(command(t), dt, rng));
    if (robot.blocked() && !wasBlocked) pf.notifyBlocked();  // as the planner is told of a contact
    if (k % 3 != 0) continue;
    const cp::Observations obs = cp::test::observeAfterStep(w, sim, robot, prev, dt, seed * 7919 + k, known);
    pf.update(obs);
    if (std::getenv("CP_KIDNAP_TRACE") && std::strtoull(std::getenv("CP_KIDNAP_TRACE"), nullptr, 10) == seed) {
      const cp::Pose2 e = pf.estimate(), g = robot.truePose();
      std::printf(
          "t %5.2f true %5.2f %5.2f %6.1f est %5.2f %5.2f %6.1f lm %zu expl %.2f ess %.0f lost %d sus %d sight %d "
          "sd %.2f m %.2f rad\n",
          t, g.x, g.y, g.theta / kDeg, e.x, e.y, e.theta / kDeg, obs.landmarks.size(), pf.explainedFraction(),
          pf.effectiveSampleSize(), pf.lost(), pf.suspect(), pf.sightings().distinct(),
          std::sqrt(pf.covariance()(0, 0) + pf.covariance()(1, 1)), std::sqrt(pf.covariance()(2, 2)));
      for (const auto& o : obs.landmarks) {
        // From the true pose, the candidate that predicts the observation best.
        double b = 0, d = 0, best = 1e300;
        int obj = -1;
        for (int c : o.candidates) {
          double cb = 0, cd = 0;
          cp::ParticleFilter::predictLandmark(cp::landmarkPoint(w, c), g, &cb, &cd);
          const double q = std::pow(cp::wrapAngle(o.bearing - cb) / o.sigmaBearing, 2) +
                           std::pow((o.distance - cd) / o.sigmaDistance, 2);
          if (q < best) std::tie(best, obj, b, d) = std::tie(q, c, cb, cd);
        }
        std::printf(
            "    obj %d (%zu cand, true %d) b %.1f (true %.1f, sd %.1f) d %.2f (true %.2f sd %.2f) q %.1f clipped %d\n",
            o.objectIndex, o.candidates.size(), obj, o.bearing / kDeg, b / kDeg, o.sigmaBearing / kDeg, o.distance, d,
            o.sigmaDistance, best, o.clipped);
      }
    }
    if (!r.kidnapped) {
      r.lostBefore = r.lostBefore || pf.lost();
      continue;
    }
    if (r.noticed && !pf.lost() && r.cleared < 0) {
      r.cleared = t;
      const cp::Pose2 e = pf.estimate(), g = robot.truePose();
      r.clearedWrong = std::hypot(e.x - g.x, e.y - g.y) > 0.3 || std::abs(cp::wrapAngle(e.theta - g.theta)) > 10 * kDeg;
    }
    r.noticed = r.noticed || pf.lost();
    for (const auto& o : obs.landmarks)
      if (o.objectIndex >= 0) seen.insert(o.objectIndex);
    if (r.twoSeen < 0 && seen.size() >= 2) r.twoSeen = t;
    const cp::Pose2 e = pf.estimate(), g = robot.truePose();
    const double exy = std::hypot(e.x - g.x, e.y - g.y), eth = std::abs(cp::wrapAngle(e.theta - g.theta));
    track.push_back({t, exy < 0.10 && eth < 5 * kDeg});
    r.finalXY = exy;
    r.finalTh = eth;
  }
  // Re-localized: the first image from which the error stays within 10 cm and 5 degrees
  // for 2 s (a later slip event is a new disturbance, not a failed recovery).
  for (size_t i = 0; i < track.size() && r.recovered < 0; ++i) {
    bool holds = track[i].second;
    size_t j = i;
    for (; holds && j < track.size() && track[j].first < track[i].first + 2.0; ++j) holds = track[j].second;
    if (holds && j < track.size()) r.recovered = track[i].first;
  }
  return r;
}

void expectRecovers(const cp::World& w, uint64_t seed) {
  const KidnapResult r = runKidnap(w, seed);
  ASSERT_TRUE(r.kidnapped) << w.name << ": no legal pose 1 m away";
  std::printf(
      "  %-16s seed %d: noticed %d, two landmarks seen at %.1f s, within 10 cm / 5 deg from %.1f s, "
      "final %.1f cm / %.1f deg\n",
      w.name.c_str(), static_cast<int>(seed), r.noticed, r.twoSeen, r.recovered, 100 * r.finalXY, r.finalTh / kDeg);
  EXPECT_FALSE(r.lostBefore) << w.name << " seed " << seed << ": lost before the kidnap";
  EXPECT_TRUE(r.noticed) << w.name << " seed " << seed;
  ASSERT_GE(r.twoSeen, 0) << w.name << " seed " << seed << ": never saw two landmarks";
  EXPECT_GE(r.recovered, 0) << w.name << " seed " << seed << ": never re-localized";
  EXPECT_LE(r.recovered, r.twoSeen + 10.0) << w.name << " seed " << seed;
}

TEST(LocalizationKidnap, DefaultWorldRelocalizesWithinTenSeconds) {
  const cp::World w = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  for (uint64_t seed : {1u, 2u, 3u}) expectRecovers(w, seed);
}

TEST(LocalizationKidnap, GeneratedWorldsRelocalizeWithinTenSeconds) {
  for (int i = 0; i < 4; ++i) expectRecovers(cp::generateWorld(880017, i).world, 10 + i);
}

// Measurement on dev worlds, not a check: CP_KIDNAP_SWEEP="worldSeed count runSeed" runs the
// kidnap walk on generated worlds 0..count-1 (run seed runSeed + i) and prints each and the
// median / worst re-localization time after two landmarks were seen. Skipped without it.
TEST(LocalizationKidnap, DevWorldSweep) {
  const char* env = std::getenv("CP_KIDNAP_SWEEP");
  unsigned long long worldSeed = 0, runSeed = 0;
  int count = 0;
  if (!env || std::sscanf(env, "%llu %d %llu", &worldSeed, &count, &runSeed) != 3) GTEST_SKIP();
  std::vector<double> times;    // after two landmarks were seen; never re-localized: +inf
  std::vector<double> cleared;  // lost() ended, after two landmarks were seen; never: +inf
  int falseAlarms = 0, unnoticed = 0, skipped = 0, clearedWrong = 0;
  for (int i = 0; i < count; ++i) {
    const cp::World w = cp::generateWorld(worldSeed, i).world;
    const KidnapResult r = runKidnap(w, runSeed + i);
    if (!r.kidnapped || r.twoSeen < 0) {
      ++skipped;
      continue;
    }
    falseAlarms += r.lostBefore;
    unnoticed += !r.noticed;
    clearedWrong += r.clearedWrong;
    times.push_back(r.recovered >= 0 ? r.recovered - r.twoSeen : HUGE_VAL);
    if (r.noticed) cleared.push_back(r.cleared >= 0 ? r.cleared - r.twoSeen : HUGE_VAL);
    const auto since = [&](double t) { return t >= 0 ? std::to_string(t - r.twoSeen).substr(0, 5) + " s" : "never"; };
    std::printf(
        "  %-16s seed %llu: noticed %d, false alarm %d, two seen %.1f s after the kidnap; from then: "
        "re-localized %s, lost() ended %s; final %.1f cm / %.1f deg\n",
        w.name.c_str(), runSeed + i, r.noticed, r.lostBefore, r.twoSeen - kKidnapAt, since(r.recovered).c_str(),
        since(r.cleared).c_str(), 100 * r.finalXY, r.finalTh / kDeg);
  }
  std::sort(times.begin(), times.end());
  std::sort(cleared.begin(), cleared.end());
  if (!cleared.empty())
    std::printf("sweep: lost() ended after two landmarks were seen: median %.1f s, worst %.1f s (%zu noticed)\n",
                cleared[cleared.size() / 2], cleared.back(), cleared.size());
  ASSERT_FALSE(times.empty());
  int within10 = 0;
  for (double t : times) within10 += t <= 10.0;
  std::printf(
      "sweep: %zu runs (%d skipped), median %.1f s, worst %.1f s, within 10 s %d, never %d, false alarms %d, "
      "unnoticed %d, lost() ended at a wrong pose %d\n",
      times.size(), skipped, times[times.size() / 2], times.back(), within10,
      static_cast<int>(std::count(times.begin(), times.end(), HUGE_VAL)), falseAlarms, unnoticed, clearedWrong);
}

TEST(LocalizationKidnap, NoFalseAlarmWithoutAKidnap) {
  // The same walk untouched: the filter never calls itself lost.
  const cp::World w = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  cp::RobotConfig rc;
  cp::RobotModel robot(rc, w.start);
  std::mt19937_64 rng(5);
  cp::CameraSimulator sim(w, w.illuminations.front(), cp::SimulatorConfig{});
  cp::ParticleFilter pf(w, {}, 1005);
  pf.reset(w.start, 0.02, 0.02);
  const std::vector<bool> known(w.colors.size(), true);
  for (int k = 0; k < 600; ++k) {
    pf.predict(robot.step(command(k / 30.0), 1.0 / 30, rng));
    if (k % 3) continue;
    cv::Mat ycc, labels;
    sim.render(cp::Camera(rc.camera, cp::CameraPose::fromRobot(robot.truePose(), robot.head(), rc.head)),
               cp::CameraMotion{}, 5 * 7919 + k, ycc, &labels);
    pf.update(cp::recognizeObjects(
        w, known, labels, cp::Camera(rc.camera, cp::CameraPose::fromRobot(cp::Pose2{}, robot.head(), rc.head))));
    EXPECT_FALSE(pf.lost()) << "at " << k / 30.0 << " s: " << pf.lostReason();
  }
  EXPECT_EQ(pf.lostEpisodes(), 0);
}

}  // namespace
