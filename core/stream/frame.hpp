// A frame of any stream (simulator, replayed log, camera): the YCbCr image, a
// timestamp, odometry, head joint angles and, when known, ground truth.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "chromaplan/robot/robot.hpp"

namespace cp {

struct Frame {
  uint64_t index = 0;
  double timestamp = 0;    // seconds since the stream started
  cv::Mat image;           // CV_8UC3, YCbCr (Y, Cb, Cr)
  OdometryDelta odometry;  // increment since the previous frame (robot frame)
  Pose2 odometryPose;      // dead-reckoned pose
  HeadAngles head;
  std::optional<Pose2> truePose;         // ground truth, simulator only
  std::optional<CameraPose> cameraPose;  // known camera pose (static-camera mode / simulator truth)
  cv::Mat labels;                        // CV_8UC1 ground-truth labels, empty if unknown
};

// One interface for every stream. Live sources may accept commands (closed loop).
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Fills `out` with the next frame; returns false at the end of the stream.
  // Throws InputError (naming file and record) on corrupt input.
  virtual bool next(Frame& out) = 0;
  // Closed-loop sources (the simulator) obey walk and head commands; others ignore them.
  virtual bool acceptsCommands() const { return false; }
  virtual void command(const WalkCommand& /*cmd*/) {}
  virtual CameraIntrinsics intrinsics() const = 0;
  virtual std::string describe() const = 0;
};

}  // namespace cp
