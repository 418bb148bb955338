// Color statistics as JSON (names, display colors, flags, count, mean and
// variance per channel, model parameters). Schema in docs/color-maps.md.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "chromaplan/color/map_bundle.hpp"

namespace cp::color {

// Colors never learnt (count 0) are written only with includeUnlearnt, with
// "learnt": false and "valid": false. Labels are numbered 1..N as written.
nlohmann::json statsToJson(const ColorModelSet& set, bool includeUnlearnt = true);
// Throws InputError naming `source` and the JSON path of a bad field: version
// other than 1, labels not 1..N each once, counts outside 0..2^63-1, means
// outside 0..255, variances outside 0..127.5^2, bad names.
ColorModelSet statsFromJson(const nlohmann::json& j, const std::string& source);

// The statistics plus the map corrections (version 2 when there are any, else
// the version 1 file statsToJson writes). Colors a correction names are
// written even if never learnt; correction labels follow the written labels.
nlohmann::json mapToJson(const MapBundle& b, bool includeUnlearnt = true);
// statsFromJson plus the corrections; the map is rebuilt from the Gaussians and
// then corrected. A bad correction throws InputError naming its JSON path.
MapBundle mapFromJson(const nlohmann::json& j, const std::string& source);

}  // namespace cp::color
