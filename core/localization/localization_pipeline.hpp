// The per-frame perception and localization of a run: odometry folded in every
// frame, and on frames with an image, segmentation with the current color map,
// object recognition for the colors known so far and the particle-filter
// update. The planner, eval's localization test drive and replay all run this
// one pipeline, so eval measures exactly what `learn` runs.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/localization/localization.hpp"
#include "chromaplan/perception/observation.hpp"
#include "chromaplan/robot/robot.hpp"
#include "chromaplan/stream/frame.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

class LocalizationPipeline {
 public:
  // Odometry is batched: the particles move only on image frames or after this many
  // frames without one. Composing the increments first is exact for the mean and
  // keeps the motion noise proportional to the motion, not to the frame rate.
  static constexpr int kMaxPendingFrames = 10;

  LocalizationPipeline(const World& world, const ParticleFilterOptions& opt, const RobotConfig& robot, uint64_t seed);

  // One frame. `known` is indexed by palette index: only objects whose colors are
  // all known are recognized. Frames without an image only fold in odometry.
  void step(const Frame& frame, const color::ColorMap& map, const std::vector<bool>& known);

  Pose2 estimate() const { return pf_.estimate(); }
  const ParticleFilter& filter() const { return pf_; }
  ParticleFilter& filter() { return pf_; }  // for resets (recovery, a new run)
  // Empty observations on frames without an image; the segmentation of the last image.
  const Observations& lastObservations() const { return lastObs_; }
  const cv::Mat& lastSegmentation() const { return lastLabels_; }

 private:
  World world_;
  RobotConfig robot_;
  ParticleFilter pf_;
  OdometryDelta pendingOdo_;  // odometry not yet applied to the particles
  int pendingFrames_ = 0;
  Observations lastObs_;
  cv::Mat lastLabels_;
};

}  // namespace cp
