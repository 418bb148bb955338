#include "chromaplan/color/map_plane.hpp"

#include <algorithm>
#include <stdexcept>

namespace cp::color {

cv::Mat mapPlane(const ColorMap& map, int across, int up, int normal, int value) {
  const auto valid = [](int c) { return c >= 0 && c <= 2; };
  if (!valid(across) || !valid(up) || !valid(normal) || across == up || up == normal || across == normal)
    throw std::invalid_argument("mapPlane: across, up and normal must be the channels 0, 1, 2 in some order");
  const int n = ColorMap::kSide;
  cv::Mat out(n, n, CV_8UC1);
  int cell[3];
  cell[normal] = std::clamp(value, 0, 255) >> 1;
  for (int row = 0; row < n; ++row) {
    cell[up] = n - 1 - row;
    uint8_t* d = out.ptr<uint8_t>(row);
    for (int col = 0; col < n; ++col) {
      cell[across] = col;
      d[col] = map.cell(cell[0], cell[1], cell[2]);
    }
  }
  return out;
}

std::optional<ChannelBox> labelledBounds(const ColorMap& map) {
  const int n = ColorMap::kSide;
  std::array<int, 3> lo{n, n, n}, hi{-1, -1, -1};
  const uint8_t* d = map.data();
  for (int iy = 0; iy < n; ++iy)
    for (int icb = 0; icb < n; ++icb) {
      const uint8_t* row = d + ColorMap::cellIndex(iy, icb, 0);
      for (int icr = 0; icr < n; ++icr) {
        if (!row[icr]) continue;
        const int c[3] = {iy, icb, icr};
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
      }
    }
  if (hi[0] < 0) return std::nullopt;
  ChannelBox b;
  for (int k = 0; k < 3; ++k) b.lo[k] = 2 * lo[k], b.hi[k] = 2 * hi[k] + 1;
  return b;
}

}  // namespace cp::color
