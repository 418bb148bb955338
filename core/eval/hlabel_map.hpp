// HLabel: the lookup-table reference map, standing in for the paper's
// hand-labelled map. A person labelling images ends up with a table, not a
// Gaussian fit; we build one from ground truth the same way:
//  1. every labelled pixel of the training frames (inside their ROI, boundaries
//     removed by a 3x3 erosion per label, as a careful labeller would) votes for
//     its label in its 64^3 cell (4 values per channel);
//  2. a cell's label is its majority vote (ties to the lower label); palette
//     colors outside the schedule vote as unknown (0), like the Gaussian map;
//  3. an empty cell takes the label of the nearest voted cell within 2 cells
//     (Euclidean in cell units; at equal distance the cell with more votes,
//     then the lower label); farther cells stay unknown;
//  4. each 128^3 ColorMap cell takes its 64^3 cell's label.
// The training frames must be other views than the scored ones (the eval
// renders them from other poses with other noise seeds).
#pragma once

#include <vector>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/eval/map_score.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

struct HLabelOptions {
  int fillRadius = 2;  // cells
};

void buildHLabelMap(const World& world, const std::vector<DriveFrame>& training, color::ColorMap& out,
                    const HLabelOptions& opt = {});

}  // namespace cp
