#include "chromaplan/color/learn.hpp"

#include <stdexcept>
#include <vector>

namespace cp::color {

void checkImageAndMask(const cv::Mat& ycbcr, const cv::Mat& mask) {
  if (ycbcr.type() != CV_8UC3) throw std::invalid_argument("expected CV_8UC3 YCbCr image");
  if (mask.type() != CV_8UC1 || mask.size() != ycbcr.size())
    throw std::invalid_argument("expected CV_8UC1 mask of the image's size");
}

LearnResult learnGaussParams(ColorModelSet& set, Label label, const cv::Mat& ycbcr, const cv::Mat& mask,
                             const LearnOptions& opts) {
  checkImageAndMask(ycbcr, mask);
  set.at(label);                     // range check
  std::vector<Mahalanobis2> others;  // the per-color constants once, not per pixel
  for (size_t k = 1; k <= set.size(); ++k)
    if (k != label && set.inMap(static_cast<Label>(k))) others.emplace_back(set, static_cast<Label>(k));
  const double t2 = opts.otherColorDistance * opts.otherColorDistance;

  LearnResult res;
  GaussStats batch;
  for (int y = 0; y < ycbcr.rows; ++y) {
    const uint8_t* p = ycbcr.ptr<uint8_t>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < ycbcr.cols; ++x) {
      if (!m[x]) continue;
      ++res.candidate;
      const uint8_t* px = p + 3 * x;
      bool far = true;
      for (const Mahalanobis2& d2 : others)
        if (d2(px[0], px[1], px[2]) < t2) {
          far = false;
          break;
        }
      if (!far) continue;
      ++res.accepted;
      batch.add(px[0], px[1], px[2]);
    }
  }
  GaussStats& stats = set.at(label).stats;
  if (opts.mode == LearnOptions::Mode::kReplace)
    stats = batch;
  else
    stats.merge(batch);
  return res;
}

double labelledFraction(const ColorMap& map, const cv::Mat& ycbcr, const cv::Mat& mask, Label label) {
  checkImageAndMask(ycbcr, mask);
  int64_t total = 0, hit = 0;
  for (int y = 0; y < ycbcr.rows; ++y) {
    const uint8_t* p = ycbcr.ptr<uint8_t>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < ycbcr.cols; ++x) {
      if (!m[x]) continue;
      ++total;
      hit += map.lookup(p[3 * x], p[3 * x + 1], p[3 * x + 2]) == label;
    }
  }
  return total ? static_cast<double>(hit) / static_cast<double>(total) : 0.0;
}

bool isValid(const ColorMap& map, const cv::Mat& ycbcr, const cv::Mat& mask, Label label, double minFraction) {
  return labelledFraction(map, ycbcr, mask, label) >= minFraction;
}

void removeFromMap(ColorModelSet& set, Label label, ColorMap& map) {
  ColorModel& m = set.at(label);
  m.enabled = false;
  m.valid = false;
  buildColorMap(set, map);
}

}  // namespace cp::color
