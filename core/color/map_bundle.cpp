#include "chromaplan/color/map_bundle.hpp"

#include <string>

#include "chromaplan/color/table_pass.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp::color {

MapBundle bundleFromSet(const ColorModelSet& set, const MapCorrections& corrections) {
  MapBundle b;
  b.set = set;
  b.corrections = corrections;
  rebuildMap(b);
  return b;
}

void rebuildMap(MapBundle& b) {
  buildColorMap(b.set, b.map);
  applyCorrections(b.corrections, b.map);
}

std::string mapSummary(const MapBundle& b) {
  const size_t n = b.corrections.size();
  return std::to_string(b.set.size()) + " colors, " + std::to_string(n) + (n == 1 ? " correction" : " corrections") +
         " (" + std::to_string(correctedCellCount(b.corrections)) + " cells)";
}

void checkTableLabels(const MapBundle& b, const std::string& source) {
  const uint8_t* t = b.map.data();
  if (maxLabel(t, ColorMap::kCells) <= b.set.size()) return;
  LabelLut undefined{};
  for (size_t v = b.set.size() + 1; v < undefined.size(); ++v) undefined[v] = 1;
  const size_t i = firstFlagged(t, ColorMap::kCells, undefined);
  throw InputError(source + ": table cell " + std::to_string(i) + " has label " + std::to_string(t[i]) + " but only " +
                   std::to_string(b.set.size()) + " colors are defined");
}

}  // namespace cp::color
