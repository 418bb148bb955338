// Layering probe (tests/layering/CMakeLists.txt): a world-module source must not see the planner.
#include "chromaplan/plan/planner.hpp"

int layeringProbeViolation() {
  return 0;
}
