#include "chromaplan/perception/known_regions.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "chromaplan/perception/model_projection.hpp"

namespace cp {

std::vector<KnownRegionSample> knownRegionSamples(const World& world, const CameraIntrinsics& intrinsics,
                                                  const HeadGeometry& geometry, const HeadAngles& head,
                                                  const PoseUncertainty& estimate, const std::vector<bool>& known,
                                                  const KnownRegionOptions& opt) {
  std::vector<KnownRegionSample> out;
  auto project = [&](const Pose2& p) {
    return projectModel(world, Camera(intrinsics, CameraPose::fromRobot(p, head, geometry)), /*includeClutter=*/true);
  };
  const ModelProjection mp = project(estimate.pose);
  // Which regions are candidates at all: a known color, a labelled object, in view.
  std::vector<int> candidates;
  for (size_t i = 0; i < mp.regions.size(); ++i) {
    const PlacedRegion& r = mp.regions[i];
    if (r.colorIndex < 0 || r.colorIndex >= static_cast<int>(known.size()) || !known[r.colorIndex]) continue;
    if (!world.objects[r.objectIndex].labelled()) continue;
    if (mp.visibleArea(static_cast<int>(i)) >= opt.minPixels) candidates.push_back(static_cast<int>(i));
  }
  if (candidates.empty()) return out;
  // A pixel counts only if it shows the same region from every pose within the
  // spread: that covers near ground moving more than far walls, and occlusion
  // edges, which a fixed erosion would not.
  std::vector<ModelProjection> moved;
  const double k = opt.sigmas;
  const Pose2& e = estimate.pose;
  for (const Pose2& d :
       {Pose2{k * estimate.sdX, 0, 0}, Pose2{-k * estimate.sdX, 0, 0}, Pose2{0, k * estimate.sdY, 0},
        Pose2{0, -k * estimate.sdY, 0}, Pose2{0, 0, k * estimate.sdTheta}, Pose2{0, 0, -k * estimate.sdTheta}})
    if (d.x != 0 || d.y != 0 || d.theta != 0) moved.push_back(project(Pose2{e.x + d.x, e.y + d.y, e.theta + d.theta}));
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * opt.minErode + 1, 2 * opt.minErode + 1));
  for (int ri : candidates) {
    KnownRegionSample s;
    s.regionIndex = ri;
    s.colorIndex = mp.regions[ri].colorIndex;
    cv::Mat m = mp.maskOfRegion(ri);
    for (const ModelProjection& o : moved) m &= o.maskOfRegion(ri);
    if (opt.minErode > 0) cv::erode(m, m, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    s.pixels = cv::countNonZero(m);
    s.mask = m;
    if (s.pixels >= opt.minPixels) out.push_back(std::move(s));
  }
  return out;
}

cv::Mat backgroundSamples(const World& world, const CameraIntrinsics& intrinsics, const HeadGeometry& geometry,
                          const HeadAngles& head, const PoseUncertainty& estimate, const KnownRegionOptions& opt) {
  const Camera camera(intrinsics, CameraPose::fromRobot(estimate.pose, head, geometry));
  // Clutter is left out of the projection: its pixels carry no label, so they are background too.
  const ModelProjection mp = projectModel(world, camera, /*includeClutter=*/false);
  cv::Mat m = (mp.regionIds == 0) & belowHorizonMask(camera);
  // One projection and an erosion instead of knownRegionSamples' seven projections: this runs
  // on every sampled frame. Below the horizon the background is mostly a thin strip over the
  // walls, so the erosion is directional: the heading's spread (and the position's, seen from
  // 1 m) moves the upright edges of goals, beacons and clutter sideways, while rows move only
  // by the head's jitter, which minErode + 1 covers.
  const double sdPos = std::hypot(estimate.sdX, estimate.sdY);
  const int mx = opt.minErode + static_cast<int>(std::ceil(opt.sigmas * (estimate.sdTheta + sdPos) * intrinsics.fx()));
  const int my = opt.minErode + 1;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * mx + 1, 2 * my + 1));
  cv::erode(m, m, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  if (cv::countNonZero(m) < opt.minPixels) return {};
  return m;
}

}  // namespace cp
