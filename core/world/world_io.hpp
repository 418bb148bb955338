// World JSON files (format documented in docs/world-format.md).
// Loading validates everything and either returns a complete World or throws
// InputError naming the file, the JSON path and what was expected.
#pragma once

#include <cstddef>
#include <string>

#include "chromaplan/world/world.hpp"

namespace cp {

// Ranges a world must lie in (docs/world-format.md, "Limits"): far beyond any real field,
// but small enough that nothing downstream (grids, maps, trigonometry) overflows or hangs.
struct WorldLimits {
  static constexpr double maxFieldSize = 100;      // m: field length and width
  static constexpr double maxBorder = 10;          // m: field border and wall height
  static constexpr double maxRegionSize = 250;     // m: region width and height (a carpet spans the field)
  static constexpr double maxCoordinate = 1000;    // m: |clutter pose|, |region offset|, |light position|
  static constexpr double maxAngleDeg = 1e6;       // deg: |any angle| (angles are kept as given, not reduced)
  static constexpr double maxTimeLimit = 1e5;      // s: per-color time limit
  static constexpr double maxLightLevel = 1000;    // ambient and the intensities
  static constexpr double maxGradient = 100;       // fractional change per metre
  static constexpr size_t maxObjects = 100000;     // objects in a world
  static constexpr size_t maxRegions = 200000;     // regions in all objects together
  static constexpr size_t maxLights = 256;         // lights per illumination preset
  static constexpr size_t maxIlluminations = 256;  // illumination presets
};

// Reads the file (regular files only, at most kMaxInputFileBytes; see util/read_file.hpp).
World loadWorld(const std::string& path);
World parseWorld(const std::string& jsonText, const std::string& sourceName);
std::string worldToJson(const World& w);
// Atomic save (temp file + rename).
void saveWorld(const World& w, const std::string& path);

}  // namespace cp
