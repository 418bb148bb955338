// Incremental per-channel mean/variance (Welford), with batch merge (Chan et
// al.) so per-frame batches can be folded into a color's running statistics.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace cp::color {

class GaussStats {
 public:
  void add(double y, double cb, double cr);
  void merge(const GaussStats& other);  // exact combination of two disjoint samples
  void reset() { *this = GaussStats(); }

  // Rebuilds statistics from stored moments (file import). var is population variance.
  // Call checkMoments first on untrusted input.
  static GaussStats fromMoments(uint64_t count, const std::array<double, 3>& mean, const std::array<double, 3>& var);

  uint64_t count() const { return n_; }
  double mean(int ch) const { return mean_[ch]; }
  // Population variance (divide by n): the ML estimate the paper's Gaussian uses.
  double variance(int ch) const {
    if (stored_) return storedVar_[ch];
    return n_ ? m2_[ch] / static_cast<double>(n_) : 0.0;
  }
  const std::array<double, 3>& means() const { return mean_; }

 private:
  uint64_t n_ = 0;
  std::array<double, 3> mean_{};
  std::array<double, 3> m2_{};  // sum of squared deviations from the mean
  // Variance as read from a file, returned exactly until a pixel is added
  // ((var * n) / n is not always var, and a file read and written again must
  // store the same bits).
  std::array<double, 3> storedVar_{};
  bool stored_ = false;
};

// Throws InputError (prefixed by `where`) unless the moments could come from
// 8-bit pixels: means in 0..255, variances in 0..127.5^2, all finite, and
// count 0 only with all-zero moments.
void checkMoments(uint64_t count, const std::array<double, 3>& mean, const std::array<double, 3>& var,
                  const std::string& where);

}  // namespace cp::color
