#include "cli/model_options.hpp"

namespace cp::cli {

bool backgroundModelOption(const Args& args) {
  if (args.has("background-model") && args.has("no-background-model"))
    throw UsageError("--background-model and --no-background-model contradict each other");
  return !args.has("no-background-model");
}

}  // namespace cp::cli
