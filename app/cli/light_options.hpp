// The light options `learn`, `eval` and `simulate` share: --illumination-change
// T:NAME[:RAMP] (repeatable; replaces the world's schedule) and --watch SECONDS.
#pragma once

#include <optional>
#include <vector>

#include "chromaplan/world/world.hpp"
#include "common/args.hpp"

namespace cp::cli {

// The --illumination-change values in the order given, checked against every world
// in `worlds`; nullopt without the option (each world's own schedule applies).
// A malformed value or one a world cannot show throws UsageError naming the option
// and the value (exit 2).
std::optional<std::vector<IlluminationChange>> illuminationChanges(const Args& args,
                                                                   const std::vector<const World*>& worlds);
// --watch SECONDS (non-negative); nullopt without it.
std::optional<double> watchSeconds(const Args& args);

}  // namespace cp::cli
