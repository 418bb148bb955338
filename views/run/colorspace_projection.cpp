#include "chromaplan/views/run/colorspace_projection.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "chromaplan/util/math.hpp"

namespace cp::views {

const ProjectionAxes& projectionAxes(Projection p) {
  static const ProjectionAxes kAxes[kProjectionCount] = {
      {1, 2, 0, "Cb-Cr", "cbcr"}, {0, 1, 2, "Y-Cb", "ycb"}, {0, 2, 1, "Y-Cr", "ycr"}};
  return kAxes[static_cast<int>(p)];
}

std::optional<Projection> projectionFromKey(const std::string& key) {
  for (int i = 0; i < kProjectionCount; ++i)
    if (key == projectionAxes(static_cast<Projection>(i)).key) return static_cast<Projection>(i);
  return std::nullopt;
}

const char* channelName(int channel) {
  static const char* kNames[3] = {"Y", "Cb", "Cr"};
  return kNames[std::clamp(channel, 0, 2)];
}

Eigen::Matrix3d covarianceOf(const GaussianDisplay& g) {
  return Eigen::Vector3d(std::max(g.var[0], 0.0), std::max(g.var[1], 0.0), std::max(g.var[2], 0.0)).asDiagonal();
}

std::vector<Eigen::Vector2d> projectedEllipse(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, Projection p,
                                              double k, int n) {
  const ProjectionAxes& a = projectionAxes(p);
  Eigen::Matrix2d s;
  s << cov(a.across, a.across), cov(a.across, a.up), cov(a.up, a.across), cov(a.up, a.up);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(s);
  const Eigen::Vector2d m(mean[a.across], mean[a.up]);
  // Semi-axes k sqrt(lambda_i) along the eigenvectors (rounding can make a lambda slightly negative).
  const Eigen::Vector2d r0 = eig.eigenvectors().col(0) * k * std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
  const Eigen::Vector2d r1 = eig.eigenvectors().col(1) * k * std::sqrt(std::max(eig.eigenvalues()[1], 0.0));
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n;
    out.push_back(m + std::cos(t) * r0 + std::sin(t) * r1);
  }
  return out;
}

std::array<int, 3> planePoint(Projection p, int across, int up, int slice) {
  const ProjectionAxes& a = projectionAxes(p);
  std::array<int, 3> v{};
  v[a.across] = across;
  v[a.up] = up;
  v[a.normal] = slice;
  return v;
}

color::ChannelBox dataBox(const std::vector<GaussianDisplay>& gaussians,
                          const std::optional<color::ChannelBox>& mapBounds, double k) {
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  auto include = [&](int c, double a, double b) { lo[c] = std::min(lo[c], a), hi[c] = std::max(hi[c], b); };
  for (const GaussianDisplay& g : gaussians) {
    if (g.samples <= 0) continue;
    for (int c = 0; c < 3; ++c) {
      const double r = k * std::sqrt(std::max(g.var[c], 0.0));
      include(c, g.mean[c] - r, g.mean[c] + r);
    }
  }
  if (mapBounds)
    for (int c = 0; c < 3; ++c) include(c, mapBounds->lo[c], mapBounds->hi[c]);
  color::ChannelBox box;  // the whole cube
  if (hi[0] < lo[0]) return box;
  for (int c = 0; c < 3; ++c) {
    int l = std::clamp(static_cast<int>(std::floor(lo[c] / 32)) * 32, 0, 224);
    int h = std::clamp(static_cast<int>(std::ceil(hi[c] / 32)) * 32, 32, 256);
    if (h - l < 32) h = l + 32;
    box.lo[c] = l;
    box.hi[c] = std::min(h, 255);
  }
  return box;
}

std::vector<int> ticks(int lo, int hi, int step) {
  std::vector<int> out;
  if (step <= 0) return out;
  for (int v = (std::max(lo, 0) + step - 1) / step * step; v <= hi; v += step) out.push_back(v);
  if (hi == 255 && (out.empty() || out.back() != 255)) out.push_back(255);
  return out;
}

double distanceToFit(double radius, double viewAngleDeg, double aspect) {
  const double halfV = viewAngleDeg * kPi / 360;
  const double halfH = std::atan(std::tan(halfV) * std::max(aspect, 1e-3));
  return radius / std::sin(std::min(halfV, halfH));
}

}  // namespace cp::views
