#include "chromaplan/world/constraints.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "chromaplan/util/math.hpp"
#include "chromaplan/world/footprint.hpp"

namespace cp {

namespace {

// An object "consists of only one color" if all its regions share a color.
int singleColor(const WorldObject& o) {
  std::set<int> c;
  for (const auto& r : o.regions) c.insert(r.colorIndex);
  return c.size() == 1 ? *c.begin() : -1;
}

// Dimensions: sorted (width, height) of the largest region plus the region count.
std::pair<double, double> dimensions(const WorldObject& o) {
  double bw = 0, bh = 0;
  for (const auto& r : o.regions)
    if (r.width * r.height > bw * bh) {
      bw = r.width;
      bh = r.height;
    }
  return {std::max(bw, bh), std::min(bw, bh)};
}

double wrapAngle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

// What the pair rules need of one landmark, computed once.
struct Landmark {
  int object = -1;
  Footprint footprint;
  int color = -1;                  // singleColor
  std::pair<double, double> dims;  // dimensions
  size_t regions = 0;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box of the footprint
};

// Rule 2 applies to the pair (single color each, same dimensions and region count).
bool sameDimensions(const Landmark& a, const Landmark& b, double tol) {
  return a.color >= 0 && b.color >= 0 && std::abs(a.dims.first - b.dims.first) <= tol &&
         std::abs(a.dims.second - b.dims.second) <= tol && a.regions == b.regions;
}

using Pairs = std::vector<std::pair<size_t, size_t>>;  // (a, b) positions in the landmark list, a < b

// Every pair whose footprints may be closer than `reach`: footprints that close have bounding
// boxes that overlap once each is grown by reach/2, so they share a cell of a uniform grid.
// Landmarks spanning many cells are paired with every other landmark instead of filling the
// grid. A superset of the violating pairs, sorted; the caller measures each exactly.
Pairs nearPairs(const std::vector<Landmark>& lm, double reach) {
  const size_t n = lm.size();
  if (!(reach > 0)) return {};  // distances are >= 0, so none is below a limit <= 0
  // A hair wider than reach/2, so rounding in the box arithmetic never loses a pair.
  const double grow = reach / 2 * (1 + 1e-9) + 1e-9;
  const double cell = reach;
  constexpr int64_t kMaxCellsPerLandmark = 64;
  std::unordered_map<uint64_t, std::vector<size_t>> grid;
  std::vector<size_t> large;
  for (size_t i = 0; i < n; ++i) {
    const Landmark& l = lm[i];
    const int64_t cx0 = static_cast<int64_t>(std::floor((l.x0 - grow) / cell));
    const int64_t cx1 = static_cast<int64_t>(std::floor((l.x1 + grow) / cell));
    const int64_t cy0 = static_cast<int64_t>(std::floor((l.y0 - grow) / cell));
    const int64_t cy1 = static_cast<int64_t>(std::floor((l.y1 + grow) / cell));
    if (!std::isfinite(reach) || (cx1 - cx0 + 1) * (cy1 - cy0 + 1) > kMaxCellsPerLandmark) {
      large.push_back(i);
      continue;
    }
    for (int64_t cx = cx0; cx <= cx1; ++cx)
      for (int64_t cy = cy0; cy <= cy1; ++cy)
        grid[static_cast<uint64_t>(cx) << 32 ^ static_cast<uint32_t>(cy)].push_back(i);
  }
  Pairs out;
  for (const auto& [key, members] : grid)
    for (size_t a = 0; a < members.size(); ++a)
      for (size_t b = a + 1; b < members.size(); ++b) out.emplace_back(members[a], members[b]);  // ascending
  for (size_t big : large)
    for (size_t i = 0; i < n; ++i)
      if (i != big) out.emplace_back(std::min(big, i), std::max(big, i));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Every pair rule 2 applies to, sorted: single-color landmarks sorted by their longer
// dimension, each compared only with those within the tolerance of it.
Pairs sameDimensionPairs(const std::vector<Landmark>& lm, double tol) {
  std::vector<size_t> order;
  for (size_t i = 0; i < lm.size(); ++i)
    if (lm[i].color >= 0) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return std::make_pair(lm[a].dims.first, a) < std::make_pair(lm[b].dims.first, b);
  });
  Pairs out;
  for (size_t i = 0; i < order.size(); ++i)
    for (size_t j = i + 1; j < order.size() && lm[order[j]].dims.first - lm[order[i]].dims.first <= tol; ++j) {
      const size_t a = std::min(order[i], order[j]), b = std::max(order[i], order[j]);
      if (sameDimensions(lm[a], lm[b], tol)) out.emplace_back(a, b);
    }
  std::sort(out.begin(), out.end());
  return out;
}

std::string fmt(double v, int prec = 3) {
  std::ostringstream ss;
  ss.precision(prec);
  ss << v;
  return ss.str();
}

}  // namespace

Pose2 canonicalViewPose(const World& w, int oi, double hfov) {
  const auto& o = w.objects[oi];
  int best = 0;
  for (size_t r = 0; r < o.regions.size(); ++r)
    if (o.regions[r].width * o.regions[r].height > o.regions[best].width * o.regions[best].height)
      best = static_cast<int>(r);
  PlacedRegion p = w.place(oi, best);
  Eigen::Vector2d c = p.center.head<2>();
  Eigen::Vector2d n;
  if (p.billboard || std::abs(p.normal.z()) > 0.7) {
    n = -c;  // look at it from the field centre's side
    if (n.norm() < 1e-6) n = Eigen::Vector2d(1, 0);
  } else {
    n = p.normal.head<2>();
    if (n.dot(-c) < 0) n = -n;  // the side that faces the field
  }
  n.normalize();
  // The region spans about a third of the image width, but never closer than 0.5 m.
  double d = std::max(0.5, 3 * p.width / (2 * std::tan(hfov / 2)));
  Eigen::Vector2d pos = c + d * n;
  const double hx = w.field.length / 2, hy = w.field.width / 2;
  pos.x() = std::clamp(pos.x(), -hx, hx);
  pos.y() = std::clamp(pos.y(), -hy, hy);
  Eigen::Vector2d look = c - pos;
  return Pose2{pos.x(), pos.y(), std::atan2(look.y(), look.x())};
}

namespace {

std::vector<ConstraintViolation> check(const World& w, const ConstraintOptions& opt, bool pairwise) {
  std::vector<ConstraintViolation> out;
  std::vector<Landmark> lm;
  for (size_t i = 0; i < w.objects.size(); ++i) {
    if (!w.objects[i].landmark()) continue;
    Landmark l;
    l.object = static_cast<int>(i);
    l.footprint = objectFootprint(w, l.object);
    l.color = singleColor(w.objects[i]);
    l.dims = dimensions(w.objects[i]);
    l.regions = w.objects[i].regions.size();
    l.x0 = l.y0 = std::numeric_limits<double>::infinity();
    l.x1 = l.y1 = -std::numeric_limits<double>::infinity();
    for (const auto& [p, q] : l.footprint.segments)
      for (const Eigen::Vector2d& e : {p, q}) {
        l.x0 = std::min(l.x0, e.x()), l.x1 = std::max(l.x1, e.x());
        l.y0 = std::min(l.y0, e.y()), l.y1 = std::max(l.y1, e.y());
      }
    lm.push_back(std::move(l));
  }

  // Both pair rules take pairs (a, b), a < b, in ascending order: every pair for the
  // pairwise oracle, or the candidates the grid and the dimension sort leave.
  auto forPairs = [&](const std::function<Pairs()>& candidates, const std::function<void(size_t, size_t)>& fn) {
    if (pairwise) {
      for (size_t a = 0; a < lm.size(); ++a)
        for (size_t b = a + 1; b < lm.size(); ++b) fn(a, b);
    } else {
      for (const auto& [a, b] : candidates()) fn(a, b);
    }
  };

  // Rule 1: 600 mm between landmark footprints.
  forPairs([&] { return nearPairs(lm, opt.minDistance); },
           [&](size_t a, size_t b) {
             const int ia = lm[a].object, ib = lm[b].object;
             double d = footprintDistance(lm[a].footprint, lm[b].footprint);
             if (d < opt.minDistance) {
               ConstraintViolation v{ConstraintViolation::Rule::MinDistance, ia, ib, d, opt.minDistance, ""};
               v.message = "objects '" + w.objects[ia].id + "' and '" + w.objects[ib].id + "' are " + fmt(d * 1000, 4) +
                           " mm apart (minimum " + fmt(opt.minDistance * 1000, 4) + " mm)";
               out.push_back(v);
             }
           });

  // Rule 2: same-dimension single-color objects at least 90 degrees apart, seen
  // from the canonical view pose of each of them (where the robot would stand to
  // learn that object's color). All colors count as unknown: a static check
  // cannot know the learning order, so it takes the worst case.
  std::vector<std::optional<Pose2>> viewPose(lm.size());
  auto view = [&](size_t i) -> const Pose2& {
    if (!viewPose[i]) viewPose[i] = canonicalViewPose(w, lm[i].object);
    return *viewPose[i];
  };
  forPairs([&] { return sameDimensionPairs(lm, opt.sameDimensionTolerance); },
           [&](size_t a, size_t b) {
             if (!sameDimensions(lm[a], lm[b], opt.sameDimensionTolerance)) return;
             const auto& oa = w.objects[lm[a].object];
             const auto& ob = w.objects[lm[b].object];
             double worst = kPi;
             for (size_t from : {a, b}) {
               const Pose2& vp = view(from);
               double ba = std::atan2(oa.pose.y - vp.y, oa.pose.x - vp.x);
               double bb = std::atan2(ob.pose.y - vp.y, ob.pose.x - vp.x);
               worst = std::min(worst, std::abs(wrapAngle(ba - bb)));
             }
             if (worst < opt.minSeparationAngle) {
               ConstraintViolation v{ConstraintViolation::Rule::SameDimensionAngle,
                                     lm[a].object,
                                     lm[b].object,
                                     worst,
                                     opt.minSeparationAngle,
                                     ""};
               v.message = "objects '" + oa.id + "' and '" + ob.id +
                           "' have the same dimensions and a single color each, and are only " +
                           fmt(worst * 180 / kPi) + " deg apart as seen from where either would be learnt (minimum " +
                           fmt(opt.minSeparationAngle * 180 / kPi) + " deg)";
               out.push_back(v);
             }
           });

  // Placement: the start pose must not be inside a landmark's keep-out zone.
  for (const Landmark& l : lm) {
    const int i = l.object;
    Footprint start;
    Eigen::Vector2d s(w.start.x, w.start.y);
    start.segments.push_back({s, s});
    double d = footprintDistance(start, l.footprint);
    if (d < 0.15) {
      ConstraintViolation v{ConstraintViolation::Rule::Placement, i, -1, d, 0.15, ""};
      v.message =
          "start pose is " + fmt(d * 1000, 4) + " mm from object '" + w.objects[i].id + "' (the robot would collide)";
      out.push_back(v);
    }
  }
  // Any solid object (walls, goal panels, clutter too), against the body's real outline.
  if ((out.empty() || out.back().rule != ConstraintViolation::Rule::Placement) &&
      BodyCollider(w, opt.startBody).collides(w.start)) {
    const Pose2& start = w.start;
    for (size_t i = 0; i < w.objects.size(); ++i) {  // which object: only on this failure path
      World only = w;
      only.objects = {w.objects[i]};
      if (!BodyCollider(only, opt.startBody).collides(start)) continue;
      ConstraintViolation v{ConstraintViolation::Rule::Placement, static_cast<int>(i), -1, 0, 0, ""};
      v.message = "the robot's body (" + fmt(opt.startBody.length * 100) + " x " + fmt(opt.startBody.width * 100) +
                  " cm) at the start pose overlaps object '" + w.objects[i].id + "'";
      out.push_back(v);
      break;
    }
  }
  return out;
}

}  // namespace

std::vector<ConstraintViolation> checkConstraints(const World& w, const ConstraintOptions& opt) {
  return check(w, opt, false);
}

std::vector<ConstraintViolation> checkConstraintsPairwise(const World& w, const ConstraintOptions& opt) {
  return check(w, opt, true);
}

}  // namespace cp
