// The geometry behind the Color space panel (issue 11): the three 2D projections
// (Cb-Cr, Y-Cb, Y-Cr, as in SSL-Vision's LUT view) with the map's plane under them,
// the outline of a Gaussian's k-sigma ellipsoid projected onto a plane, and the part
// of the cube the data occupies (what the 3D view fits its camera to, with ticks
// every 32). No GL, VTK or ImGui. Channels: 0 = Y, 1 = Cb, 2 = Cr.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/color/map_plane.hpp"
#include "chromaplan/views/view_data.hpp"

namespace cp::views {

enum class Projection { CbCr, YCb, YCr };
constexpr int kProjectionCount = 3;

struct ProjectionAxes {
  int across, up, normal;  // channels along x, along y (up), and through the plane (the slice)
  const char* title;       // "Cb-Cr": across first
  const char* key;         // "cbcr": chromaplan-snapshot --view colorspace-KEY
};
const ProjectionAxes& projectionAxes(Projection p);
std::optional<Projection> projectionFromKey(const std::string& key);
const char* channelName(int channel);  // "Y", "Cb", "Cr"

// The covariance (Y, Cb, Cr) of a GaussianDisplay: its channels are independent.
Eigen::Matrix3d covarianceOf(const GaussianDisplay& g);

// The outline of the k-sigma ellipsoid {x : (x-m)' C^-1 (x-m) <= k^2} seen along the
// plane's normal: its shadow on the plane is the k-sigma ellipse of the marginal 2x2
// covariance of (across, up). `n` points in (across, up) channel values, closed by
// joining the last to the first. A singular covariance gives a segment or a point.
std::vector<Eigen::Vector2d> projectedEllipse(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, Projection p,
                                              double k, int n = 64);

// The (Y, Cb, Cr) shown at plane coordinates (across, up) on the plane through `slice`.
std::array<int, 3> planePoint(Projection p, int across, int up, int slice);

// The part of the cube to show: every learnt Gaussian's mean +- k sigma and the map's
// labelled cells, widened to multiples of 32 (so the box ends on ticks; 255 at the top)
// and at least 32 wide per channel. The whole cube if there is nothing.
color::ChannelBox dataBox(const std::vector<GaussianDisplay>& gaussians,
                          const std::optional<color::ChannelBox>& mapBounds, double k = 3);

// Tick values on [lo, hi]: the multiples of `step`, and hi itself if it is 255 (the top
// of the cube is not a multiple of 32).
std::vector<int> ticks(int lo, int hi, int step = 32);

// Camera distance from the centre of a sphere of `radius` at which a perspective camera
// with vertical view angle `viewAngleDeg` and width/height `aspect` sees all of it.
double distanceToFit(double radius, double viewAngleDeg, double aspect);

}  // namespace cp::views
