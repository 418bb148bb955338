// libFuzzer target: CMVision colors.txt (cp::color::decodeCmvision).
// The export round trip is not checked here: boxForColor scans all 2^21 cells per
// color, too slow per input.
#include <string>

#include "chromaplan/color/cmvision_io.hpp"
#include "chromaplan/util/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    cp::color::decodeCmvision(std::string(reinterpret_cast<const char*>(data), size), "fuzz.txt");
  } catch (const cp::InputError&) {
  }
  return 0;
}
