// A MapBundle is what a "MAP" file holds: the color model set and its color
// map. The table is authoritative: maps imported from .col/CMVision carry no
// Gaussian statistics (count 0), so the table is never silently rebuilt.
#pragma once

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"

namespace cp::color {

struct MapBundle {
  ColorModelSet set;
  ColorMap map;
};

// Builds the map from the set's Gaussians (the usual path after learning).
MapBundle bundleFromSet(const ColorModelSet& set);

// Every label in the table must name a color of the set (throws InputError naming `source`).
void checkTableLabels(const MapBundle& b, const std::string& source);

}  // namespace cp::color
