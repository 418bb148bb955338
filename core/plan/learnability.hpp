// Which model regions can be learnt given the colors known so far. A region is
// learnable if it can be recognised with no other unknown color: every other
// color of its object is known, and lines/borders (found as white on green)
// also need the ground's color. Thin flat regions other than the ground itself
// are never learning targets.
#pragma once

#include <vector>

#include "chromaplan/world/world.hpp"

namespace cp {

bool regionLearnable(const World& world, const std::vector<PlacedRegion>& regions, int regionIndex, int colorIndex,
                     const std::vector<bool>& known);

}  // namespace cp
