// Real pixels as a FrameSource, through OpenCV's VideoCapture: a camera device
// (an integer such as "0"), a video file, or a folder of images (*.png, *.jpg,
// *.jpeg, *.bmp, sorted by file name). BGR is converted to YCbCr (BT.601 full
// range by default, as JPEG) with cp::color::toYcbcr.
//
// Camera pose, optional:
//  - a pose track CSV "timestamp,x,y,theta_deg[,pan_deg,tilt_deg]" (a header line
//    and '#' comments are allowed): for each frame the row with the nearest
//    timestamp gives the robot pose (-> Frame::odometryPose, ::odometry as the
//    increment, ::head) and Frame::cameraPose via CameraPose::fromRobot;
//  - or a fixed camera pose (static-camera mode) -> Frame::cameraPose on every frame.
// Timestamps: image folders index/fps; video files the capture's position
// (falling back to index/fps when the container gives none); devices wall time
// since opening.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/stream/frame.hpp"

namespace cv {
class VideoCapture;
}

namespace cp {

struct PoseTrackRow {
  double timestamp = 0;
  Pose2 pose;
  HeadAngles head;
};

// Parses a pose track CSV. Throws InputError "<file>: line N: <what>".
std::vector<PoseTrackRow> loadPoseTrack(const std::string& path);

struct VideoSourceConfig {
  std::string input;                          // device number, video file or image folder
  std::string poseTrack;                      // CSV path; empty = none
  std::optional<CameraPose> fixedCameraPose;  // static-camera mode
  double fps = 0;                             // 0: the capture's rate (files/devices), else 30
  CameraIntrinsics intrinsics;                // field of view; width/height come from the frames
  HeadGeometry head;                          // used with pose tracks
  color::YcbcrConvention convention = color::YcbcrConvention::kBt601Full;
  uint64_t maxFrames = 0;  // 0 = unlimited
};

class VideoSource : public FrameSource {
 public:
  // Opens the input and reads the first frame. Throws InputError naming the path.
  explicit VideoSource(const VideoSourceConfig& cfg);
  ~VideoSource() override;

  bool next(Frame& out) override;
  CameraIntrinsics intrinsics() const override { return k_; }
  std::string describe() const override;

  enum class Kind { Device, File, Folder };
  Kind kind() const { return kind_; }
  const std::vector<std::string>& imageFiles() const { return files_; }

 private:
  bool grab(cv::Mat& bgr, double& timestamp);
  const PoseTrackRow* poseAt(double t) const;

  VideoSourceConfig cfg_;
  Kind kind_ = Kind::File;
  CameraIntrinsics k_;
  std::unique_ptr<cv::VideoCapture> cap_;
  std::vector<std::string> files_;
  std::vector<PoseTrackRow> track_;
  size_t fileIndex_ = 0;
  uint64_t index_ = 0;
  double lastTs_ = -1;
  std::chrono::steady_clock::time_point opened_;
  cv::Mat pending_;  // the first frame, read by the constructor
  double pendingTs_ = 0;
  bool hasPending_ = false;
  std::optional<Pose2> prevPose_;
};

}  // namespace cp
