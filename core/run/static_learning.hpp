// Static-camera mode: a fixed camera with a known pose looks at a known scene
// (an overhead or tripod camera). No planning: the regions the camera can see
// are learnt in an order where each needs no other unknown color, using the same
// TargetRegionFound / LearnGaussParams / Valid steps as the planner.
#pragma once

#include <vector>

#include "chromaplan/plan/planner.hpp"
#include "chromaplan/stream/frame.hpp"

namespace cp {

struct StaticLearnResult {
  std::vector<ColorProgress> colors;
  color::ColorModelSet models;
  color::ColorMap map;
  int framesRead = 0;
};

// Reads up to maxFrames frames from `src` (cycling through them as needed).
StaticLearnResult learnStatic(const World& world, FrameSource& src, const CameraPose& pose, const PlannerOptions& opt,
                              int maxFrames = 60);

// Up to maxFrames non-empty frames of `src`.
std::vector<Frame> readStaticFrames(FrameSource& src, int maxFrames);

// The same from frames already read (e.g. after refining the pose on them).
StaticLearnResult learnStaticFrames(const World& world, const std::vector<Frame>& frames,
                                    const CameraIntrinsics& intrinsics, const CameraPose& pose,
                                    const PlannerOptions& opt);

}  // namespace cp
