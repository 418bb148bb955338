#include "chromaplan/world/collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "chromaplan/util/math.hpp"
#include "chromaplan/world/footprint.hpp"

namespace cp {

bool clipSegmentToBox(Eigen::Vector2d& a, Eigen::Vector2d& b, double hx, double hy) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() + hx, hx - a.x(), a.y() + hy, hy - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Eigen::Vector2d a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

namespace {

bool solidKind(ObjectKind k) {
  return k != ObjectKind::Line && k != ObjectKind::Carpet;
}

// Does the segment a-b (body frame) touch the box |x| <= hx, |y| <= hy?
bool segmentHitsBox(Eigen::Vector2d a, Eigen::Vector2d b, double hx, double hy) {
  return clipSegmentToBox(a, b, hx, hy);
}

// World point -> body frame at `pose`.
Eigen::Vector2d toBody(const Pose2& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const Eigen::Vector2d d = p - Eigen::Vector2d(pose.x, pose.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

double pointBoxDistance(const Eigen::Vector2d& p, double hx, double hy) {
  const double dx = std::max(std::abs(p.x()) - hx, 0.0), dy = std::max(std::abs(p.y()) - hy, 0.0);
  return std::hypot(dx, dy);
}

}  // namespace

BodyCollider::BodyCollider(const World& world, const BodyShape& body) : body_(body) {
  for (size_t oi = 0; oi < world.objects.size(); ++oi) {
    const WorldObject& o = world.objects[oi];
    if (!solidKind(o.kind)) continue;
    for (size_t ri = 0; ri < o.regions.size(); ++ri) {
      const PlacedRegion p = world.place(static_cast<int>(oi), static_cast<int>(ri));
      if (p.billboard) {
        discs_.push_back({p.center.head<2>(), p.width / 2});
      } else if (std::abs(p.normal.z()) <= 0.7) {  // vertical: its base is a wall segment
        const Eigen::Vector2d c = p.center.head<2>(), u = p.u.head<2>() * (p.width / 2);
        segments_.push_back({c - u, c + u});
      }  // flat regions (rugs, lines) are walked over
    }
  }
}

bool BodyCollider::collides(const Pose2& pose) const {
  const double hx = body_.length / 2, hy = body_.width / 2;
  const double reach = std::hypot(hx, hy);
  const Eigen::Vector2d centre(pose.x, pose.y);
  for (const Disc& d : discs_) {
    if ((d.c - centre).norm() > reach + d.r) continue;
    if (pointBoxDistance(toBody(pose, d.c), hx, hy) < d.r) return true;
  }
  for (const Segment& s : segments_) {
    if (pointSegmentDistance(centre, s.a, s.b) > reach) continue;
    if (segmentHitsBox(toBody(pose, s.a), toBody(pose, s.b), hx, hy)) return true;
  }
  return false;
}

Eigen::Vector2d BodyCollider::contactTangent(const Pose2& pose) const {
  const Eigen::Vector2d centre(pose.x, pose.y);
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d tangent(1, 0);
  for (const Segment& s : segments_) {
    const double d = pointSegmentDistance(centre, s.a, s.b);
    if (d < best && (s.b - s.a).norm() > 1e-9) best = d, tangent = (s.b - s.a).normalized();
  }
  for (const Disc& c : discs_) {
    const Eigen::Vector2d n = centre - c.c;
    const double d = n.norm() - c.r;
    if (d < best && n.norm() > 1e-9) best = d, tangent = Eigen::Vector2d(-n.y(), n.x()).normalized();
  }
  return tangent;
}

BodyCollider::Move BodyCollider::step(const Pose2& from, const Pose2& to) const {
  if (!collides(to)) return {to, false};
  Move m;
  m.blocked = true;
  // Slide: keep the part of the translation along the surface touched, less friction.
  const Eigen::Vector2d d(to.x - from.x, to.y - from.y), t = contactTangent(to);
  const Eigen::Vector2d slide = t * (d.dot(t) * (1.0 - body_.friction));
  for (double theta : {to.theta, from.theta}) {
    const Pose2 p{from.x + slide.x(), from.y + slide.y(), theta};
    if (!collides(p)) return m.pose = p, m;
  }
  // Stuck: turn in place if that is free, else nothing moves.
  const Pose2 turn{from.x, from.y, to.theta};
  m.pose = collides(turn) ? from : turn;
  return m;
}

BodyCollider::Move BodyCollider::move(const Pose2& from, const Pose2& to) const {
  if (collides(from)) return {to, false};  // already overlapping: let it get clear
  const double dist = std::hypot(to.x - from.x, to.y - from.y);
  const int n = std::max(1, static_cast<int>(std::ceil(dist / 0.02)));
  const double dtheta = wrapAngle(to.theta - from.theta);
  Move m{from, false};
  for (int i = 1; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    const Pose2 target = m.blocked ? Pose2{m.pose.x + (to.x - from.x) / n, m.pose.y + (to.y - from.y) / n,
                                           wrapAngle(m.pose.theta + dtheta / n)}
                                   : Pose2{from.x + f * (to.x - from.x), from.y + f * (to.y - from.y),
                                           wrapAngle(from.theta + f * dtheta)};
    const Move s = step(m.pose, target);
    m.pose = s.pose;
    m.blocked = m.blocked || s.blocked;
  }
  if (!m.blocked) m.pose = to;  // bit-identical to the unconstrained motion when nothing is touched
  return m;
}

}  // namespace cp
