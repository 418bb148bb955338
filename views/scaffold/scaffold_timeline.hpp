// SCAFFOLD ONLY. A fake RunTimeline so the GUI, the Run control panel and the
// snapshot tests have something to show before core/plan and run logs exist:
// the robot walks straight lines from the start pose to the canonical view pose
// of successive landmarks; each schedule color "gets learnt" (a Gaussian centred
// on the color's display RGB, converted to YCbCr) when its leg ends. The camera
// frame is a flat-shaded painter's-algorithm projection of the world regions,
// not the simulator (core/sim replaces this once it lands).
// Nothing here is an algorithm of the project; delete it when real data exists.
#pragma once

#include "run_timeline.hpp"
#include "world/world.hpp"

namespace cp::views {

class ScaffoldTimeline final : public RunTimeline {
 public:
  explicit ScaffoldTimeline(const World& w, int framesPerLeg = 60);
  std::string describe() const override { return "scaffold timeline (placeholder data, no planner yet)"; }
  int frameCount() const override { return frames_; }
  int frameAfterColor(const std::string& color) const override;
  RunState state(int frame) const override;
  bool scaffold() const override { return true; }

 private:
  World world_;
  int perLeg_;
  int frames_ = 1;
  std::vector<Pose2> waypoints_;       // start, then one view pose per schedule color
  std::vector<int> targetObject_;      // object looked at on each leg
  std::vector<std::string> colors_;    // schedule colors
};

// Flat-shaded projection of the world's regions into a YCbCr image (scaffold for
// the camera panel). Labels: 0 = background, colorIndex + 1 otherwise.
void renderPreviewFrame(const World& w, const Pose2& robot, double headTilt, cv::Mat& ycbcr, cv::Mat& labels);

std::array<uint8_t, 3> rgbToYcbcr(const Rgb& rgb);
Rgb ycbcrToRgb(const std::array<uint8_t, 3>& ycc);

}  // namespace cp::views
