#include "chromaplan/color/synthetic.hpp"

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cp::color {

namespace {
void setColor(ColorModelSet& s, const char* name, std::array<double, 3> mean, std::array<double, 3> sigma) {
  const Label l = s.add(name, defaultDisplayColor(name));
  std::array<double, 3> var{};
  for (int c = 0; c < 3; ++c) var[c] = sigma[c] * sigma[c];
  s.at(l).stats = GaussStats::fromMoments(5000, mean, var);
}
}  // namespace

ColorModelSet soccerModelSet() {
  ColorModelSet s;
  setColor(s, "green", {110, 105, 100}, {12, 5, 5});
  setColor(s, "white", {215, 128, 128}, {12, 4, 4});
  setColor(s, "orange", {140, 80, 200}, {14, 8, 8});
  setColor(s, "pink", {170, 140, 175}, {12, 6, 6});
  setColor(s, "blue", {70, 175, 100}, {10, 8, 6});
  return s;
}

ColorModelSet randomModelSet(int n, uint32_t seed) {
  cv::RNG rng(seed);
  ColorModelSet s;
  for (int k = 0; k < n; ++k) {
    std::array<double, 3> mean{}, var{};
    for (int c = 0; c < 3; ++c) {
      mean[c] = rng.uniform(20.0, 235.0);
      const double sigma = rng.uniform(1.0, 25.0);
      var[c] = sigma * sigma;
    }
    const std::string name = "c" + std::to_string(k + 1);
    const Label l = s.add(name, defaultDisplayColor(name));
    s.at(l).stats = GaussStats::fromMoments(1000, mean, var);
  }
  return s;
}

cv::Vec3b samplePixel(const ColorModelSet& set, Label label, cv::RNG& rng) {
  cv::Vec3b px;
  const std::array<double, 3> ray = set.intensityRay(label);
  const double z = set.params.intensitySpread > 0 ? rng.gaussian(1.0) : 0.0;  // the light's intensity deviation
  for (int c = 0; c < 3; ++c) {
    const double v = set.at(label).stats.mean(c) + rng.gaussian(std::sqrt(set.variance(label, c))) + z * ray[c];
    px[c] = cv::saturate_cast<uint8_t>(v);
  }
  return px;
}

cv::Mat syntheticScene(const ColorModelSet& set, cv::Size size, uint32_t seed, cv::Mat* truth) {
  cv::RNG rng(seed);
  cv::Mat lab(size, CV_8UC1, cv::Scalar(set.size() ? 1 : 0));
  // Shapes drawn into the label image first; pixels are sampled afterwards.
  const int shapes = 6 * static_cast<int>(set.size()) + 6;
  for (int i = 0; i < shapes; ++i) {
    const int l = rng.uniform(0, static_cast<int>(set.size()) + 1);  // 0 = clutter
    const cv::Point p(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const int r = rng.uniform(4, std::max(5, size.width / 8));
    if (i % 2)
      cv::circle(lab, p, r, cv::Scalar(l), cv::FILLED);
    else
      cv::rectangle(lab, cv::Rect(p.x - r, p.y - r / 2, 2 * r, r), cv::Scalar(l), cv::FILLED);
  }
  cv::Mat img(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      const Label l = lab.at<uint8_t>(y, x);
      if (l == 0) {
        // Grey clutter: low chroma, dark, so it fits none of the usual colors.
        const uint8_t g = static_cast<uint8_t>(rng.uniform(0, 40));
        img.at<cv::Vec3b>(y, x) = cv::Vec3b(g, static_cast<uint8_t>(128 + rng.uniform(-3, 4)),
                                            static_cast<uint8_t>(128 + rng.uniform(-3, 4)));
      } else {
        img.at<cv::Vec3b>(y, x) = samplePixel(set, l, rng);
      }
    }
  if (truth) *truth = lab;
  return img;
}

}  // namespace cp::color
