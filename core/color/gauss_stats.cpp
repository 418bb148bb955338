#include "chromaplan/color/gauss_stats.hpp"

namespace cp::color {

void GaussStats::add(double y, double cb, double cr) {
  const double v[3] = {y, cb, cr};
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
  return s;
}

}  // namespace cp::color
