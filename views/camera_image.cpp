#include "chromaplan/views/camera_image.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/map_plane.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/ycbcr.hpp"

namespace cp::views {

cv::Mat composeCameraImage(const CameraFrameView& cam, const color::ColorModelSet* models,
                           const CameraOverlayOptions& ov, int selectedColor) {
  const cv::Mat& img = cam.ycbcr;
  if (img.empty() || img.type() != CV_8UC3) return {};
  // Core conversions: YCbCr -> BGR, label images through the run's models (display colors).
  cv::Mat bgr = color::ycbcrToBgr(img);
  if (models) {
    // A selected color: only its label (value = selectedColor + 1) is drawn.
    auto only = [&](const cv::Mat& labels) {
      if (selectedColor < 0) return labels;
      cv::Mat m = labels.clone();
      m.setTo(0, labels != selectedColor + 1);
      return m;
    };
    if (ov.groundTruth && cam.groundTruth.size() == img.size())
      bgr = color::renderLabels(*models, only(cam.groundTruth), bgr, 1.0);
    if (ov.segmentation && cam.segmentation.size() == img.size())
      bgr = color::renderLabels(*models, only(cam.segmentation), bgr, ov.segmentationAlpha);
  }
  if (ov.accepted && cam.accepted.size() == img.size()) {
    // A filled cyan tint hid the pixels it marks (over a yellow beacon band it looked
    // green), so by default only the mask's boundary is drawn, and translucent.
    cv::Mat where = cam.accepted;
    if (!ov.acceptedFill) {
      cv::Mat inner;
      cv::erode(cam.accepted, inner, cv::Mat(), cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
      where = cam.accepted & ~inner;
    }
    const double a = ov.acceptedFill ? 0.55 : kAcceptedAlpha;
    cv::Mat tint(bgr.size(), CV_8UC3, cv::Scalar(255, 255, 0));  // cyan (BGR)
    cv::Mat blended;
    cv::addWeighted(bgr, 1 - a, tint, a, 0, blended);
    blended.copyTo(bgr, where);
  }
  cv::Mat rgba;
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  if (!rgba.isContinuous()) rgba = rgba.clone();
  return rgba;
}

std::vector<uint8_t> mapSliceImage(const color::ColorMap& map, const color::ColorModelSet& set, Projection p,
                                   int slice) {
  const ProjectionAxes& ax = projectionAxes(p);
  const cv::Mat labels = color::mapPlane(map, ax.across, ax.up, ax.normal, slice);
  std::vector<uint8_t> rgba(labels.total() * 4);
  for (size_t i = 0; i < labels.total(); ++i) {
    const color::Label l = labels.data[i];
    uint8_t* d = &rgba[i * 4];
    if (l > 0 && l <= set.size()) {
      const auto& c = set.at(l).display;
      d[0] = c.r, d[1] = c.g, d[2] = c.b;
    } else {
      d[0] = d[1] = d[2] = 28;
    }
    d[3] = 255;
  }
  return rgba;
}

}  // namespace cp::views
