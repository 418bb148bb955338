// Background evidence for planned learning (beyond the paper). The world model
// says where every labelled color is; a pixel it shows as "nothing modelled"
// (the room's floor beyond the walls, clutter) is therefore none of them, which
// is geometry, not a pixel value given to the robot. Such pixels are counted in
// a coarse YCbCr histogram, and the learnt map leaves a cell unknown where that
// background is denser than the color the Gaussians would label it with.
//
// Why: a color's Gaussian reaches far along its intensity ray (a grey room
// floor is "white seen darker"), and the paper's map has no class that could
// claim those cells. On generated worlds the room was most of white's false
// positives (docs/results/README.md).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"

namespace cp::color {

struct BackgroundOptions {
  // Weight of the background's density against a color's (1: equal priors, as
  // the paper gives its colors).
  double prior = 1.0;
  // Fewer background pixels than this: the histogram is not used at all (a few
  // hundred pixels make a spiky density that would cut holes into real colors).
  uint64_t minPixels = 1500;
  // Every stride-th pixel of every stride-th row is counted. Below the horizon the
  // background is a thin strip over the walls, so every pixel is worth keeping.
  int stride = 1;
  // Cells within this Mahalanobis distance of a color's single-view Gaussian (no
  // intensity ray: the cluster its learnt pixels themselves form) are never cleared.
  // The background competes with what the ray and the bound generalise to, not with
  // the color as it was seen, so a frame sampled at a wrong pose (the room projected
  // onto a goal) cannot take a color's core. <= 0: nothing is protected.
  double protectBound = 2.0;
};

// Counts in 32^3 bins of 8 code values per channel (128 KiB, whatever the run's
// length). Unsmoothed: on generated worlds (dev seeds 19283 / 55417) a [1 2 1]
// kernel per axis cost white 7 points of recall for 3 of precision, and 0.4
// points of segmentation (docs/results/README.md).
class BackgroundModel {
 public:
  static constexpr int kShift = 3;  // code value >> kShift is the bin
  static constexpr int kBins = 256 >> kShift;
  static constexpr int kCellsPerBin = (1 << kShift) / 2;  // ColorMap cells (2 code values each) per bin and axis

  BackgroundModel();
  // Counts the pixels of `ycbcr` (CV_8UC3) where `mask` (CV_8UC1) is non-zero.
  void add(const cv::Mat& ycbcr, const cv::Mat& mask, int stride);
  void clear();
  uint64_t pixels() const { return total_; }
  uint32_t count(int by, int bcb, int bcr) const { return counts_[index(by, bcb, bcr)]; }
  // Density at a bin, per code value^3 (count / (pixels x bin volume)).
  double density(int by, int bcb, int bcr) const;
  bool operator==(const BackgroundModel& o) const { return total_ == o.total_ && counts_ == o.counts_; }

 private:
  static int index(int by, int bcb, int bcr) { return (by * kBins + bcb) * kBins + bcr; }
  std::vector<uint32_t> counts_;
  uint64_t total_ = 0;
};

// Sets to 0 every cell of `map` (built from `set`) whose background density
// times opt.prior exceeds the Gaussian density of the color the cell holds,
// except the cells within opt.protectBound of the color's single-view Gaussian.
// Returns the number of cells cleared; nothing changes below opt.minPixels.
int64_t clearBackgroundCells(const ColorModelSet& set, const BackgroundModel& bg, const BackgroundOptions& opt,
                             ColorMap& map);

}  // namespace cp::color
