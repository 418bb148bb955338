// Where the world model says known colors must be, at an estimated pose: each
// region's visible projection (nearer objects, clutter included, already cut
// away by the painter's order), kept only where it stays the visible surface
// when the pose moves by its uncertainty. Geometry gates the pixels; no pixel
// value is used here. The planner feeds these to online refinement and to the
// change-of-light monitor.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/robot/camera.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

struct KnownRegionOptions {
  double sigmas = 1.0;  // the pose is moved by this many standard deviations per axis
  int minErode = 2;     // pixels always eroded: head jitter, blur and edge mixing at a perfect estimate
  int minPixels = 40;   // a smaller region is not used
};

// The estimate and its spread: standard deviations along x, y (metres) and of the heading (radians).
struct PoseUncertainty {
  Pose2 pose;
  double sdX = 0, sdY = 0, sdTheta = 0;
};

struct KnownRegionSample {
  int regionIndex = -1;  // into World::placedRegions()
  int colorIndex = -1;
  cv::Mat mask;  // CV_8UC1, 255 where the region must be visible
  int pixels = 0;
};

// `known` is indexed by palette color.
std::vector<KnownRegionSample> knownRegionSamples(const World& world, const CameraIntrinsics& intrinsics,
                                                  const HeadGeometry& geometry, const HeadAngles& head,
                                                  const PoseUncertainty& estimate, const std::vector<bool>& known,
                                                  const KnownRegionOptions& opt = {});

// Pixels below the horizon that the world model shows as nothing modelled (the
// room beyond the walls, clutter: none of the labelled colors) at the estimate.
// The mask is eroded sideways by opt.minErode plus `sigmas` x the heading's spread
// (and the position's, seen from 1 m) in pixels, and by opt.minErode + 1 rows, so
// that a pixel near an object's or wall's edge is not counted when the pose is off
// by its spread. CV_8UC1, 255 where a pixel is background; empty if none is.
cv::Mat backgroundSamples(const World& world, const CameraIntrinsics& intrinsics, const HeadGeometry& geometry,
                          const HeadAngles& head, const PoseUncertainty& estimate, const KnownRegionOptions& opt = {});

}  // namespace cp
