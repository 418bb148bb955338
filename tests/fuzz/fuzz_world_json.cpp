// libFuzzer target: world JSON files (cp::parseWorld).
// Oracle: an accepted world is written back (worldToJson) and that text parses again.
#include <string>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/world_io.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cp::World w;
  try {
    w = cp::parseWorld(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const cp::InputError&) {
    return 0;
  }
  const std::string text = cp::worldToJson(w);
  try {
    cp::parseWorld(text, "re-encoded");
  } catch (const cp::InputError& e) {
    cp::fuzz::oracleFailed("accepted world does not survive worldToJson -> parseWorld", e);
  }
  return 0;
}
