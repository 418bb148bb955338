// Plain view data built from core types, shared by every RunState producer
// (RecordedRun for runs and replays, CameraStream for live streams), so the GUI
// shows a Gaussian and a color-space sample the same way whatever the source.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/color/color_model.hpp"
#include "chromaplan/views/view_data.hpp"

namespace cp::views {

// One color of `set` as drawn: display color, pixel count, validity and (once it has
// pixels) the mean and the floored variances the map uses.
GaussianDisplay gaussianDisplay(const color::ColorModelSet& set, color::Label label);

// Color-space samples: every `stride`-th pixel of `ycbcr` in both directions (from
// stride / 2), each with the index `indexOf(label)` of its segmentation label
// (label 0 when `segmentation` is empty).
std::vector<ColorSample> colorSamples(const cv::Mat& ycbcr, const cv::Mat& segmentation, int stride,
                                      const std::function<int(int label)>& indexOf);

}  // namespace cp::views
