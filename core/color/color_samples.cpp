#include "chromaplan/color/color_samples.hpp"

#include <algorithm>
#include <stdexcept>

#include "chromaplan/color/learn.hpp"
#include "chromaplan/util/hash.hpp"

namespace cp::color {

void SampleCollector::addMasked(const cv::Mat& ycbcr, const cv::Mat& mask) {
  checkImageAndMask(ycbcr, mask);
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

WeightedSamples quantizeToCells(const WeightedSamples& s) {
  std::vector<std::pair<uint32_t, uint32_t>> q;
  q.reserve(s.value.size());
  for (size_t i = 0; i < s.value.size(); ++i) {
    const auto& v = s.value[i];
    q.emplace_back(uint32_t{v[0] & 0xFEu} << 16 | uint32_t{v[1] & 0xFEu} << 8 | (v[2] & 0xFEu), s.count[i]);
  }
  std::sort(q.begin(), q.end());
  WeightedSamples out;
  for (const auto& [packed, n] : q) {
    const std::array<uint8_t, 3> v = {static_cast<uint8_t>(packed >> 16), static_cast<uint8_t>(packed >> 8),
                                      static_cast<uint8_t>(packed)};
    if (!out.value.empty() && out.value.back() == v)
      out.count.back() += n;
    else
      out.value.push_back(v), out.count.push_back(n);
  }
  out.total = s.total;
  return out;
}

int foldOf(int imageIndex, int imageCount, int x, int y) {
  if (imageCount >= 2) return imageIndex % kFolds;
  const uint64_t key = (static_cast<uint64_t>(x / 16) << 32) ^ static_cast<uint64_t>(y / 16);
  return static_cast<int>(splitmix64(key) % kFolds);
}

uint64_t FoldedSamples::size() const {
  uint64_t n = 0;
  for (const SampleCollector& c : fold) n += c.size();
  return n;
}

void addMaskedFolds(const cv::Mat& ycbcr, const cv::Mat& mask, int imageIndex, int imageCount, FoldedSamples& out) {
  checkImageAndMask(ycbcr, mask);
  for (int y = 0; y < ycbcr.rows; ++y) {
    const uint8_t* p = ycbcr.ptr<uint8_t>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < ycbcr.cols; ++x)
      if (m[x]) out.fold[foldOf(imageIndex, imageCount, x, y)].add(p[3 * x], p[3 * x + 1], p[3 * x + 2]);
  }
}

}  // namespace cp::color
