#include "chromaplan/color/gauss_stats.hpp"

#include "chromaplan/util/errors.hpp"

namespace cp::color {

void GaussStats::add(double y, double cb, double cr) {
  const double v[3] = {y, cb, cr};
  stored_ = false;
  ++n_;
  const double inv = 1.0 / static_cast<double>(n_);
  for (int c = 0; c < 3; ++c) {
    const double d = v[c] - mean_[c];
    mean_[c] += d * inv;
    m2_[c] += d * (v[c] - mean_[c]);
  }
}

void GaussStats::merge(const GaussStats& o) {
  if (o.n_ == 0) return;
  if (n_ == 0) {
    *this = o;
    return;
  }
  stored_ = false;
  const double na = static_cast<double>(n_), nb = static_cast<double>(o.n_), n = na + nb;
  for (int c = 0; c < 3; ++c) {
    const double d = o.mean_[c] - mean_[c];
    mean_[c] += d * nb / n;
    m2_[c] += o.m2_[c] + d * d * na * nb / n;
  }
  n_ += o.n_;
}

GaussStats GaussStats::fromMoments(uint64_t count, const std::array<double, 3>& mean,
                                   const std::array<double, 3>& var) {
  GaussStats s;
  s.n_ = count;
  if (count == 0) return s;
  s.mean_ = mean;
  for (int c = 0; c < 3; ++c) s.m2_[c] = var[c] * static_cast<double>(count);
  s.storedVar_ = var;
  s.stored_ = true;
  return s;
}

void checkMoments(uint64_t count, const std::array<double, 3>& mean, const std::array<double, 3>& var,
                  const std::string& where) {
  static const char* const kCh[3] = {"Y", "Cb", "Cr"};
  constexpr double kMaxVariance = 127.5 * 127.5 + 1e-6;  // half the values at 0, half at 255
  constexpr double kSlack = 1e-9;                        // rounding of the running mean
  for (int ch = 0; ch < 3; ++ch) {
    if (!(mean[ch] >= -kSlack && mean[ch] <= 255 + kSlack))
      throw InputError(where + ": mean " + kCh[ch] + " = " + std::to_string(mean[ch]) + " is outside 0..255");
    if (!(var[ch] >= 0 && var[ch] <= kMaxVariance))
      throw InputError(where + ": variance " + kCh[ch] + " = " + std::to_string(var[ch]) + " is outside 0..16256.25");
    if (count == 0 && (mean[ch] != 0 || var[ch] != 0))
      throw InputError(where + ": pixel count is 0 but the statistics are not");
  }
}

}  // namespace cp::color
