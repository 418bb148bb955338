// Projection of the world model into the camera image: which model region each
// pixel is expected to show at an estimated camera pose. The planner uses it to
// predict the target region's size and shape (TargetRegionFound), Valid() uses
// it for the expected mask on later frames, and the GUI draws it as an overlay.
// This uses geometry only (positions, sizes, labels), never pixel values.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/robot/camera.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

struct ModelProjection {
  // CV_16UC1: 0 = nothing modelled (room, sky), else 1 + index into `regions`.
  cv::Mat regionIds;
  std::vector<PlacedRegion> regions;  // World::placedRegions() order

  // Pixels where `regionIndex` is the visible surface.
  cv::Mat maskOfRegion(int regionIndex) const;
  // Pixels showing any region of a palette color.
  cv::Mat maskOfColor(int colorIndex) const;
  // Visible pixel count of one region.
  int visibleArea(int regionIndex) const;
};

// Painter's algorithm over convex polygons, clipped to the near plane: ground
// layers first (carpet, then lines), then upright regions far to near. Exact
// for the scenes we model (no interpenetrating upright regions).
ModelProjection projectModel(const World& world, const Camera& camera, bool includeClutter = false);

// The full (unoccluded) projected polygon of one region, clipped to the near
// plane; empty if behind the camera.
std::vector<cv::Point2f> projectRegionPolygon(const PlacedRegion& region, const Camera& camera);

// Row of the horizon (ground plane at infinity) per column, for the "below the
// horizon" evaluation mask. Returns a CV_8UC1 mask of pixels below the horizon.
cv::Mat belowHorizonMask(const Camera& camera);

}  // namespace cp
