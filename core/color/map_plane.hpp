// Planes and extents of the color map for the displays that show it (the GUI's
// color space projections, as SSL-Vision's LUT view shows its table slice by slice).
// Channels are numbered as everywhere in the map: 0 = Y, 1 = Cb, 2 = Cr.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>

#include "chromaplan/color/color_map.hpp"

namespace cp::color {

// The map's cells on the plane where channel `normal` has the value `value` (clamped to
// 0..255) as a ColorMap::kSide x kSide CV_8UC1 label image: column i holds the cells whose
// channel `across` is in {2i, 2i+1}, row 0 the cells whose channel `up` is highest (so it
// reads like a plot). across, up and normal must be 0, 1 and 2 in some order; throws
// std::invalid_argument otherwise.
cv::Mat mapPlane(const ColorMap& map, int across, int up, int normal, int value);

// Channel values (Y, Cb, Cr), both ends included.
struct ChannelBox {
  std::array<int, 3> lo{0, 0, 0}, hi{255, 255, 255};
  bool operator==(const ChannelBox& o) const { return lo == o.lo && hi == o.hi; }
};

// The smallest box holding every labelled cell (a cell spans {2i, 2i+1}); nullopt if no
// cell has a label.
std::optional<ChannelBox> labelledBounds(const ColorMap& map);

}  // namespace cp::color
