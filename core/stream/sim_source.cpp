#include "chromaplan/stream/sim_source.hpp"

#include <sstream>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/hash.hpp"

namespace cp {

uint64_t simFrameSeed(uint64_t seed, uint64_t frameIndex) {
  return splitmix64(splitmix64(seed) ^ (frameIndex * 0xD6E8FEB86659FD93ull + 0x632BE59BD9B4E019ull));
}

SimSource::SimSource(const World& world, const SimSourceConfig& cfg)
    : world_(world),
      cfg_(cfg),
      collider_(cfg.solidWorld ? std::make_unique<BodyCollider>(world, cfg.robot.body) : nullptr),
      robot_(cfg.robot, world.start),
      rng_(cfg.seed) {
  robot_.setCollider(collider_.get());
  const Illumination& il =
      cfg_.illumination.empty() ? world_.illuminations.at(0) : world_.illumination(cfg_.illumination);
  illumination_ = il.name;
  schedule_ = cfg_.illuminationSchedule.value_or(world_.illuminationSchedule);
  if (const auto bad = checkIlluminationSchedule(world_, schedule_))
    throw InputError("illumination schedule, change " + std::to_string(bad->index) + " (" +
                     formatIlluminationChange(schedule_[bad->index]) + "): " + bad->field + ": " + bad->message);
  base_ = &il;
  blend_ = LightBlend{&il, &il, 1.0};
  sim_ = std::make_unique<CameraSimulator>(world_, il, cfg_.simulator);
}

std::string SimSource::describe() const {
  std::ostringstream ss;
  ss << "simulator world=" << world_.name << " illumination=" << illumination_;
  if (!schedule_.empty()) ss << " schedule=" << formatIlluminationSchedule(schedule_);
  ss << " seed=" << cfg_.seed;
  return ss.str();
}

bool SimSource::next(Frame& out) {
  const double fps = cfg_.robot.camera.fps > 0 ? cfg_.robot.camera.fps : 30.0;
  const double dt = 1.0 / fps;
  const double panBefore = robot_.head().pan;
  OdometryDelta odo;
  if (index_ > 0 && !cfg_.fixedCamera) odo = robot_.step(cmd_, dt, rng_);

  CameraMotion motion;
  if (index_ > 0 && !cfg_.fixedCamera) {
    motion.forward = robot_.lastVelocity().forward;
    motion.turn = robot_.lastVelocity().turn;
    motion.headPanRate = (robot_.head().pan - panBefore) / dt;
    motion.walking = robot_.walking();
  }
  motion.gaitPhase = robot_.gaitPhase();

  const CameraPose pose =
      cfg_.fixedCamera ? *cfg_.fixedCamera : CameraPose::fromRobot(robot_.truePose(), robot_.head(), cfg_.robot.head);
  const Camera camera(cfg_.robot.camera, pose);

  // Reuse the previous frame's pixel buffers when nobody else holds them (a fresh
  // 100 kB Mat per frame costs page faults comparable to a tenth of the render);
  // they are kept across frames without an image. A buffer still referenced
  // elsewhere (a log, the GUI timeline) is left alone.
  auto keepIfUnshared = [](cv::Mat& m, cv::Mat& spare) {
    if (m.u && m.u->refcount == 1) spare = std::move(m);
  };
  keepIfUnshared(out.image, spareImage_);
  keepIfUnshared(out.labels, spareLabels_);
  out = Frame{};
  out.index = index_;
  out.timestamp = static_cast<double>(index_) * dt;
  out.odometry = odo;
  out.odometryPose = robot_.odometryPose();
  out.head = robot_.head();
  out.truePose = robot_.truePose();
  out.cameraPose = pose;
  // Frames without an image still carry odometry and ground truth: the planner
  // asks for vision only when it needs it, which keeps runs far faster than real time.
  if (renderImage_) {
    // The light of this frame's timestamp; relit only when it differs from the last rendered one.
    const LightBlend light = lightAt(world_, *base_, schedule_, out.timestamp);
    if (light != blend_) {
      sim_->setLighting(*light.from, *light.to, light.weight);
      blend_ = light;
    }
    sim_->render(camera, motion, simFrameSeed(cfg_.seed, index_), spareImage_,
                 cfg_.renderLabels ? &spareLabels_ : nullptr);
    out.image = std::move(spareImage_);
    if (cfg_.renderLabels) out.labels = std::move(spareLabels_);
  }
  ++index_;
  return true;
}

}  // namespace cp
