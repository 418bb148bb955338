#include "chromaplan/color/map_bundle.hpp"

#include <string>

#include "chromaplan/color/table_pass.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp::color {

MapBundle bundleFromSet(const ColorModelSet& set) {
  MapBundle b;
  b.set = set;
  buildColorMap(b.set, b.map);
  return b;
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
