#include "chromaplan/world/constraints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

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

std::vector<ConstraintViolation> checkConstraints(const World& w, const ConstraintOptions& opt) {
  std::vector<ConstraintViolation> out;
  std::vector<int> lm;
  for (size_t i = 0; i < w.objects.size(); ++i)
    if (w.objects[i].landmark()) lm.push_back(static_cast<int>(i));
  std::vector<Footprint> fp(w.objects.size());
  for (int i : lm) fp[i] = objectFootprint(w, i);

  // Rule 1: 600 mm between landmark footprints.
  for (size_t a = 0; a < lm.size(); ++a)
    for (size_t b = a + 1; b < lm.size(); ++b) {
      double d = footprintDistance(fp[lm[a]], fp[lm[b]]);
      if (d < opt.minDistance) {
        ConstraintViolation v{ConstraintViolation::Rule::MinDistance, lm[a], lm[b], d, opt.minDistance, ""};
        v.message = "objects '" + w.objects[lm[a]].id + "' and '" + w.objects[lm[b]].id + "' are " + fmt(d * 1000, 4) +
                    " mm apart (minimum " + fmt(opt.minDistance * 1000, 4) + " mm)";
        out.push_back(v);
      }
    }

  // Rule 2: same-dimension single-color objects at least 90 degrees apart, seen
  // from the canonical view pose of each of them (where the robot would stand to
  // learn that object's color). All colors count as unknown: a static check
  // cannot know the learning order, so it takes the worst case.
  for (size_t a = 0; a < lm.size(); ++a)
    for (size_t b = a + 1; b < lm.size(); ++b) {
      const auto& oa = w.objects[lm[a]];
      const auto& ob = w.objects[lm[b]];
      if (singleColor(oa) < 0 || singleColor(ob) < 0) continue;
      auto da = dimensions(oa), db = dimensions(ob);
      if (std::abs(da.first - db.first) > opt.sameDimensionTolerance ||
          std::abs(da.second - db.second) > opt.sameDimensionTolerance || oa.regions.size() != ob.regions.size())
        continue;
      double worst = kPi;
      for (int from : {lm[a], lm[b]}) {
        Pose2 vp = canonicalViewPose(w, from);
        double ba = std::atan2(oa.pose.y - vp.y, oa.pose.x - vp.x);
        double bb = std::atan2(ob.pose.y - vp.y, ob.pose.x - vp.x);
        worst = std::min(worst, std::abs(wrapAngle(ba - bb)));
      }
      if (worst < opt.minSeparationAngle) {
        ConstraintViolation v{
            ConstraintViolation::Rule::SameDimensionAngle, lm[a], lm[b], worst, opt.minSeparationAngle, ""};
        v.message = "objects '" + oa.id + "' and '" + ob.id +
                    "' have the same dimensions and a single color each, and are only " + fmt(worst * 180 / kPi) +
                    " deg apart as seen from where either would be learnt (minimum " +
                    fmt(opt.minSeparationAngle * 180 / kPi) + " deg)";
        out.push_back(v);
      }
    }

  // Placement: the start pose must not be inside a landmark's keep-out zone.
  for (int i : lm) {
    Footprint start;
    Eigen::Vector2d s(w.start.x, w.start.y);
    start.segments.push_back({s, s});
    double d = footprintDistance(start, fp[i]);
    if (d < 0.15) {
      ConstraintViolation v{ConstraintViolation::Rule::Placement, i, -1, d, 0.15, ""};
      v.message =
          "start pose is " + fmt(d * 1000, 4) + " mm from object '" + w.objects[i].id + "' (the robot would collide)";
      out.push_back(v);
    }
  }
  return out;
}

}  // namespace cp
