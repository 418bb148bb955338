#include "chromaplan/color/map_corrections.hpp"

#include <algorithm>

#include "chromaplan/util/errors.hpp"

namespace cp::color {

MapCorrection correctionOfPixels(const std::vector<std::array<uint8_t, 3>>& ycbcr, Label label) {
  MapCorrection c;
  c.label = label;
  c.cells.reserve(ycbcr.size());
  for (const auto& p : ycbcr) c.cells.push_back(static_cast<uint32_t>(ColorMap::index(p[0], p[1], p[2])));
  normalize(c);
  return c;
}

void normalize(MapCorrection& c) {
  std::sort(c.cells.begin(), c.cells.end());
  c.cells.erase(std::unique(c.cells.begin(), c.cells.end()), c.cells.end());
}

void applyCorrections(const MapCorrections& corrections, ColorMap& map) {
  uint8_t* t = map.data();
  for (const MapCorrection& c : corrections)
    for (uint32_t i : c.cells) t[i] = c.label;
}

size_t correctedCellCount(const MapCorrections& corrections) {
  size_t n = 0;
  for (const MapCorrection& c : corrections) n += c.cells.size();
  return n;
}

void checkCorrections(const MapCorrections& corrections, size_t colorCount, const std::string& source) {
  for (size_t k = 0; k < corrections.size(); ++k) {
    const MapCorrection& c = corrections[k];
    const std::string where = source + ": correction " + std::to_string(k + 1);
    if (c.label > colorCount)
      throw InputError(where + ": label " + std::to_string(c.label) + " but only " + std::to_string(colorCount) +
                       " colors are defined");
    if (c.cells.empty()) throw InputError(where + ": no cells");
    for (size_t i = 0; i < c.cells.size(); ++i) {
      if (c.cells[i] >= ColorMap::kCells)
        throw InputError(where + ": cell " + std::to_string(c.cells[i]) + " is outside 0..2097151");
      if (i > 0 && c.cells[i] <= c.cells[i - 1])
        throw InputError(where + ": cells are not strictly increasing at cell " + std::to_string(i + 1));
    }
  }
}

}  // namespace cp::color
