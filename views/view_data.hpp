// Plain data the views draw. Independent of core/plan and core/stream: adapters
// (views/recorded_run.cpp) fill these structs from the planner's state.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/world/world.hpp"

namespace cp::views {

using Rgb = std::array<uint8_t, 3>;

// One learnt color as a 3D Gaussian with independent channels. Channel order Y, Cb, Cr.
struct GaussianDisplay {
  std::string name;
  Rgb rgb{128, 128, 128};
  std::array<double, 3> mean{0, 0, 0};
  std::array<double, 3> var{0, 0, 0};
  int samples = 0;    // pixels that went into it (0 = not learnt yet)
  bool valid = true;  // Valid(Color) from Algorithm 1
};

// A color-space sample: a pixel's (Y, Cb, Cr) and the index of its label in the
// palette passed alongside (-1 = unlabelled, drawn grey).
struct ColorSample {
  std::array<uint8_t, 3> ycbcr{0, 0, 0};
  int label = -1;
};

// A pose hypothesis of an unknown start's bootstrap (issue 13): the chosen mode (where the
// estimate is) or another mode the planner keeps until what it sees settles them.
struct PoseModeView {
  Pose2 pose;
  std::string label;    // "chosen mode", "mode 2: likelihood 0.31 x chosen", "mode 3: +180 deg (symmetry)"
  bool chosen = false;  // the mode the planner works under
  bool alive = true;    // false: dropped, contradicted by what was seen
};

// Things drawn over the 3D field besides the world itself.
struct FieldOverlay {
  std::optional<Pose2> robot;         // robot (estimated) pose marker
  std::optional<Pose2> robotTruth;    // ground-truth pose (simulator), drawn fainter
  std::optional<Pose2> target;        // planner's target pose
  std::vector<Eigen::Vector2d> path;  // planned path polyline
  std::vector<Pose2> trajectory;      // executed trajectory
  std::vector<Pose2> particles;       // localization particles
  std::vector<int> highlighted;       // object indices drawn red (constraint violations)
  int selected = -1;                  // object index outlined (editor selection)
  int selectedColor = -1;             // World::colors index whose regions are outlined (-1 = none)
  int targetRegion = -1;              // World::placedRegions() index of the planner's target (-1 = none)
  std::vector<PoseModeView> modes;    // bootstrap frames of an unknown start only (else empty)
};

// A landmark the vision front end recognised in the frame (observation box).
struct DetectionBox {
  cv::Rect box;
  std::string label;  // object id, or "?" when ambiguous
  Rgb rgb{255, 255, 255};
};

// What the Camera panel shows. Label images are CV_8UC1; a pixel value L > 0 is
// drawn with labelPalette[L] (0 = nothing). Rectangles are in image pixels.
struct CameraFrameView {
  cv::Mat ycbcr;                            // CV_8UC3 (Y, Cb, Cr), BT.601 full range
  cv::Mat segmentation;                     // CV_8UC1 labels from the run's color map at that time
  cv::Mat groundTruth;                      // CV_8UC1 ground-truth labels
  cv::Mat accepted;                         // CV_8UC1 candidate mask: pixels learnt from (nonzero)
  std::vector<Rgb> labelPalette;            // index = label value
  std::vector<cv::Point2f> expectedRegion;  // target region projected from the world model
  std::optional<cv::Rect> expectedBox;      // the projected region's bounding box (planner)
  std::optional<cv::Rect> foundRegion;      // TargetRegionFound's box
  bool found = false;                       // foundRegion passed the score threshold
  std::vector<DetectionBox> detections;     // recognised landmarks
  int imageFrame = -1;                      // frame the image was taken at (may precede the state's frame)
  std::string caption;
};

}  // namespace cp::views
