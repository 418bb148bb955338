// Color statistics as JSON (names, display colors, flags, count, mean and
// variance per channel, model parameters). Schema in docs/color-maps.md.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "chromaplan/color/color_model.hpp"

namespace cp::color {

nlohmann::json statsToJson(const ColorModelSet& set);
// Throws InputError naming `source` and the JSON path of a bad field.
ColorModelSet statsFromJson(const nlohmann::json& j, const std::string& source);

}  // namespace cp::color
