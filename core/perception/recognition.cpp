#include "chromaplan/perception/recognition.hpp"

#include <algorithm>
#include <cmath>

#include "chromaplan/color/regions.hpp"
#include "chromaplan/perception/field_colors.hpp"

namespace cp {

namespace {

// At most n points, evenly spaced through the list (keeps the columns' spread).
std::vector<Eigen::Vector2d> evenSubset(std::vector<Eigen::Vector2d> pts, int n) {
  n = std::max(1, n);
  if (static_cast<int>(pts.size()) <= n) return pts;
  std::vector<Eigen::Vector2d> sub;
  sub.reserve(n);
  for (int i = 0; i < n; ++i) sub.push_back(pts[static_cast<size_t>(i) * pts.size() / n]);
  return sub;
}

bool known(const std::vector<bool>& k, int c) {
  return c >= 0 && c < static_cast<int>(k.size()) && k[c];
}

// Tangent of the elevation of a world ray.
double tanElev(const Eigen::Vector3d& r) {
  return r.z() / std::max(1e-9, std::hypot(r.x(), r.y()));
}

struct GoalModel {
  int object = -1;
  int color = -1;
  double height = 0.3, width = 0.8, depth = 0.3;
};

struct BeaconModel {
  int object = -1;
  int top = -1, bottom = -1;         // palette indices
  double zTop = 0.4, zBottom = 0.2;  // top of the top band, bottom of the bottom band
  double bandHeight = 0.1, width = 0.1;
  std::vector<int> colors;  // every color of the object
};

// Builds the landmark observation geometry: a point `dh` metres (horizontal)
// from the camera along the ray through (u, v), expressed from the robot centre.
void placeObservation(const Camera& cam, double u, double v, double dh, LandmarkObservation& o) {
  const Eigen::Vector3d r = cam.ray(u, v);
  Eigen::Vector2d dir(r.x(), r.y());
  if (dir.norm() < 1e-9) dir = Eigen::Vector2d(1, 0);
  dir.normalize();
  const Eigen::Vector2d c(cam.pose().t.x(), cam.pose().t.y());
  const Eigen::Vector2d p = c + dir * dh;
  o.bearing = std::atan2(p.y(), p.x());
  o.distance = p.norm();
  o.elevation = std::atan(tanElev(r));
}

bool touchesBorder(const color::Region& r, const cv::Mat& img, bool* horiz, bool* top, bool* bottom) {
  *horiz = r.x <= 0 || r.x + r.width >= img.cols;
  *top = r.y <= 0;
  *bottom = r.y + r.height >= img.rows;
  return *horiz || *top || *bottom;
}

}  // namespace

Eigen::Vector2d landmarkPoint(const World& world, int objectIndex) {
  const WorldObject& o = world.objects.at(objectIndex);
  if (o.kind == ObjectKind::Goal && !o.regions.empty()) {
    int best = 0;
    for (size_t j = 1; j < o.regions.size(); ++j)
      if (o.regions[j].width * o.regions[j].height > o.regions[best].width * o.regions[best].height)
        best = static_cast<int>(j);
    const PlacedRegion p = world.place(objectIndex, best);
    return Eigen::Vector2d(p.center.x(), p.center.y());
  }
  return Eigen::Vector2d(o.pose.x, o.pose.y);
}

Observations recognizeObjects(const World& world, const std::vector<bool>& colorKnown, const cv::Mat& labels,
                              const Camera& cam, const RecognitionOptions& opt) {
  Observations out;
  if (labels.empty() || labels.type() != CV_8UC1) return out;
  const double fx = cam.intrinsics().fx(), fy = cam.intrinsics().fy();
  const double camZ = cam.pose().t.z();

  // --- world models of the landmarks ---
  std::vector<GoalModel> goals;
  std::vector<BeaconModel> beacons;
  for (size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& o = world.objects[i];
    if (o.regions.empty()) continue;
    if (o.kind == ObjectKind::Goal) {
      GoalModel g;
      g.object = static_cast<int>(i);
      g.color = o.regions[0].colorIndex;
      bool single = true;
      double h = 0, wmax = 0, wmin = 1e9;
      for (const auto& r : o.regions) {
        single = single && r.colorIndex == g.color;
        h = std::max(h, r.offset.z() + r.height / 2);
        wmax = std::max(wmax, r.width);
        wmin = std::min(wmin, r.width);
      }
      if (!single || g.color < 0) continue;  // multi-colored goals are not handled
      g.height = h;
      g.width = wmax;
      g.depth = wmin;
      goals.push_back(g);
    } else if (o.kind == ObjectKind::Beacon) {
      // The two highest regions are the bands (top, bottom).
      std::vector<int> idx(o.regions.size());
      for (size_t j = 0; j < idx.size(); ++j) idx[j] = static_cast<int>(j);
      std::sort(idx.begin(), idx.end(),
                [&](int a, int b) { return o.regions[a].offset.z() > o.regions[b].offset.z(); });
      if (idx.size() < 2) continue;
      const RegionDef& t = o.regions[idx[0]];
      const RegionDef& b = o.regions[idx[1]];
      if (t.colorIndex < 0 || b.colorIndex < 0 || t.colorIndex == b.colorIndex) continue;
      BeaconModel m;
      m.object = static_cast<int>(i);
      m.top = t.colorIndex;
      m.bottom = b.colorIndex;
      m.zTop = t.offset.z() + t.height / 2;
      m.zBottom = b.offset.z() - b.height / 2;
      m.bandHeight = 0.5 * (t.height + b.height);
      m.width = 0.5 * (t.width + b.width);
      for (const auto& r : o.regions) m.colors.push_back(r.colorIndex);
      beacons.push_back(m);
    }
  }

  const std::vector<color::Region> regions = color::findRegions(labels, 8);
  std::vector<bool> used(regions.size(), false);
  const double pxAngle = std::atan(opt.pixelSigma / fx);

  // --- beacons ---
  if (opt.detectBeacons) {
    for (const BeaconModel& m : beacons) {
      if (!known(colorKnown, m.top) || !known(colorKnown, m.bottom)) continue;
      if (opt.requireAllObjectColors) {
        bool all = true;
        for (int c : m.colors) all = all && known(colorKnown, c);
        if (!all) continue;
      }
      int bestT = -1, bestB = -1;
      double bestScore = 0;
      for (size_t a = 0; a < regions.size(); ++a) {
        const color::Region& rt = regions[a];
        if (used[a] || rt.label != m.top + 1 || rt.area < opt.minBandArea) continue;
        for (size_t b = 0; b < regions.size(); ++b) {
          const color::Region& rb = regions[b];
          if (used[b] || rb.label != m.bottom + 1 || rb.area < opt.minBandArea) continue;
          if (rt.cy >= rb.cy) continue;
          const double hmin = std::min(rt.height, rb.height), hmax = std::max(rt.height, rb.height);
          const double gap = rb.y - (rt.y + rt.height);
          if (gap < -0.3 * hmin - 1 || gap > 0.4 * hmax + 2) continue;
          const double ov = std::min(rt.x + rt.width, rb.x + rb.width) - std::max(rt.x, rb.x);
          const double wmin = std::min(rt.width, rb.width), wmax = std::max(rt.width, rb.width);
          if (ov < 0.5 * wmin) continue;
          const double wr = wmin / wmax;
          if (wr < 0.5) continue;
          // Band shape: expected height/width = bandHeight/width (the bottom band may be clipped by the top
          // band's region only through mixed pixels; the image border is handled below).
          const double expect = m.bandHeight / m.width;
          auto shapeFit = [&](const color::Region& r, bool clippedV) {
            const double asp = static_cast<double>(r.height) / std::max(1, r.width);
            const double q = asp / expect;
            if (clippedV) return q <= 2.5 ? 1.0 : 0.0;
            if (q < 0.4 || q > 2.5) return 0.0;
            return q < 1 ? q : 1 / q;
          };
          const double sT = shapeFit(rt, rt.y <= 0);
          const double sB = shapeFit(rb, rb.y + rb.height >= labels.rows);
          const double fillT = rt.area / static_cast<double>(rt.width * rt.height);
          const double fillB = rb.area / static_cast<double>(rb.width * rb.height);
          if (sT <= 0 || sB <= 0 || fillT < 0.45 || fillB < 0.45) continue;
          const double score = wr * std::sqrt(sT * sB) * std::min(1.0, std::sqrt(fillT * fillB) + 0.2) *
                               (hmin / hmax > 0.4 ? 1.0 : 0.6) * std::log1p(static_cast<double>(rt.area + rb.area));
          if (score > bestScore) {
            bestScore = score;
            bestT = static_cast<int>(a);
            bestB = static_cast<int>(b);
          }
        }
      }
      if (bestT < 0) continue;
      const color::Region& rt = regions[bestT];
      const color::Region& rb = regions[bestB];
      bool hT, topT, botT, hB, topB, botB;
      touchesBorder(rt, labels, &hT, &topT, &botT);
      touchesBorder(rb, labels, &hB, &topB, &botB);
      const bool clipH = hT || hB;
      const bool clipV = topT || botB;
      used[bestT] = used[bestB] = true;

      LandmarkObservation o;
      // Beacons with the same band order (generated worlds may have several) are
      // indistinguishable: every one is a candidate and localization associates.
      for (const BeaconModel& other : beacons)
        if (other.top == m.top && other.bottom == m.bottom) o.candidates.push_back(other.object);
      o.objectIndex = o.candidates.size() == 1 ? m.object : -1;
      o.kind = ObjectKind::Beacon;
      o.colorIndex = m.top;
      o.colorIndex2 = m.bottom;
      const int x0 = std::min(rt.x, rb.x), x1 = std::max(rt.x + rt.width, rb.x + rb.width);
      const int y0 = rt.y, y1 = rb.y + rb.height;
      o.box = cv::Rect(x0, y0, x1 - x0, y1 - y0);
      o.clipped = clipH || clipV;
      const double u = 0.5 * (x0 + x1);
      const double vTop = y0, vBot = y1;
      const double tT = tanElev(cam.ray(u, vTop)), tB = tanElev(cam.ray(u, vBot));
      double dh = -1, relSigma = 0;
      const double hpx = vBot - vTop;
      if (!clipV && tT - tB > 1e-6) {
        dh = (m.zTop - m.zBottom) / (tT - tB);
        relSigma = std::sqrt(2.0) * opt.pixelSigma / std::max(1.0, hpx);
      }
      if (dh <= 0) {
        // Fall back on the apparent width (horizontal extent is unaffected by a vertical clip).
        const double wpx = std::max(1.0, static_cast<double>(std::max(rt.width, rb.width)));
        dh = m.width * fx / wpx;
        relSigma = std::sqrt(2.0) * opt.pixelSigma / wpx + 0.15;
      }
      placeObservation(cam, u, 0.5 * (vTop + vBot), dh, o);
      o.sigmaBearing = std::hypot(pxAngle, opt.bearingFloor) + (clipH ? 0.5 * (x1 - x0) / fx : 0.0);
      o.sigmaDistance = o.distance * std::hypot(relSigma, opt.distanceFloor) + 0.02;
      if (clipH) o.sigmaDistance = std::max(o.sigmaDistance, 0.5 * o.distance + 0.2);
      o.score = std::clamp(bestScore / std::log1p(static_cast<double>(rt.area + rb.area)), 0.0, 1.0);
      out.landmarks.push_back(o);
    }
  }

  // --- goals: the largest unused region of each known goal color ---
  if (opt.detectGoals) {
    std::vector<int> colorsDone;
    for (const GoalModel& g : goals) {
      if (!known(colorKnown, g.color)) continue;
      if (std::find(colorsDone.begin(), colorsDone.end(), g.color) != colorsDone.end()) continue;
      colorsDone.push_back(g.color);
      std::vector<int> cands;
      for (const GoalModel& h : goals)
        if (h.color == g.color) cands.push_back(h.object);
      int best = -1;
      for (size_t a = 0; a < regions.size(); ++a)
        if (!used[a] && regions[a].label == g.color + 1 && (best < 0 || regions[a].area > regions[best].area))
          best = static_cast<int>(a);
      if (best < 0 || regions[best].area < opt.minGoalArea) continue;
      const color::Region& r = regions[best];
      bool clipH, clipT, clipB;
      touchesBorder(r, labels, &clipH, &clipT, &clipB);
      // Shape: width/height within the range a goal can show (side view .. front view with the sides).
      const double asp = static_cast<double>(r.width) / std::max(1, r.height);
      const double aMin = 0.5 * std::min(g.width, g.depth) / g.height, aMax = 1.6 * (g.width + 2 * g.depth) / g.height;
      if (!clipH && !clipT && !clipB && (asp < aMin || asp > aMax)) continue;
      if (r.area < 0.3 * r.width * r.height) continue;

      // Top and bottom of the goal color in the central columns of the box.
      const int uc = r.x + r.width / 2;
      std::vector<int> tops, bots;
      for (int u = std::max(r.x, uc - 2); u <= std::min(r.x + r.width - 1, uc + 2); ++u) {
        int t = -1, b = -1;
        for (int v = r.y; v < r.y + r.height; ++v)
          if (labels.at<uint8_t>(v, u) == g.color + 1) {
            if (t < 0) t = v;
            b = v;
          }
        if (t >= 0) {
          tops.push_back(t);
          bots.push_back(b + 1);
        }
      }
      double vTop = r.y, vBot = r.y + r.height;
      if (!tops.empty()) {
        std::nth_element(tops.begin(), tops.begin() + tops.size() / 2, tops.end());
        std::nth_element(bots.begin(), bots.begin() + bots.size() / 2, bots.end());
        vTop = tops[tops.size() / 2];
        vBot = bots[bots.size() / 2];
      }
      const double u = r.x + 0.5 * r.width;
      const double tT = tanElev(cam.ray(u, vTop)), tB = tanElev(cam.ray(u, vBot));
      // A goal stands on the floor: an unclipped bottom edge at or above the
      // horizon is something raised (a beacon band of the goal's color), not a goal.
      if (!clipB && tB > -0.01) continue;
      double dHeight = -1, dGround = -1, sH = 0, sG = 0;
      const double hpx = vBot - vTop;
      if (!clipT && !clipB && tT - tB > 1e-6) {
        dHeight = g.height / (tT - tB);
        sH = dHeight * std::sqrt(2.0) * opt.pixelSigma / std::max(1.0, hpx);
      }
      if (!clipB && tB < -1e-3) {
        dGround = camZ / -tB;
        // d(dist)/dv: dist^2/(camZ) * (1/fy) per pixel, roughly.
        sG = dGround * dGround / camZ * opt.pixelSigma / fy;
      }
      if (dHeight > 0 && dGround > 0) {
        const double ratio = dHeight / dGround;
        if (ratio > opt.goalConsistency || ratio < 1 / opt.goalConsistency) continue;  // not a goal on the floor
      }
      double dh, sd;
      if (dHeight > 0 && dGround > 0) {
        const double wH = 1 / (sH * sH + 1e-6), wG = 1 / (sG * sG + 1e-6);
        dh = (wH * dHeight + wG * dGround) / (wH + wG);
        sd = 1 / std::sqrt(wH + wG);
      } else if (dGround > 0) {
        dh = dGround;
        sd = sG;
      } else if (dHeight > 0) {
        dh = dHeight;
        sd = sH;
      } else {
        // Bottom clipped: only a lower bound from the image's bottom row.
        const double tb = tanElev(cam.ray(u, labels.rows));
        dh = tb < -1e-3 ? camZ / -tb : 1.0;
        sd = 0.6 * dh + 0.3;
      }
      LandmarkObservation o;
      o.candidates = cands;
      o.objectIndex = cands.size() == 1 ? cands[0] : -1;
      o.kind = ObjectKind::Goal;
      o.colorIndex = g.color;
      o.box = cv::Rect(r.x, r.y, r.width, r.height);
      o.clipped = clipH || clipT || clipB;
      placeObservation(cam, u, 0.5 * (vTop + vBot), dh, o);
      // Which point of the goal the centre column hits depends on the view: the back panel
      // (reference point) from the front, a side panel from an oblique view: add depth/2 in quadrature.
      o.sigmaDistance =
          std::sqrt(sd * sd + std::pow(opt.distanceFloor * o.distance, 2) + std::pow(0.5 * g.depth, 2) * 0.25) + 0.02;
      o.sigmaBearing = std::hypot(pxAngle, opt.bearingFloor) + 0.08 * r.width / fx;
      if (clipH) {
        o.sigmaBearing += 0.5 * r.width / fx;
        o.sigmaDistance = std::max(o.sigmaDistance, 0.5 * o.distance + 0.2);
      }
      if (clipT || clipB) o.sigmaDistance = std::max(o.sigmaDistance, 0.6 * o.distance + 0.3);
      const double fill = r.area / static_cast<double>(r.width * r.height);
      o.score = std::clamp(fill, 0.0, 1.0) * (o.clipped ? 0.5 : 1.0);
      out.landmarks.push_back(o);
    }
  }

  // --- lines and wall bases: white runs next to green in sampled columns ---
  // ("white" and "green": the line and floor colors of the world model, field_colors.hpp)
  const FieldColors field = fieldColors(world);
  const int white = field.line, green = field.floor;
  out.lines.sigmaFloor = 0.02;
  out.lines.sigmaPerMetre = 0.02;
  out.lines.sigmaPerMetre2 = opt.pitchSigma / std::max(0.05, camZ);
  out.carpetEdge = out.lines;  // same error model (pitch jitter dominates far points); no points yet
  if (opt.detectLines && known(colorKnown, white) && known(colorKnown, green)) {
    const uint8_t W = static_cast<uint8_t>(white + 1), G = static_cast<uint8_t>(green + 1);
    std::vector<cv::Rect> skip;
    for (const auto& l : out.landmarks)
      if (l.kind == ObjectKind::Beacon)  // the white pole's base is not on a line
        skip.push_back(cv::Rect(l.box.x - 3, 0, l.box.width + 6, labels.rows));
    std::vector<Eigen::Vector2d> pts;
    const Eigen::Vector3d c = cam.pose().t;
    auto isG = [&](int v, int u) { return v >= 0 && v < labels.rows && labels.at<uint8_t>(v, u) == G; };
    for (int u = opt.lineColumnStep / 2; u < labels.cols; u += std::max(1, opt.lineColumnStep)) {
      bool skipCol = false;
      for (const auto& s : skip) skipCol = skipCol || (u >= s.x && u < s.x + s.width);
      if (skipCol) continue;
      int v = 0;
      while (v < labels.rows) {
        if (labels.at<uint8_t>(v, u) != W) {
          ++v;
          continue;
        }
        const int a = v;
        while (v < labels.rows && labels.at<uint8_t>(v, u) == W) ++v;
        const int b = v - 1;  // run [a, b]
        const bool gAbove = isG(a - 1, u) || isG(a - 2, u);
        const bool gBelow = isG(b + 1, u) || isG(b + 2, u);
        double row = -1;
        if (gAbove && gBelow && b - a + 1 <= opt.maxLineRunPx)
          row = 0.5 * (a + b + 1);  // flat line: centre of the run
        else if (gBelow && !gAbove)
          row = b + 1;  // wall (or line seen at the top edge): its ground contact
        if (row < 0) continue;
        const Eigen::Vector3d r = cam.ray(u + 0.5, row);
        if (r.z() > -0.02) continue;  // at or above the horizon
        const double s = -c.z() / r.z();
        const Eigen::Vector2d p(c.x() + s * r.x(), c.y() + s * r.y());
        if (p.norm() > opt.maxLineRange) continue;
        pts.push_back(p);
      }
    }
    out.lines.points = evenSubset(std::move(pts), opt.maxLinePoints);
  }

  // --- carpet edge: before white is known, where the green ends under the walls ---
  if (opt.detectCarpetEdge && known(colorKnown, green) && !known(colorKnown, white)) {
    const uint8_t G = static_cast<uint8_t>(green + 1);
    const Eigen::Vector3d c = cam.pose().t;
    std::vector<Eigen::Vector2d> pts;
    for (int u = opt.lineColumnStep / 2; u < labels.cols; u += std::max(1, opt.lineColumnStep)) {
      // From the top down: the first run of carpetEdgeMinRunPx green pixels. Green
      // seen again above a white line (still unknown) is not the end of the carpet,
      // and a stray green label in the backdrop is not a run. What stands on the
      // carpet (goals, beacons, clutter) also ends the green: localization models
      // those bases as well.
      const int n = std::max(1, opt.carpetEdgeMinRunPx);
      int run = 0, v0 = -1;
      for (int v = 0; v < labels.rows && v0 < 0; ++v) {
        run = labels.at<uint8_t>(v, u) == G ? run + 1 : 0;
        if (run == n) v0 = v - n + 1;
      }
      if (v0 <= 0) continue;  // no carpet in this column, or it reaches the image top
      const Eigen::Vector3d r = cam.ray(u + 0.5, v0);
      if (r.z() > -0.02) continue;  // at or above the horizon
      const double sc = -c.z() / r.z();
      const Eigen::Vector2d p(c.x() + sc * r.x(), c.y() + sc * r.y());
      if (p.norm() <= opt.maxLineRange) pts.push_back(p);
    }
    out.carpetEdge.points = evenSubset(std::move(pts), opt.maxCarpetEdgePoints);
  }
  return out;
}

}  // namespace cp
