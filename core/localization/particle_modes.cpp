#include "chromaplan/localization/particle_modes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "chromaplan/util/math.hpp"

namespace cp {

namespace {

bool within(const Pose2& a, const Pose2& c, double radius, double angle) {
  return std::hypot(a.x - c.x, a.y - c.y) <= radius && std::abs(wrapAngle(a.theta - c.theta)) <= angle;
}

// Weighted mean of the unassigned particles inside the window around `c`.
PoseMode windowMean(const std::vector<Particle>& ps, const std::vector<char>& used, const Pose2& c, double radius,
                    double angle) {
  PoseMode m;
  double sw = 0, sx = 0, sy = 0, ss = 0, sc = 0;
  for (size_t i = 0; i < ps.size(); ++i) {
    if (used[i] || !within(ps[i].pose, c, radius, angle)) continue;
    const double w = ps[i].weight;
    sw += w, sx += w * ps[i].pose.x, sy += w * ps[i].pose.y;
    ss += w * std::sin(ps[i].pose.theta), sc += w * std::cos(ps[i].pose.theta);
  }
  if (sw <= 0) {
    m.pose = c;
    return m;
  }
  m.pose = Pose2{sx / sw, sy / sw, std::atan2(ss, sc)};
  m.weight = sw;
  return m;
}

}  // namespace

std::vector<PoseMode> particleModes(const std::vector<Particle>& particles, double radius, double angle, int maxModes) {
  std::vector<PoseMode> out;
  double total = 0;
  for (const auto& p : particles) total += p.weight;
  if (total <= 0) return out;
  std::vector<size_t> order(particles.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return particles[a].weight > particles[b].weight; });
  std::vector<char> used(particles.size(), 0);
  for (size_t seed : order) {
    if (static_cast<int>(out.size()) >= maxModes) break;
    if (used[seed]) continue;
    Pose2 c = particles[seed].pose;
    for (int it = 0; it < 8; ++it) {
      const Pose2 n = windowMean(particles, used, c, radius, angle).pose;
      const bool still = std::hypot(n.x - c.x, n.y - c.y) < 1e-3 && std::abs(wrapAngle(n.theta - c.theta)) < 1e-3;
      c = n;
      if (still) break;
    }
    PoseMode m = windowMean(particles, used, c, radius, angle);
    double vxy = 0, vth = 0;
    for (size_t i = 0; i < particles.size(); ++i) {
      if (used[i] || !within(particles[i].pose, c, radius, angle)) continue;
      const double w = particles[i].weight;
      vxy += w * (std::pow(particles[i].pose.x - m.pose.x, 2) + std::pow(particles[i].pose.y - m.pose.y, 2));
      vth += w * std::pow(wrapAngle(particles[i].pose.theta - m.pose.theta), 2);
      used[i] = 1;
    }
    used[seed] = 1;
    if (m.weight <= 0) continue;
    m.sdXY = std::sqrt(vxy / m.weight);
    m.sdTheta = std::sqrt(vth / m.weight);
    m.weight /= total;
    out.push_back(m);
  }
  std::stable_sort(out.begin(), out.end(), [](const PoseMode& a, const PoseMode& b) { return a.weight > b.weight; });
  return out;
}

Pose2 PlaneTransform::apply(const Pose2& p) const {
  return Pose2{c * p.x - s * p.y + tx, s * p.x + c * p.y + ty, wrapAngle(p.theta + dtheta)};
}

Eigen::Vector2d PlaneTransform::apply(const Eigen::Vector2d& v) const {
  return {c * v.x() - s * v.y() + tx, s * v.x() + c * v.y() + ty};
}

PlaneTransform PlaneTransform::inverse() const {
  PlaneTransform t;
  t.c = c, t.s = -s, t.dtheta = -dtheta;
  t.tx = -(c * tx + s * ty);
  t.ty = -(-s * tx + c * ty);
  return t;
}

PlaneTransform transformBetween(const Pose2& from, const Pose2& to) {
  PlaneTransform t;
  t.dtheta = wrapAngle(to.theta - from.theta);
  t.c = std::cos(t.dtheta), t.s = std::sin(t.dtheta);
  t.tx = to.x - (t.c * from.x - t.s * from.y);
  t.ty = to.y - (t.s * from.x + t.c * from.y);
  return t;
}

}  // namespace cp
