#include "chromaplan/localization/localization_pipeline.hpp"

#include "chromaplan/color/segment.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/robot/camera.hpp"

namespace cp {

LocalizationPipeline::LocalizationPipeline(const World& world, const ParticleFilterOptions& opt,
                                           const RobotConfig& robot, uint64_t seed)
    : world_(world), robot_(robot), pf_(world, opt, seed) {}

void LocalizationPipeline::step(const Frame& frame, const color::ColorMap& map, const std::vector<bool>& known) {
  const Pose2 acc = compose(Pose2{pendingOdo_.dx, pendingOdo_.dy, pendingOdo_.dtheta}, frame.odometry);
  pendingOdo_ = OdometryDelta{acc.x, acc.y, acc.theta};
  if (!frame.image.empty() || ++pendingFrames_ >= kMaxPendingFrames) {
    pf_.predict(pendingOdo_);
    pendingOdo_ = OdometryDelta{};
    pendingFrames_ = 0;
  }
  if (frame.image.empty()) {
    lastObs_ = Observations{};
    return;
  }
  color::segment(map, frame.image, lastLabels_);
  // Observations are robot-relative: the camera with the robot at the origin.
  const Camera rel(robot_.camera, CameraPose::fromRobot(Pose2{0, 0, 0}, frame.head, robot_.head));
  lastObs_ = recognizeObjects(world_, known, lastLabels_, rel);
  pf_.update(lastObs_);
}

}  // namespace cp
