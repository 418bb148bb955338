#include "chromaplan/views/run/state_views.hpp"

namespace cp::views {

GaussianDisplay gaussianDisplay(const color::ColorModelSet& set, color::Label label) {
  const color::ColorModel& m = set.at(label);
  GaussianDisplay g;
  g.name = m.name;
  g.rgb = {m.display.r, m.display.g, m.display.b};
  g.samples = static_cast<int>(m.stats.count());
  g.valid = m.valid;
  if (g.samples > 0)
    for (int c = 0; c < 3; ++c) {
      g.mean[c] = m.stats.mean(c);
      g.var[c] = set.variance(label, c);
    }
  return g;
}

std::vector<ColorSample> colorSamples(const cv::Mat& ycbcr, const cv::Mat& segmentation, int stride,
                                      const std::function<int(int label)>& indexOf) {
  std::vector<ColorSample> out;
  stride = std::max(1, stride);
  for (int y = stride / 2; y < ycbcr.rows; y += stride)
    for (int x = stride / 2; x < ycbcr.cols; x += stride) {
      const cv::Vec3b p = ycbcr.at<cv::Vec3b>(y, x);
      const int l = segmentation.empty() ? 0 : segmentation.at<uint8_t>(y, x);
      out.push_back({{p[0], p[1], p[2]}, indexOf(l)});
    }
  return out;
}

}  // namespace cp::views
