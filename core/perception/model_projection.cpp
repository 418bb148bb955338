#include "chromaplan/perception/model_projection.hpp"

#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>

namespace cp {

namespace {

constexpr double kNear = 0.02;

// Sutherland-Hodgman clip of a polygon (camera coordinates) against z >= near.
std::vector<Eigen::Vector3d> clipNear(const std::vector<Eigen::Vector3d>& in) {
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % in.size()];
    const bool ain = a.z() >= kNear, bin = b.z() >= kNear;
    if (ain) out.push_back(a);
    if (ain != bin) {
      const double t = (kNear - a.z()) / (b.z() - a.z());
      out.push_back(a + t * (b - a));
    }
  }
  return out;
}

bool isGround(const PlacedRegion& r) {
  return std::abs(r.normal.z()) > 0.7 && r.center.z() < 0.05;
}

}  // namespace

std::vector<cv::Point2f> projectRegionPolygon(const PlacedRegion& region, const Camera& camera) {
  auto corners = regionCorners(region, camera.pose().t);
  std::vector<Eigen::Vector3d> pc;
  pc.reserve(corners.size());
  for (const auto& c : corners) pc.push_back(camera.toCamera(c));
  pc = clipNear(pc);
  std::vector<cv::Point2f> out;
  out.reserve(pc.size());
  const auto& k = camera.intrinsics();
  for (const auto& p : pc)
    out.emplace_back(static_cast<float>(k.cx() + k.fx() * p.x() / p.z()),
                     static_cast<float>(k.cy() + k.fy() * p.y() / p.z()));
  return out;
}

ModelProjection projectModel(const World& world, const Camera& camera, bool includeClutter) {
  ModelProjection mp;
  mp.regions = world.placedRegions();
  const auto& k = camera.intrinsics();
  mp.regionIds = cv::Mat(k.height, k.width, CV_16UC1, cv::Scalar(0));

  std::vector<int> order(mp.regions.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> key(mp.regions.size());
  for (size_t i = 0; i < mp.regions.size(); ++i) {
    const PlacedRegion& r = mp.regions[i];
    // Ground layers are painted first, lowest layer first; upright regions after, far to near.
    key[i] = isGround(r) ? -1e6 + r.center.z() * 1e3 : -(r.center - camera.pose().t).norm();
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });

  constexpr int kShift = 4;  // sub-pixel precision for fillConvexPoly
  for (int i : order) {
    const PlacedRegion& r = mp.regions[i];
    if (!includeClutter && !world.objects[r.objectIndex].labelled()) continue;
    auto poly = projectRegionPolygon(r, camera);
    if (poly.size() < 3) continue;
    std::vector<cv::Point> pts;
    for (const auto& p : poly) {
      // Pixel (i,j) covers [i,i+1): OpenCV's fill samples at integer coordinates, so shift by half a pixel.
      const double x = std::clamp<double>(p.x - 0.5, -1e5, 1e5), y = std::clamp<double>(p.y - 0.5, -1e5, 1e5);
      pts.emplace_back(static_cast<int>(std::lround(x * (1 << kShift))),
                       static_cast<int>(std::lround(y * (1 << kShift))));
    }
    cv::fillConvexPoly(mp.regionIds, pts, cv::Scalar(i + 1), cv::LINE_8, kShift);
  }
  return mp;
}

cv::Mat ModelProjection::maskOfRegion(int regionIndex) const {
  return regionIds == (regionIndex + 1);
}

cv::Mat ModelProjection::maskOfColor(int colorIndex) const {
  cv::Mat m(regionIds.size(), CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < regionIds.rows; ++y) {
    const uint16_t* id = regionIds.ptr<uint16_t>(y);
    uint8_t* o = m.ptr<uint8_t>(y);
    for (int x = 0; x < regionIds.cols; ++x)
      if (id[x] && regions[id[x] - 1].colorIndex == colorIndex) o[x] = 255;
  }
  return m;
}

int ModelProjection::visibleArea(int regionIndex) const {
  return cv::countNonZero(maskOfRegion(regionIndex));
}

cv::Mat belowHorizonMask(const Camera& camera) {
  const auto& k = camera.intrinsics();
  cv::Mat m(k.height, k.width, CV_8UC1, cv::Scalar(0));
  // A pixel is below the horizon if its ray points downwards. Camera::ray() arithmetic with
  // the intrinsics taken once (fx() and fy() are a tan() each, per pixel they were a seventh
  // of a learning run's CPU once the planner sampled the background); the normalisation is
  // left out, as it does not change the sign.
  const double fx = k.fx(), fy = k.fy(), cx = k.cx(), cy = k.cy();
  const Eigen::Matrix3d& R = camera.pose().R;
  for (int y = 0; y < k.height; ++y) {
    uint8_t* row = m.ptr<uint8_t>(y);
    for (int x = 0; x < k.width; ++x) {
      const Eigen::Vector3d dc((x + 0.5 - cx) / fx, (y + 0.5 - cy) / fy, 1.0);
      if ((R * dc).z() < 0) row[x] = 255;
    }
  }
  return m;
}

}  // namespace cp
