// Layering probe (tests/layering/CMakeLists.txt): a world-module source may include world headers.
#include "chromaplan/world/world.hpp"

int layeringProbeAllowed() {
  return static_cast<int>(sizeof(cp::World));
}
