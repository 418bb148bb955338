// Color-model options `learn` and `eval` share.
#pragma once

#include "common/args.hpp"

namespace cp::cli {

// --no-background-model turns the background model off (it is on by default);
// --background-model, the old opt-in, is still accepted. Both together throw
// UsageError (exit 2).
bool backgroundModelOption(const Args& args);

}  // namespace cp::cli
