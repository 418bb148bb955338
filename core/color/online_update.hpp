// Online refinement of a learnt color (beyond the paper): pixels that the world
// model says show a known color's region, at a well-localized pose, are folded
// into that color's Gaussian with a forgetting factor. Memory is bounded: the
// running statistics never weigh more than `maxWeight` pixels, so old evidence
// fades and the model follows slow changes without storing any pixel.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"

namespace cp::color {

struct OnlineUpdateOptions {
  // Gate (Mahalanobis distance to the color's own floored Gaussian): only pixels
  // this plausible for the current model are evidence. A gate, not the paper's
  // rejection: it asks "could this be the color?", not "could it be another?".
  double gate = 3.0;
  // Each update keeps this share of the old weight; the new pixels bring the rest.
  double forgetting = 0.9;
  // The statistics weigh at most this many pixels (bounded memory: sums, never pixels).
  uint64_t maxWeight = 20000;
  // A batch with fewer gated pixels changes nothing (a few pixels are noise).
  int minPixels = 60;
};

// Gated pixels of `mask` in `ycbcr` for `label`, as a batch of statistics.
// Cutting a Gaussian at a Mahalanobis radius narrows it, so the batch's
// variances are widened by the truncation factor (truncationVarianceFactor):
// without that, every update would shrink the color a little more.
// `gated` and `seen` (both optional) receive the counts.
GaussStats gatePixels(const ColorModelSet& set, Label label, const cv::Mat& ycbcr, const cv::Mat& mask, double gate,
                      int64_t* gated = nullptr, int64_t* seen = nullptr);

// Per-channel variance of a 3D standard Gaussian cut at Mahalanobis radius g,
// relative to the uncut one: P(chi2_5 <= g^2) / P(chi2_3 <= g^2).
double truncationVarianceFactor(double gate);

// The color's statistics after one update with `batch`: the old ones at
// `forgetting` of their weight (capped at maxWeight), merged with the batch at no
// more than the remaining (1 - forgetting) x maxWeight. The result is an
// exponentially weighted average of the views seen, each update moving the model
// by at most 1 - forgetting. Returns the old statistics when the batch is below minPixels.
GaussStats updatedStats(const GaussStats& old, const GaussStats& batch, const OnlineUpdateOptions& opt);

}  // namespace cp::color
