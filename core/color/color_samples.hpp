// Labelled pixels of one color, kept as distinct YCbCr values with counts: a
// field of 2 million pixels has a few ten thousand distinct values, so fitting
// and scoring models over them costs a fraction of a pass over the pixels.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace cp::color {

struct WeightedSamples {
  std::vector<std::array<uint8_t, 3>> value;  // distinct (Y, Cb, Cr), sorted
  std::vector<uint32_t> count;                // pixels per value
  uint64_t total = 0;                         // sum of count
  bool empty() const { return total == 0; }
};

// The union of two samples (counts of equal values add).
WeightedSamples mergeSamples(const WeightedSamples& a, const WeightedSamples& b);

// Every value moved to the lower value of its 128^3 map cell (2i), counts of
// equal results added: the map cannot tell them apart, and a field's 190,000
// distinct values become about a fifth as many, which is what makes
// cross-validating mixtures affordable.
WeightedSamples quantizeToCells(const WeightedSamples& s);

// Accumulates pixels, then compacts them into WeightedSamples.
class SampleCollector {
 public:
  void add(uint8_t y, uint8_t cb, uint8_t cr) { packed_.push_back(uint32_t{y} << 16 | uint32_t{cb} << 8 | cr); }
  // Every pixel of `ycbcr` (CV_8UC3) where mask (CV_8UC1) is nonzero.
  void addMasked(const cv::Mat& ycbcr, const cv::Mat& mask);
  uint64_t size() const { return packed_.size(); }
  WeightedSamples samples() const;

 private:
  std::vector<uint32_t> packed_;
};

// Cross-validation folds, so that held-out pixels say how a model does on
// pixels it was not fitted to. New pixels come from new frames (other light,
// other exposure), so with several images each image is one fold's
// (image i -> fold i mod kFolds). A single image is split by 16x16 tiles
// instead (a hash of the tile picks the fold), so that held-out pixels are not
// the next-door neighbours of fitted ones. No random state: the same inputs
// give the same folds.
constexpr int kFolds = 5;
int foldOf(int imageIndex, int imageCount, int x, int y);

struct FoldedSamples {
  std::array<SampleCollector, kFolds> fold;
  uint64_t size() const;
};
void addMaskedFolds(const cv::Mat& ycbcr, const cv::Mat& mask, int imageIndex, int imageCount, FoldedSamples& out);

}  // namespace cp::color
