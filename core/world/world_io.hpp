// World JSON files (format documented in docs/world-format.md).
// Loading validates everything and either returns a complete World or throws
// InputError naming the file, the JSON path and what was expected.
#pragma once

#include <string>

#include "chromaplan/world/world.hpp"

namespace cp {

World loadWorld(const std::string& path);
World parseWorld(const std::string& jsonText, const std::string& sourceName);
std::string worldToJson(const World& w);
// Atomic save (temp file + rename).
void saveWorld(const World& w, const std::string& path);

}  // namespace cp
