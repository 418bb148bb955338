#include "chromaplan/color/map_bundle.hpp"

#include <string>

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
  for (size_t i = 0; i < ColorMap::kCells; ++i)
    if (t[i] > b.set.size())
      throw InputError(source + ": table cell " + std::to_string(i) + " has label " + std::to_string(t[i]) +
                       " but only " + std::to_string(b.set.size()) + " colors are defined");
}

}  // namespace cp::color
