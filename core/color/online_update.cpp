#include "chromaplan/color/online_update.hpp"

#include <algorithm>
#include <cmath>

#include "chromaplan/color/learn.hpp"
#include "chromaplan/util/math.hpp"

namespace cp::color {

namespace {
// `s`'s means with its variances scaled by varScale (capped at 8-bit range), weighing `weight` pixels.
GaussStats withMoments(const GaussStats& s, double weight, double varScale = 1.0) {
  std::array<double, 3> mean{}, var{};
  for (int c = 0; c < 3; ++c) {
    mean[c] = s.mean(c);
    var[c] = std::min(127.5 * 127.5, s.variance(c) * varScale);
  }
  return GaussStats::fromMoments(static_cast<uint64_t>(std::llround(std::max(1.0, weight))), mean, var);
}
}  // namespace

double truncationVarianceFactor(double gate) {
  if (!(gate > 0) || !std::isfinite(gate)) return 1.0;
  const double x = gate * gate;
  const double common = std::sqrt(2 * x / kPi) * std::exp(-x / 2);
  const double cdf3 = std::erf(std::sqrt(x / 2)) - common;
  const double cdf5 = cdf3 - common * x / 3;
  return cdf3 > 0 ? cdf5 / cdf3 : 1.0;
}

GaussStats gatePixels(const ColorModelSet& set, Label label, const cv::Mat& ycbcr, const cv::Mat& mask, double gate,
                      int64_t* gated, int64_t* seen) {
  checkImageAndMask(ycbcr, mask);
  const double g2 = gate * gate;
  GaussStats batch;
  int64_t n = 0;
  const Mahalanobis2 d2(set, label);
  for (int y = 0; y < ycbcr.rows; ++y) {
    const uint8_t* p = ycbcr.ptr<uint8_t>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < ycbcr.cols; ++x) {
      if (!m[x]) continue;
      ++n;
      const uint8_t* px = p + 3 * x;
      if (d2(px[0], px[1], px[2]) <= g2) batch.add(px[0], px[1], px[2]);
    }
  }
  if (gated) *gated = static_cast<int64_t>(batch.count());
  if (seen) *seen = n;
  if (batch.count() < 2) return batch;
  return withMoments(batch, static_cast<double>(batch.count()), 1.0 / truncationVarianceFactor(gate));
}

GaussStats updatedStats(const GaussStats& old, const GaussStats& batch, const OnlineUpdateOptions& opt) {
  if (batch.count() < static_cast<uint64_t>(std::max(1, opt.minPixels))) return old;
  if (old.count() == 0) return batch;
  // An exponentially weighted average of the views seen: the old statistics keep
  // `forgetting` of their (capped) weight and one batch brings at most the rest,
  // however many pixels it has. A large batch (the carpet filling the image) would
  // otherwise replace the model with the latest view alone and lose the others.
  const double cap = static_cast<double>(std::max<uint64_t>(opt.maxWeight, 2));
  const double kept = std::min(static_cast<double>(old.count()), cap) * opt.forgetting;
  const double added = std::min(static_cast<double>(batch.count()), cap * (1 - opt.forgetting));
  GaussStats out = withMoments(old, kept);
  out.merge(withMoments(batch, added));
  return out;
}

}  // namespace cp::color
