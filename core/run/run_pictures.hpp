// Pictures a learning run writes next to its report (drawn with OpenCV, no GL):
// a top-down trajectory of the field and, per color, the camera frame it was
// learnt from with the accepted pixels outlined. People would rather look than
// read: report.md embeds both.
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "chromaplan/run/learning_run.hpp"

namespace cp {

// Top-down field (BGR): carpet, lines, objects in their display colors; the
// true path (black), the estimate (blue), odometry (grey); each view pose the
// planner chose (an arrow); where each color was learnt (a ring in its color),
// and a legend. `pixelsPerMetre` sets the scale.
cv::Mat drawTrajectory(const World& world, const LearnRunResult& run, double pixelsPerMetre = 120);

// Keeps, per color, the last camera frame LearnGaussParams used and the
// candidate mask it accepted. Hook onFrame into LearnRunOptions::onFrame; it
// only reads the planner, so runs and replays are unchanged.
class LearntFrameRecorder {
 public:
  void onFrame(const Frame& frame, const Planner& planner);
  struct Shot {
    cv::Mat ycbcr, mask;
    double t = 0;
  };
  const std::map<int, Shot>& shots() const { return shots_; }  // palette index -> last learn frame

 private:
  int lastLearnCount_ = 0;
  std::map<int, Shot> shots_;
};

// The frame (BGR, scaled `scale` times) with the mask's outline in `display`
// (RGB) and a caption.
cv::Mat drawLearntFrame(const cv::Mat& ycbcr, const cv::Mat& mask, const std::array<uint8_t, 3>& display,
                        const std::string& caption, int scale = 2);

// "learnt_<name>.png" with every character outside [A-Za-z0-9_-] replaced by '_'.
std::string learntFrameFileName(const std::string& colorName);

// Writes trajectory.png and learnt_<color>.png for every learnt color that has
// a recorded shot into `dir`, atomically; returns the file names written.
std::vector<std::string> writeRunPictures(const std::string& dir, const World& world, const LearnRunResult& run,
                                          const LearntFrameRecorder& shots);

}  // namespace cp
