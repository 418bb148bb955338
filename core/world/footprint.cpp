#include "chromaplan/world/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cp {

Footprint objectFootprint(const World& w, int oi) {
  Footprint f;
  const auto& o = w.objects[oi];
  for (size_t r = 0; r < o.regions.size(); ++r) {
    PlacedRegion p = w.place(oi, static_cast<int>(r));
    Eigen::Vector2d c = p.center.head<2>();
    if (p.billboard) {
      // A cylinder of diameter `width`: approximate by two crossing diameters.
      Eigen::Vector2d a(p.width / 2, 0), b(0, p.width / 2);
      f.segments.push_back({c - a, c + a});
      f.segments.push_back({c - b, c + b});
    } else {
      Eigen::Vector2d u = p.u.head<2>() * (p.width / 2);
      if (std::abs(p.normal.z()) > 0.7) {  // flat: its footprint is the whole rectangle; use both axes
        Eigen::Vector2d v = p.v.head<2>() * (p.height / 2);
        f.segments.push_back({c - u - v, c + u - v});
        f.segments.push_back({c - u + v, c + u + v});
        f.segments.push_back({c - u - v, c - u + v});
        f.segments.push_back({c + u - v, c + u + v});
      } else {
        f.segments.push_back({c - u, c + u});
      }
    }
  }
  return f;
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Eigen::Vector2d ab = b - a;
  double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double segmentSegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                              const Eigen::Vector2d& d) {
  auto cross = [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x.x() * y.y() - x.y() * y.x(); };
  double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0;  // proper intersection
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                   pointSegmentDistance(d, a, b)});
}

double footprintDistance(const Footprint& f, const Footprint& g) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : f.segments)
    for (const auto& t : g.segments)
      best = std::min(best, segmentSegmentDistance(s.first, s.second, t.first, t.second));
  return best;
}

}  // namespace cp
