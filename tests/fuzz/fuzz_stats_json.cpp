// libFuzzer target: the JSON color statistics (cp::color::statsFromJson), parsed the
// way `chromaplan import --format json` does.
// Oracle: an accepted set is written back (statsToJson + dump, as `export --format json`
// does) and that text is accepted again. bundleFromSet (the map built from the
// Gaussians) is left out: it classifies all 2^21 cells, too slow per input.
#include <nlohmann/json.hpp>
#include <string>

#include "chromaplan/color/stats_json.hpp"
#include "chromaplan/util/errors.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace cp::color;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(reinterpret_cast<const char*>(data), reinterpret_cast<const char*>(data) + size);
  } catch (const nlohmann::json::exception&) {
    return 0;  // the CLI reports this as InputError before the stats parser runs
  }
  ColorModelSet set;
  try {
    set = statsFromJson(j, "fuzz.json");
  } catch (const cp::InputError&) {
    return 0;
  }
  const std::string text = statsToJson(set).dump(2);
  try {
    statsFromJson(nlohmann::json::parse(text), "re-encoded");
  } catch (const cp::InputError& e) {
    cp::fuzz::oracleFailed("accepted stats JSON does not survive statsToJson -> statsFromJson", e);
  }
  return 0;
}
