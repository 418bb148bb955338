// Files a learning run writes: the color map in every export format, the color
// statistics, the plan, the trajectory and a Markdown report. Every file is
// written atomically.
#pragma once

#include <string>
#include <vector>

#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/run/learning_run.hpp"

namespace cp {

// colormap.cpmap, colormap.col, colors.txt (CMVision), colormap_atlas.png, colors.json.
// Returns the paths written. The .col export writes colors with no UT Austin
// Villa number as UNDEFINED (0), and says so in the returned notes.
std::vector<std::string> writeColorMapExports(const std::string& dir, const color::MapBundle& bundle,
                                              std::vector<std::string>* notes = nullptr);

void writeTrajectoryCsv(const std::string& path, const std::vector<TrajectoryPoint>& t);
void writePlanJson(const std::string& path, const std::vector<PlanEvent>& plan);
std::string learnReport(const World& world, const LearnRunResult& r, const std::string& illumination, uint64_t seed);
// One line per color: time to learn, frames used, pixels accepted, validity.
std::string colorTable(const std::vector<ColorProgress>& colors);

}  // namespace cp
