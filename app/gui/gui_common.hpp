// What both GUI executables (chromaplan-gui, chromaplan-snapshot) share besides the
// workbench: where the source tree is, what counts as a run log on the command line,
// and a render context of the size --size asked for.
#pragma once

#include <string>

#include "chromaplan/views/asset_paths.hpp"
#include "chromaplan/views/backend/render_context.hpp"
#include "common/args.hpp"

namespace cp::gui {

// The default world and the worlds a log names are looked up under the data directory
// (the install's share/chromaplan, or the source tree) when they are not found from the
// working directory.
inline std::string dataDir() {
  return views::dataDir();
}

// A positional argument ending in .cplog is replayed; anything else is a world.
inline bool isRunLog(const std::string& p) {
  return p.size() > 6 && p.compare(p.size() - 6, 6, ".cplog") == 0;
}

inline views::ContextOptions contextOfSize(const cli::Size2& size) {
  views::ContextOptions co;
  co.width = size.w;
  co.height = size.h;
  return co;
}

}  // namespace cp::gui
