#include "chromaplan/color/color_samples.hpp"

#include <algorithm>
#include <stdexcept>

#include "chromaplan/util/hash.hpp"

namespace cp::color {

namespace {
void checkInputs(const cv::Mat& ycbcr, const cv::Mat& mask) {
  if (ycbcr.type() != CV_8UC3) throw std::invalid_argument("expected CV_8UC3 YCbCr image");
  if (mask.type() != CV_8UC1 || mask.size() != ycbcr.size())
    throw std::invalid_argument("expected CV_8UC1 mask of the image's size");
}
}  // namespace

void SampleCollector::addMasked(const cv::Mat& ycbcr, const cv::Mat& mask) {
  checkInputs(ycbcr, mask);
  for (int y = 0; y < ycbcr.rows; ++y) {
    const uint8_t* p = ycbcr.ptr<uint8_t>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < ycbcr.cols; ++x)
      if (m[x]) add(p[3 * x], p[3 * x + 1], p[3 * x + 2]);
  }
}

WeightedSamples SampleCollector::samples() const {
  std::vector<uint32_t> v = packed_;
  std::sort(v.begin(), v.end());
  WeightedSamples s;
  for (size_t i = 0; i < v.size();) {
    size_t j = i;
    while (j < v.size() && v[j] == v[i]) ++j;
    s.value.push_back({static_cast<uint8_t>(v[i] >> 16), static_cast<uint8_t>(v[i] >> 8), static_cast<uint8_t>(v[i])});
    s.count.push_back(static_cast<uint32_t>(j - i));
    i = j;
  }
  s.total = v.size();
  return s;
}

WeightedSamples mergeSamples(const WeightedSamples& a, const WeightedSamples& b) {
  WeightedSamples out;
  size_t i = 0, j = 0;
  auto take = [&out](const WeightedSamples& s, size_t k) {
    if (!out.value.empty() && out.value.back() == s.value[k])
      out.count.back() += s.count[k];
    else
      out.value.push_back(s.value[k]), out.count.push_back(s.count[k]);
  };
  while (i < a.value.size() || j < b.value.size()) {
    if (j == b.value.size() || (i < a.value.size() && a.value[i] <= b.value[j]))
      take(a, i++);
    else
      take(b, j++);
  }
  out.total = a.total + b.total;
  return out;
}

bool isHeldOut(int imageIndex, int imageCount, int x, int y) {
  if (imageCount >= 5) return imageIndex % 5 == 4;
  if (imageCount >= 2) return imageIndex == imageCount - 1;
  const uint64_t key = (static_cast<uint64_t>(x / 16) << 32) ^ static_cast<uint64_t>(y / 16);
  return splitmix64(key) % 5 == 0;
}

void addMaskedSplit(const cv::Mat& ycbcr, const cv::Mat& mask, int imageIndex, int imageCount, SplitSamples& out) {
  checkInputs(ycbcr, mask);
  for (int y = 0; y < ycbcr.rows; ++y) {
    const uint8_t* p = ycbcr.ptr<uint8_t>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < ycbcr.cols; ++x)
      if (m[x])
        (isHeldOut(imageIndex, imageCount, x, y) ? out.heldOut : out.train).add(p[3 * x], p[3 * x + 1], p[3 * x + 2]);
  }
}

}  // namespace cp::color
