#include "chromaplan/eval/eval_views.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "chromaplan/util/hash.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/collision.hpp"

namespace cp {

namespace {

struct View {
  Pose2 pose;
  HeadAngles head;
  bool walking = false;  // render with gait jitter and blur, as a walking robot sees
};

// Legal: the body centre at least 0.25 m inside the carpet and touching nothing.
bool legal(const World& w, const BodyCollider& body, const Pose2& p) {
  const double hx = w.field.length / 2 + w.field.border - 0.25, hy = w.field.width / 2 + w.field.border - 0.25;
  return std::abs(p.x) <= hx && std::abs(p.y) <= hy && !body.collides(p);
}

// Views of every landmark carrying a schedule color: from `distances` and
// bearings offset by `offsets` from the direction towards the field centre,
// facing the object, the head tilted at the object's mean region height.
std::vector<View> landmarkPoses(const World& w, const RobotConfig& rc, const std::vector<double>& distances,
                                const std::vector<double>& offsets) {
  std::vector<bool> learnt(w.colors.size(), false);
  for (const auto& n : w.schedule.colors) learnt[w.colorIndex(n)] = true;
  const BodyCollider body(w, rc.body);
  std::vector<View> out;
  for (size_t oi = 0; oi < w.objects.size(); ++oi) {
    const WorldObject& o = w.objects[oi];
    if (!o.landmark()) continue;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    bool useful = false;
    for (size_t ri = 0; ri < o.regions.size(); ++ri) {
      const PlacedRegion r = w.place(static_cast<int>(oi), static_cast<int>(ri));
      c += r.center / static_cast<double>(o.regions.size());
      useful |= r.colorIndex >= 0 && learnt[r.colorIndex];
    }
    if (!useful) continue;
    const double towardsCentre = c.head<2>().norm() > 1e-6 ? std::atan2(-c.y(), -c.x()) : 0.0;
    for (double d : distances)
      for (double off : offsets) {
        const double a = towardsCentre + off;
        View v;
        v.pose = Pose2{c.x() + d * std::cos(a), c.y() + d * std::sin(a), wrapAngle(a + kPi)};
        if (!legal(w, body, v.pose)) continue;
        v.head.tilt = std::clamp(std::atan2(c.z() - rc.head.neckHeight, d), rc.tiltMin, rc.tiltMax);
        out.push_back(v);
      }
  }
  return out;
}

std::vector<DriveFrame> render(const World& w, const CameraSimulator& sim, const RobotConfig& rc,
                               const std::vector<View>& views, uint64_t seed) {
  std::vector<DriveFrame> out;
  for (size_t k = 0; k < views.size(); ++k) {
    const View& v = views[k];
    CameraMotion motion;
    if (v.walking) {
      motion.walking = true;
      motion.forward = 0.6 * rc.maxForward;
      motion.gaitPhase = std::fmod(0.37 * static_cast<double>(k), 1.0);
    }
    DriveFrame f;
    f.seed = splitmix64(seed ^ splitmix64(k));
    f.pose = v.pose;
    const Camera cam(rc.camera, CameraPose::fromRobot(v.pose, v.head, rc.head));
    sim.render(cam, motion, f.seed, f.image, &f.labels);
    f.roi = scoringRoi(w, cam);
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace

std::vector<DriveFrame> landmarkViews(const World& world, const CameraSimulator& sim, const RobotConfig& robot,
                                      uint64_t seed) {
  return render(world, sim, robot, landmarkPoses(world, robot, {1.2}, {0.0, -0.5, 0.5}), splitmix64(seed ^ 0x5c0e));
}

std::vector<DriveFrame> referenceTrainingViews(const World& world, const CameraSimulator& sim, const RobotConfig& robot,
                                               uint64_t seed) {
  std::vector<View> views = landmarkPoses(world, robot, {0.8, 1.7}, {-0.25, 0.8});
  for (size_t i = 0; i < views.size(); ++i) views[i].walking = i % 2 == 1;
  // Field views: random legal poses and head angles, as a labeller's photos of the field.
  std::mt19937_64 rng(splitmix64(seed ^ 0x7a11));
  std::uniform_real_distribution<double> u(-1, 1);
  const BodyCollider body(world, robot.body);
  const double hx = world.field.length / 2 + world.field.border, hy = world.field.width / 2 + world.field.border;
  for (int n = 0, tries = 0; n < 16 && tries < 1000; ++tries) {
    View v;
    v.pose = Pose2{hx * u(rng), hy * u(rng), kPi * u(rng)};
    v.head = HeadAngles{0.7 * u(rng), -0.35 + 0.25 * u(rng)};
    v.walking = n % 2 == 0;
    if (!legal(world, body, v.pose)) continue;
    views.push_back(v);
    ++n;
  }
  return render(world, sim, robot, views, splitmix64(seed ^ 0x7ea1));
}

}  // namespace cp
