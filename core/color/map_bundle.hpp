// A MapBundle is what a "MAP" file holds: the color model set, its color map
// and the hand corrections on it. The table is authoritative and already has
// the corrections applied: maps imported from .col/CMVision carry no Gaussian
// statistics (count 0), so the table is never silently rebuilt.
#pragma once

#include <string>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"
#include "chromaplan/color/map_corrections.hpp"

namespace cp::color {

struct MapBundle {
  ColorModelSet set;
  ColorMap map;                // corrections included
  MapCorrections corrections;  // in the order they were made
};

// Builds the map from the set's Gaussians (the usual path after learning),
// then applies the corrections.
MapBundle bundleFromSet(const ColorModelSet& set, const MapCorrections& corrections = {});
// Rebuilds b.map from b.set's Gaussians and re-applies b.corrections.
void rebuildMap(MapBundle& b);

// "5 colors, 2 corrections (340 cells)": the line the CLI prints for a map.
std::string mapSummary(const MapBundle& b);

// Every label in the table must name a color of the set (throws InputError naming `source`).
void checkTableLabels(const MapBundle& b, const std::string& source);

}  // namespace cp::color
