#include "chromaplan/views/run/pixel_inspector.hpp"

#include <array>
#include <cmath>

#include "chromaplan/color/color_map.hpp"

namespace cp::views {

bool inspectPixel(const cv::Mat& ycbcr, int x, int y, const color::ColorMap& map, const color::ColorModelSet& set,
                  PixelInfo& out) {
  if (ycbcr.type() != CV_8UC3 || x < 0 || y < 0 || x >= ycbcr.cols || y >= ycbcr.rows) return false;
  const cv::Vec3b p = ycbcr.at<cv::Vec3b>(y, x);
  out.y = p[0], out.cb = p[1], out.cr = p[2];
  out.label = map.lookup(p[0], p[1], p[2]);
  out.distance.assign(set.size(), -1.0);
  for (size_t k = 1; k <= set.size(); ++k) {
    const auto l = static_cast<color::Label>(k);
    if (set.at(l).stats.count() > 0) out.distance[k - 1] = std::sqrt(set.mahalanobis2(l, p[0], p[1], p[2]));
  }
  return true;
}

color::MapCorrection correctionOfBox(const cv::Mat& ycbcr, const cv::Rect& box, color::Label label) {
  std::vector<std::array<uint8_t, 3>> px;
  if (ycbcr.type() == CV_8UC3) {
    const cv::Rect r = box & cv::Rect(0, 0, ycbcr.cols, ycbcr.rows);
    for (int y = r.y; y < r.y + r.height; ++y)
      for (int x = r.x; x < r.x + r.width; ++x) {
        const cv::Vec3b p = ycbcr.at<cv::Vec3b>(y, x);
        px.push_back({p[0], p[1], p[2]});
      }
  }
  return color::correctionOfPixels(px, label);
}

}  // namespace cp::views
