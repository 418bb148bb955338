// `chromaplan validate WORLD...`: load each world and print its constraint report.
#include <iostream>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/constraints.hpp"
#include "chromaplan/world/world_io.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

constexpr const char* kHelp = R"(usage: chromaplan validate WORLD... [--quiet]

Loads each world file, checks it completely, and reports the paper's heuristic
constraints: landmarks at least 600 mm apart, and same-dimension single-color
objects at least 90 degrees apart as seen from where either would be learnt.

Exit codes: 0 all worlds load and satisfy the constraints,
            1 a world loads but violates a constraint,
            2 a file is unreadable or invalid (the message names the file and field).
)";

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv, {}, {"quiet"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  if (args.positional().empty()) throw cp::cli::UsageError("expected at least one WORLD file");
  int worst = cp::cli::kOk;
  for (const auto& path : args.positional()) {
    cp::World w;
    try {
      w = cp::loadWorld(path);
    } catch (const cp::InputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      worst = cp::cli::kBadInput;
      continue;
    }
    auto violations = cp::checkConstraints(w);
    int landmarks = 0;
    for (const auto& o : w.objects) landmarks += o.landmark();
    if (!args.has("quiet") || !violations.empty()) {
      std::cout << path << ": world '" << w.name << "': " << w.objects.size() << " objects (" << landmarks
                << " landmarks), " << w.colors.size() << " colors, learning " << w.schedule.colors.size()
                << " colors\n";
      for (const auto& v : violations) std::cout << "  violation: " << v.message << "\n";
      std::cout << "  " << (violations.empty() ? "ok: all constraints satisfied" : "FAILED: constraints violated")
                << "\n";
    }
    if (!violations.empty() && worst == cp::cli::kOk) worst = cp::cli::kRuntimeFailure;
  }
  return worst;
}

}  // namespace

CHROMAPLAN_COMMAND("validate", "check world files and report the paper's constraints", run);
