// The pixels the Camera panel and the color-space map slice show, built on the CPU
// (no GL): the Workbench uploads them as textures (views/gl_texture.hpp).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/views/run/colorspace_projection.hpp"
#include "chromaplan/views/view_data.hpp"

namespace cp::color {
class ColorMap;
class ColorModelSet;
}  // namespace cp::color

namespace cp::views {

struct CameraOverlayOptions {
  bool segmentation = true;
  float segmentationAlpha = 0.5f;
  bool groundTruth = false;
  bool expectedRegion = true;
  bool foundRegion = true;
  bool accepted = true;       // candidate mask (pixels learnt from)
  bool acceptedFill = false;  // false: its outline, semi-transparent (the image stays visible)
  bool detections = true;     // recognised landmark boxes
};

// The frame as RGBA (CV_8UC4, continuous) with the pixel overlays: ground truth and
// segmentation through `models` (display colors; skipped if null), then the accepted
// pixels: their outline blended cyan (kAcceptedAlpha), or all of them tinted if acceptedFill. selectedColor >= 0
// (label - 1 in `models`) draws only that label. Empty if the frame has no CV_8UC3 image.
constexpr double kAcceptedAlpha = 0.7;
cv::Mat composeCameraImage(const CameraFrameView& cam, const color::ColorModelSet* models,
                           const CameraOverlayOptions& ov, int selectedColor);

// The map's plane of projection `p` through `slice` (0..255 in its third channel) as
// kSide x kSide RGBA (color::mapPlane: x along the first channel, the second up); each
// cell in its label's display color from `set`, unknown cells dark grey.
std::vector<uint8_t> mapSliceImage(const color::ColorMap& map, const color::ColorModelSet& set, Projection p,
                                   int slice);

}  // namespace cp::views
