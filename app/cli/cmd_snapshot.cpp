// `chromaplan snapshot ...`: alias for the headless GUI renderer. It execs the
// chromaplan-snapshot binary built next to this one (<dir>/gui/chromaplan-snapshot,
// app/gui being a subdirectory of app in the build tree) with the same arguments.
// Links no GUI library: chromaplan-snapshot carries OSMesa, VTK and ImGui.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "cli/command.hpp"

namespace cp::cli {
namespace {

namespace fs = std::filesystem;

std::string snapshotBinary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  for (const fs::path& p :
       {self.parent_path() / "gui" / "chromaplan-snapshot", self.parent_path() / "chromaplan-snapshot"}) {
    if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

int run(const std::vector<std::string>& args) {
  const std::string bin = snapshotBinary();
  if (bin.empty()) {
    std::cerr << "chromaplan snapshot: chromaplan-snapshot is not built (looked for <dir of chromaplan>/gui/"
                 "chromaplan-snapshot).\n"
                 "Configure with -DCHROMAPLAN_BUILD_GUI=ON and build the chromaplan-snapshot target.\n";
    return kBadInput;
  }
  std::vector<std::string> owned{bin};
  owned.insert(owned.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : owned) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::cout.flush();
  ::execv(bin.c_str(), argv.data());
  std::cerr << "chromaplan snapshot: cannot run " << bin << ": " << std::strerror(errno) << "\n";
  return kRuntimeFailure;
}

}  // namespace

CHROMAPLAN_COMMAND("snapshot", "render a GUI view of a world or run to PNG (runs chromaplan-snapshot)", run);

}  // namespace cp::cli
