// The source tree both GUI executables fall back on: the default world and the
// worlds a log names are looked up under it when not found from the working directory.
#pragma once

#include <string>

namespace cp::gui {

inline std::string sourceDir() {
#ifdef CHROMAPLAN_SOURCE_DIR
  return CHROMAPLAN_SOURCE_DIR;
#else
  return ".";
#endif
}

}  // namespace cp::gui
