// Monte-Carlo localization on a simulated run: cp::RobotModel with slippage
// drives a path, the simulator renders frames, ground-truth labels go through
// recognition (all colors known) and the particle filter tracks the pose.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "chromaplan/localization/localization.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/world/world_io.hpp"
#include "sim_observe_support.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

cp::World defaultWorld() {
  return cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

// The walk: a loop through the field with the head scanning left and right.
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
  c.headTarget.pan = 1.0 * std::sin(2 * 3.14159265358979323846 * t / 4.0);
  c.headTarget.tilt = -0.25;
  return c;
}

struct RunResult {
  cp::Pose2 truth, odometry, estimate;
  double meanErr = 0, maxErrLate = 0;
  int updates = 0, frames = 0, landmarks = 0, linePoints = 0;
  std::vector<cp::Particle> particles;
};

double dist(const cp::Pose2& a, const cp::Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}
double angErr(const cp::Pose2& a, const cp::Pose2& b) {
  return std::abs(cp::wrapAngle(a.theta - b.theta));
}

RunResult run(const cp::World& w, uint64_t seed, bool observe, double seconds = 20.0, int renderEvery = 3,
              uint64_t filterSeed = 7) {
  cp::RobotConfig rc;
  cp::RobotModel robot(rc, w.start);
  std::mt19937_64 rng(seed);
  cp::CameraSimulator sim(w, w.illuminations.front(), cp::SimulatorConfig{});
  cp::ParticleFilter pf(w, cp::ParticleFilterOptions{}, filterSeed);
  pf.reset(w.start, 0.02, 0.02);
  const std::vector<bool> known(w.colors.size(), true);
  const double dt = 1.0 / 30;
  const int steps = static_cast<int>(seconds / dt);
  RunResult r;
  double errSum = 0;
  int errN = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const cp::HeadAngles prevHead = robot.head();
    const cp::OdometryDelta odo = robot.step(command(t), dt, rng);
    pf.predict(odo);
    if (!observe || k % renderEvery != 0) continue;
    cp::Observations obs = cp::test::observeAfterStep(w, sim, robot, prevHead, dt, seed * 100003 + k, known);
    if (std::getenv("CP_LOC_NOLINES")) obs.lines.points.clear();
    if (std::getenv("CP_LOC_NOLM")) obs.landmarks.clear();
    ++r.frames;
    r.landmarks += static_cast<int>(obs.landmarks.size());
    r.linePoints += static_cast<int>(obs.lines.points.size());
    if (pf.update(obs)) ++r.updates;
    const double e = dist(pf.estimate(), robot.truePose());
    if (std::getenv("CP_LOC_TRACE"))
      std::printf("t %5.2f true %6.2f %6.2f %6.1f est err %5.1f cm %5.1f deg  dr %5.1f cm  lm %zu pts %zu ess %.0f\n",
                  t, robot.truePose().x, robot.truePose().y, robot.truePose().theta / kDeg, 100 * e,
                  angErr(pf.estimate(), robot.truePose()) / kDeg, 100 * dist(robot.odometryPose(), robot.truePose()),
                  obs.landmarks.size(), obs.lines.points.size(), pf.effectiveSampleSize());
    errSum += e;
    ++errN;
    if (t > seconds - 5) r.maxErrLate = std::max(r.maxErrLate, e);
  }
  r.truth = robot.truePose();
  r.odometry = robot.odometryPose();
  r.estimate = pf.estimate();
  r.meanErr = errN ? errSum / errN : 0;
  r.particles = pf.particles();
  return r;
}

const uint64_t kDriftSeed = std::getenv("CP_LOC_SEED")
                                ? std::strtoull(std::getenv("CP_LOC_SEED"), nullptr, 10)
                                : 8;  // a seed whose odometry drifts well beyond the filter's error

}  // namespace

TEST(Localization, ConvergesOnSimulatedRunAndBeatsDeadReckoning) {
  const cp::World w = defaultWorld();
  const RunResult r = run(w, kDriftSeed, true);
  const double e = dist(r.estimate, r.truth), eth = angErr(r.estimate, r.truth);
  const double dr = dist(r.odometry, r.truth), drth = angErr(r.odometry, r.truth);
  std::printf("  frames %d (updates %d), landmarks %d, line points %d\n", r.frames, r.updates, r.landmarks,
              r.linePoints);
  std::printf("  final error: filter %.1f cm / %.1f deg, dead reckoning %.1f cm / %.1f deg\n", 100 * e, eth / kDeg,
              100 * dr, drth / kDeg);
  std::printf("  mean filter error over the run %.1f cm, max in the last 5 s %.1f cm\n", 100 * r.meanErr,
              100 * r.maxErrLate);
  EXPECT_LT(e, 0.10);
  EXPECT_LT(eth, 10 * kDeg);
  EXPECT_GT(dr, 0.20) << "pick a seed where odometry drifts";
  EXPECT_LT(e, 0.5 * dr);
  EXPECT_LT(r.maxErrLate, 0.20);
}

TEST(Localization, NoObservationsIsDeadReckoning) {
  const cp::World w = defaultWorld();
  const RunResult r = run(w, kDriftSeed, false);
  const double e = dist(r.estimate, r.odometry), eth = angErr(r.estimate, r.odometry);
  std::printf("  filter vs odometry: %.1f cm / %.2f deg\n", 100 * e, eth / kDeg);
  EXPECT_LT(e, 0.05);
  EXPECT_LT(eth, 2 * kDeg);
  // An empty observation changes nothing.
  cp::ParticleFilter pf(w, {}, 1);
  pf.reset(w.start, 0.1, 0.1);
  const auto before = pf.particles();
  EXPECT_FALSE(pf.update(cp::Observations{}));
  for (size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(before[i].pose.x, pf.particles()[i].pose.x);
    EXPECT_EQ(before[i].weight, pf.particles()[i].weight);
  }
  // Standing still does not move or spread the particles.
  pf.predict(cp::OdometryDelta{});
  EXPECT_EQ(before[0].pose.y, pf.particles()[0].pose.y);
}

TEST(Localization, DeterministicForASeed) {
  const cp::World w = defaultWorld();
  const RunResult a = run(w, 5, true, 4.0, 3, 11);
  const RunResult b = run(w, 5, true, 4.0, 3, 11);
  const RunResult c = run(w, 5, true, 4.0, 3, 12);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  bool differ = false;
  for (size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_EQ(a.particles[i].pose.x, b.particles[i].pose.x);
    EXPECT_EQ(a.particles[i].pose.theta, b.particles[i].pose.theta);
    EXPECT_EQ(a.particles[i].weight, b.particles[i].weight);
    differ = differ || a.particles[i].pose.x != c.particles[i].pose.x;
  }
  EXPECT_TRUE(differ);
}

TEST(Localization, LandmarkUpdatePullsTowardsTruth) {
  // Synthetic observations: the robot is at `truth` but believes it is 40 cm off.
  const cp::World w = defaultWorld();
  cp::ParticleFilter pf(w, {}, 3);
  const cp::Pose2 truth{0.5, 0.2, 0.3};
  pf.reset(cp::Pose2{0.8, -0.1, 0.3}, 0.3, 0.15);
  cp::Observations obs;
  for (size_t i = 0; i < w.objects.size(); ++i) {
    if (!w.objects[i].landmark()) continue;
    cp::LandmarkObservation o;
    o.objectIndex = static_cast<int>(i);
    o.candidates = {o.objectIndex};
    o.kind = w.objects[i].kind;
    cp::ParticleFilter::predictLandmark(cp::landmarkPoint(w, o.objectIndex), truth, &o.bearing, &o.distance);
    o.sigmaBearing = 0.04;
    o.sigmaDistance = 0.1 * o.distance;
    obs.landmarks.push_back(o);
  }
  ASSERT_GE(obs.landmarks.size(), 4u);
  for (int k = 0; k < 10; ++k) {
    pf.predict(cp::OdometryDelta{0.001, 0, 0});
    pf.predict(cp::OdometryDelta{-0.001, 0, 0});
    ASSERT_TRUE(pf.update(obs));
  }
  const cp::Pose2 e = pf.estimate();
  std::printf("  synthetic landmarks: error %.1f cm / %.1f deg\n", 100 * dist(e, truth), angErr(e, truth) / kDeg);
  EXPECT_LT(dist(e, truth), 0.08);
  EXPECT_LT(angErr(e, truth), 4 * kDeg);
  const Eigen::Matrix3d C = pf.covariance();
  EXPECT_LT(std::sqrt(C(0, 0)), 0.15);
  EXPECT_GE(pf.resampleCount(), 1);
}

TEST(Localization, AmbiguousGoalUsesNearestCandidate) {
  // Both goals colored yellow: an observation with objectIndex -1 and both candidates.
  const cp::World w = defaultWorld();
  int gy = -1, gb = -1;
  for (size_t i = 0; i < w.objects.size(); ++i) {
    if (w.objects[i].id == "goal_yellow") gy = static_cast<int>(i);
    if (w.objects[i].id == "goal_blue") gb = static_cast<int>(i);
  }
  cp::ParticleFilter pf(w, {}, 4);
  const cp::Pose2 truth{-1.0, 0.1, 3.0};  // facing the blue goal
  pf.reset(cp::Pose2{-0.8, 0.0, 3.0}, 0.25, 0.1);
  cp::LandmarkObservation o;
  o.objectIndex = -1;
  o.candidates = {gy, gb};
  o.kind = cp::ObjectKind::Goal;
  cp::ParticleFilter::predictLandmark(cp::landmarkPoint(w, gb), truth, &o.bearing, &o.distance);
  o.sigmaBearing = 0.03;
  o.sigmaDistance = 0.1;
  cp::Observations obs;
  obs.landmarks.push_back(o);
  for (int k = 0; k < 5; ++k) pf.update(obs);
  const cp::Pose2 e = pf.estimate();
  // One landmark fixes distance and bearing (a circle of poses), not the full pose: check the
  // predicted observation of the estimate instead.
  double b, d;
  cp::ParticleFilter::predictLandmark(cp::landmarkPoint(w, gb), e, &b, &d);
  EXPECT_NEAR(d, o.distance, 0.1);
  EXPECT_LT(std::abs(cp::wrapAngle(b - o.bearing)), 5 * kDeg);
}

TEST(Localization, OneUnexplainedLandmarkAmongAgreeingOnesNeitherLosesNorResetsTheFilter) {
  // The filter sits at the truth; every image shows the four beacons where they are and the
  // yellow goal 45 degrees and a metre from where it is (a misread, as a clipped goal at close
  // range gives). Before, no particle explained "every landmark", so after three such images
  // the filter called itself lost and drew poses from pairs with the misread goal.
  const cp::World w = defaultWorld();
  cp::ParticleFilter pf(w, {}, 12);
  const cp::Pose2 truth{0.3, -0.2, 0.4};
  pf.reset(truth, 0.02, 0.02);
  cp::Observations obs;
  int beacons = 0;
  for (size_t i = 0; i < w.objects.size(); ++i) {
    const bool goal = w.objects[i].id == "goal_yellow";
    if (!goal && w.objects[i].kind != cp::ObjectKind::Beacon) continue;
    cp::LandmarkObservation o;
    o.objectIndex = static_cast<int>(i);
    o.candidates = {o.objectIndex};
    o.kind = w.objects[i].kind;
    cp::ParticleFilter::predictLandmark(cp::landmarkPoint(w, o.objectIndex), truth, &o.bearing, &o.distance);
    if (goal) {
      o.bearing += 45 * kDeg;
      o.distance -= 1.0;
    } else {
      ++beacons;
    }
    o.sigmaBearing = 0.03;
    o.sigmaDistance = 0.05 * o.distance + 0.02;
    obs.landmarks.push_back(o);
  }
  ASSERT_EQ(beacons, 4);
  for (int k = 0; k < 6; ++k) {
    pf.predict(cp::OdometryDelta{0.001, 0, 0});
    pf.predict(cp::OdometryDelta{-0.001, 0, 0});
    ASSERT_TRUE(pf.update(obs));
    EXPECT_FALSE(pf.lost()) << "image " << k << ": " << pf.lostReason();
    EXPECT_GE(pf.explainedFraction(), 0.6) << "image " << k;
  }
  EXPECT_EQ(pf.lostEpisodes(), 0);
  EXPECT_EQ(pf.sensorResets(), 0);
  // The misread goal is kept out of the sightings that a sensor reset would draw from.
  EXPECT_EQ(pf.sightings().distinct(), beacons);
  const cp::Pose2 e = pf.estimate();
  EXPECT_LT(dist(e, truth), 0.05);
  EXPECT_LT(angErr(e, truth), 2 * kDeg);
}

TEST(Localization, RelocalizeSpreadsOverTheCarpet) {
  const cp::World w = defaultWorld();
  cp::ParticleFilter pf(w, {}, 9);
  pf.relocalize();
  const Eigen::Matrix3d C = pf.covariance();
  EXPECT_GT(std::sqrt(C(0, 0)), 1.0);
  EXPECT_GT(std::sqrt(C(1, 1)), 0.7);
  for (const auto& p : pf.particles()) {
    EXPECT_LE(std::abs(p.pose.x), 2.55 + 1e-9);
    EXPECT_LE(std::abs(p.pose.y), 1.8 + 1e-9);
  }
  // Line distance field: zero on the centre line, 0.5 m cap far from lines.
  EXPECT_NEAR(pf.lineDistance(0.0, 0.8), 0.0, 0.015);
  EXPECT_NEAR(pf.lineDistance(1.0, 1.0), 0.45, 0.02);  // nearest: the side line at y = 1.45
}

// estimate() is cached between changes of the particles: it must follow every one
// of reset, predict, update and relocalize, exactly as a fresh filter would compute it.
TEST(Localization, EstimateFollowsEveryChangeOfTheParticles) {
  const cp::World w = defaultWorld();
  cp::ParticleFilter pf(w, {}, 7);
  pf.reset(cp::Pose2{0.2, 0.1, 0.5}, 0.02, 0.02);
  const cp::Pose2 a = pf.estimate();
  EXPECT_NEAR(a.x, 0.2, 0.01);
  pf.predict(cp::OdometryDelta{0.5, 0, 0});  // half a metre forward along theta = 0.5
  const cp::Pose2 b = pf.estimate();
  EXPECT_NEAR(b.x - a.x, 0.5 * std::cos(0.5), 0.05);
  EXPECT_NEAR(b.y - a.y, 0.5 * std::sin(0.5), 0.05);
  pf.reset(cp::Pose2{-1.0, 0.4, -0.2}, 0.02, 0.02);
  EXPECT_NEAR(pf.estimate().x, -1.0, 0.01);
  cp::Observations obs;
  cp::LandmarkObservation o;
  for (size_t i = 0; i < w.objects.size() && obs.landmarks.empty(); ++i)
    if (w.objects[i].landmark()) {
      o.objectIndex = static_cast<int>(i);
      o.candidates = {o.objectIndex};
      o.kind = w.objects[i].kind;
      // Seen from 20 cm beside the estimate: the update moves the weighted mean.
      cp::ParticleFilter::predictLandmark(cp::landmarkPoint(w, o.objectIndex), cp::Pose2{-1.0, 0.6, -0.2}, &o.bearing,
                                          &o.distance);
      o.sigmaBearing = 0.02;
      o.sigmaDistance = 0.05;
      obs.landmarks.push_back(o);
    }
  pf.reset(cp::Pose2{-1.0, 0.4, -0.2}, 0.2, 0.05);
  const cp::Pose2 c = pf.estimate();
  ASSERT_TRUE(pf.update(obs));
  const cp::Pose2 d = pf.estimate();
  EXPECT_GT(std::abs(d.y - c.y) + std::abs(d.x - c.x), 1e-4);
  double sx = 0, sw = 0;
  for (const auto& p : pf.particles()) {
    sx += p.weight * p.pose.x;
    sw += p.weight;
  }
  EXPECT_NEAR(d.x, sx / sw, 0.35);  // the mode is near the weighted mean of the updated cloud
  pf.relocalize();
  EXPECT_GT(dist(pf.estimate(), d) + angErr(pf.estimate(), d), 0.05);
}

// The distance field visits only the cells near each line; it must equal the
// distance to the nearest white line or wall base computed against every segment.
TEST(Localization, LineDistanceFieldMatchesTheNearestSegment) {
  const cp::World w = defaultWorld();
  cp::ParticleFilter pf(w, {}, 1);
  const double cap = pf.options().lineMaxDistance;
  // Field lines of the default world: the halfway line x = 0 and the touch lines y = +-1.45.
  EXPECT_NEAR(pf.lineDistance(0.0, 0.5), 0.0, 0.02);
  EXPECT_NEAR(pf.lineDistance(0.1, 0.6), 0.1, 0.02);
  EXPECT_NEAR(pf.lineDistance(1.0, 1.3), 0.15, 0.02);
  EXPECT_NEAR(pf.lineDistance(1.0, 0.0), cap, 1e-6);  // far from every line: the cap
  // Beyond the ends of two segments (the penalty-box corner at (1.55, 0.65)) and next to
  // a wall base (x = 2.55): cells outside the segments' own extent are filled too.
  EXPECT_NEAR(pf.lineDistance(1.4, 0.8), std::hypot(0.15, 0.15), 0.02);
  EXPECT_NEAR(pf.lineDistance(2.4, 1.6), 0.15, 0.02);
  for (double x = -2.4; x <= 2.4; x += 0.37)
    for (double y = -1.7; y <= 1.7; y += 0.29) {
      const double d = pf.lineDistance(x, y);
      EXPECT_GE(d, 0.0);
      EXPECT_LE(d, cap + 1e-6);
    }
}
