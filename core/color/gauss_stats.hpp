// Incremental per-channel mean/variance (Welford), with batch merge (Chan et
// al.) so per-frame batches can be folded into a color's running statistics.
#pragma once

#include <array>
#include <cstdint>

namespace cp::color {

class GaussStats {
 public:
  void add(double y, double cb, double cr);
  void merge(const GaussStats& other);  // exact combination of two disjoint samples
  void reset() { *this = GaussStats(); }

  // Rebuilds statistics from stored moments (file import). var is population variance.
  static GaussStats fromMoments(uint64_t count, const std::array<double, 3>& mean, const std::array<double, 3>& var);

  uint64_t count() const { return n_; }
  double mean(int ch) const { return mean_[ch]; }
  // Population variance (divide by n): the ML estimate the paper's Gaussian uses.
  double variance(int ch) const { return n_ ? m2_[ch] / static_cast<double>(n_) : 0.0; }
  const std::array<double, 3>& means() const { return mean_; }

 private:
  uint64_t n_ = 0;
  std::array<double, 3> mean_{};
  std::array<double, 3> m2_{};  // sum of squared deviations from the mean
};

}  // namespace cp::color
