#include "chromaplan/perception/pose_refinement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/collision.hpp"

namespace cp {

cv::Mat staticEdges(const std::vector<cv::Mat>& ycbcrFrames) {
  cv::Mat sum;
  for (const cv::Mat& f : ycbcrFrames) {
    cv::Mat y;
    cv::extractChannel(f, y, 0);
    y.convertTo(y, CV_32F);
    if (sum.empty())
      sum = y;
    else
      sum += y;
  }
  cv::Mat mean8;
  sum.convertTo(mean8, CV_8U, 1.0 / static_cast<double>(std::max<size_t>(1, ycbcrFrames.size())));
  cv::GaussianBlur(mean8, mean8, cv::Size(3, 3), 0.8);
  cv::Mat edges;
  cv::Canny(mean8, edges, 20, 50);
  return edges;
}

namespace {

// The part of segment a-b inside [0,w] x [0,h]; false if none.
bool clipSegment(cv::Point2d& a, cv::Point2d& b, double w, double h) {
  Eigen::Vector2d ea(a.x - w / 2, a.y - h / 2), eb(b.x - w / 2, b.y - h / 2);
  if (!clipSegmentToBox(ea, eb, w / 2, h / 2)) return false;
  a = {ea.x() + w / 2, ea.y() + h / 2};
  b = {eb.x() + w / 2, eb.y() + h / 2};
  return true;
}

// Bilinear sample of a CV_32F image at continuous image coordinates (pixel i covers [i, i+1)).
double bilinear(const cv::Mat& m, double x, double y) {
  x -= 0.5, y -= 0.5;
  const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, m.cols - 2);
  const int y0 = std::clamp(static_cast<int>(std::floor(y)), 0, m.rows - 2);
  const double fx = std::clamp(x - x0, 0.0, 1.0), fy = std::clamp(y - y0, 0.0, 1.0);
  const float* r0 = m.ptr<float>(y0);
  const float* r1 = m.ptr<float>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

}  // namespace

double edgeResidual(const World& world, const CameraIntrinsics& k, const StaticCameraPose& pose,
                    const cv::Mat& edgeDistance, const PoseRefinementOptions& opt, int* modelEdgePixels) {
  const Camera camera(k, pose.cameraPose());
  const ModelProjection mp = projectModel(world, camera);
  const cv::Mat& ids = mp.regionIds;
  auto idAt = [&ids](const cv::Point2d& p) -> int {
    const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
    return x < 0 || y < 0 || x >= ids.cols || y >= ids.rows ? -1 : ids.at<uint16_t>(y, x);
  };
  // Each region's projected outline, sampled every pixel at sub-pixel
  // positions (so that the residual changes smoothly with the pose), where it
  // is visible: the region on one side, something else on the other.
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < mp.regions.size(); ++i) {
    const std::vector<cv::Point2f> poly = projectRegionPolygon(mp.regions[i], camera);
    if (poly.size() < 3) continue;
    const int id = static_cast<int>(i) + 1;
    for (size_t e = 0; e < poly.size(); ++e) {
      cv::Point2d a = poly[e], b = poly[(e + 1) % poly.size()];
      if (!clipSegment(a, b, k.width, k.height)) continue;
      const cv::Point2d d = b - a;
      const double len = std::hypot(d.x, d.y);
      if (len < 1e-9) continue;
      const cv::Point2d normal(-d.y / len * 1.5, d.x / len * 1.5);
      const int steps = static_cast<int>(std::ceil(len));
      for (int s = 0; s < steps; ++s) {
        const cv::Point2d p = a + d * ((s + 0.5) / steps);
        const int left = idAt(p + normal), right = idAt(p - normal);
        if (left < 0 || right < 0 || (left == id) == (right == id)) continue;
        sum += std::min(bilinear(edgeDistance, p.x, p.y), opt.truncate);
        ++n;
      }
    }
  }
  if (modelEdgePixels) *modelEdgePixels = n;
  return n ? sum / n : std::numeric_limits<double>::infinity();
}

namespace {
// x, y, z, yaw, pitch, roll: the six numbers the search moves.
std::array<double, 6> toArray(const StaticCameraPose& p) {
  return {p.position.x(), p.position.y(), p.position.z(), p.yaw, p.pitch, p.roll};
}
StaticCameraPose fromArray(const std::array<double, 6>& a) {
  StaticCameraPose p;
  p.position = {a[0], a[1], a[2]};
  p.yaw = a[3], p.pitch = a[4], p.roll = a[5];
  return p;
}
}  // namespace

namespace {

// One local search from `from` (the box stays around `given`).
PoseRefinement searchFrom(const World& world, const CameraIntrinsics& k, const StaticCameraPose& given,
                          const StaticCameraPose& from, const cv::Mat& dist, const PoseRefinementOptions& opt) {
  PoseRefinement r;
  r.pose = given;

  auto cost = [&](const StaticCameraPose& p, int* px) {
    ++r.evaluations;
    return edgeResidual(world, k, p, dist, opt, px);
  };
  std::array<double, 6> step = {0.08, 0.08, 0.08, 3 * kDegToRad, 3 * kDegToRad, 3 * kDegToRad};
  const std::array<double, 6> minStep = {0.005, 0.005, 0.005, 0.2 * kDegToRad, 0.2 * kDegToRad, 0.2 * kDegToRad};
  const std::array<double, 6> start = toArray(given);
  StaticCameraPose best = from;
  int edgesAtBest = 0;
  double bestCost = cost(best, &edgesAtBest);
  r.initialResidual = bestCost;
  for (int round = 0; round < 200; ++round) {
    bool improved = false;
    for (int i = 0; i < 6; ++i)
      for (int sign : {1, -1}) {
        std::array<double, 6> a = toArray(best);
        a[i] += sign * step[i];
        if (std::abs(a[i] - start[i]) > (i < 3 ? opt.maxShift : opt.maxAngle)) continue;
        const StaticCameraPose c = fromArray(a);
        int px = 0;
        const double v = cost(c, &px);
        if (px >= opt.minModelEdgePixels && v < bestCost - 1e-9) {
          best = c, bestCost = v, edgesAtBest = px;
          improved = true;
        }
      }
    if (improved) continue;
    bool finer = false;
    for (int i = 0; i < 6; ++i)
      if (step[i] > minStep[i]) step[i] /= 2, finer = true;
    if (!finer) break;
  }
  // Coordinate steps cannot follow the valleys where a shift and a turn
  // compensate each other (x with yaw, z with pitch); a Nelder-Mead simplex,
  // in units of 5 cm and 2 degrees, started where the steps ended, can.
  {
    const std::array<double, 6> unit = {0.05, 0.05, 0.05, 2 * kDegToRad, 2 * kDegToRad, 2 * kDegToRad};
    auto inBox = [&](const std::array<double, 6>& a) {
      for (int i = 0; i < 6; ++i)
        if (std::abs(a[i] - start[i]) > (i < 3 ? opt.maxShift : opt.maxAngle)) return false;
      return true;
    };
    auto f = [&](const std::array<double, 6>& a, int* px) {
      if (!inBox(a)) return std::numeric_limits<double>::infinity();
      int e = 0;
      const double v = cost(fromArray(a), &e);
      if (px) *px = e;
      return e >= opt.minModelEdgePixels ? v : std::numeric_limits<double>::infinity();
    };
    std::vector<std::array<double, 6>> simplex(7, toArray(best));
    std::vector<double> val(7);
    for (int i = 0; i < 6; ++i) simplex[i + 1][i] += 0.5 * unit[i];
    for (int i = 0; i < 7; ++i) val[i] = f(simplex[i], nullptr);
    for (int iter = 0; iter < 400; ++iter) {
      std::vector<int> idx = {0, 1, 2, 3, 4, 5, 6};
      std::sort(idx.begin(), idx.end(), [&](int a, int b) { return val[a] < val[b]; });
      const int lo = idx[0], hi = idx[6], second = idx[5];
      if (val[hi] - val[lo] < 1e-4) break;
      std::array<double, 6> centroid{};
      for (int j : idx)
        if (j != hi)
          for (int i = 0; i < 6; ++i) centroid[i] += simplex[j][i] / 6;
      auto along = [&](double t) {
        std::array<double, 6> a;
        for (int i = 0; i < 6; ++i) a[i] = centroid[i] + t * (simplex[hi][i] - centroid[i]);
        return a;
      };
      const auto refl = along(-1);
      const double fr = f(refl, nullptr);
      if (fr < val[lo]) {
        const auto exp = along(-2);
        const double fe = f(exp, nullptr);
        if (fe < fr)
          simplex[hi] = exp, val[hi] = fe;
        else
          simplex[hi] = refl, val[hi] = fr;
      } else if (fr < val[second]) {
        simplex[hi] = refl, val[hi] = fr;
      } else {
        const auto con = along(0.5);
        const double fc = f(con, nullptr);
        if (fc < val[hi]) {
          simplex[hi] = con, val[hi] = fc;
        } else {
          for (int j = 0; j < 7; ++j)
            if (j != lo) {
              for (int i = 0; i < 6; ++i) simplex[j][i] = simplex[lo][i] + 0.5 * (simplex[j][i] - simplex[lo][i]);
              val[j] = f(simplex[j], nullptr);
            }
        }
      }
    }
    const int lo = static_cast<int>(std::min_element(val.begin(), val.end()) - val.begin());
    int px = 0;
    if (val[lo] < bestCost && f(simplex[lo], &px) == val[lo]) {
      best = fromArray(simplex[lo]), bestCost = val[lo], edgesAtBest = px;
    }
  }
  r.residual = bestCost;
  r.modelEdgePixels = edgesAtBest;
  if (edgesAtBest < opt.minModelEdgePixels) {
    r.reason = "the world model is hardly in view at this pose (" + std::to_string(edgesAtBest) +
               " projected edge pixels, at least " + std::to_string(opt.minModelEdgePixels) + " needed)";
  } else if (!(bestCost <= opt.acceptResidual)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "the world model's edges do not match the image near this pose (best mean distance %.1f px, at "
                  "most %.1f px expected)",
                  bestCost, opt.acceptResidual);
    r.reason = buf;
  } else {
    r.matched = true;
    r.pose = best;
  }
  return r;
}

}  // namespace

PoseRefinement refineStaticPose(const World& world, const CameraIntrinsics& k, const StaticCameraPose& given,
                                const std::vector<cv::Mat>& ycbcrFrames, const PoseRefinementOptions& opt) {
  cv::Mat edges = staticEdges(ycbcrFrames), notEdges, dist;
  cv::bitwise_not(edges, notEdges);
  cv::distanceTransform(notEdges, dist, cv::DIST_L2, 3);
  PoseRefinement r = searchFrom(world, k, given, given, dist, opt);
  // A search that ends in a local minimum is started again from the given
  // pose turned by +-4 degrees in yaw and in pitch (a fixed set: deterministic).
  int evaluations = r.evaluations;
  for (const auto& [dyaw, dpitch] : {std::pair{4, 0}, {-4, 0}, {0, 4}, {0, -4}}) {
    if (r.matched) break;
    StaticCameraPose from = given;
    from.yaw += dyaw * kDegToRad, from.pitch += dpitch * kDegToRad;
    PoseRefinement again = searchFrom(world, k, given, from, dist, opt);
    evaluations += again.evaluations;
    if (again.residual < r.residual) r = again;
  }
  r.evaluations = evaluations;
  r.initialResidual = edgeResidual(world, k, given, dist, opt);
  return r;
}

}  // namespace cp
