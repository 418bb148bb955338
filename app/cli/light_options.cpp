#include "cli/light_options.hpp"

#include <cmath>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/illumination_schedule.hpp"

namespace cp::cli {

std::optional<std::vector<IlluminationChange>> illuminationChanges(const Args& args,
                                                                   const std::vector<const World*>& worlds) {
  const std::vector<std::string> texts = args.getAll("illumination-change");
  if (texts.empty()) return std::nullopt;
  std::vector<IlluminationChange> schedule;
  for (const std::string& t : texts) {
    try {
      schedule.push_back(parseIlluminationChange(t));
    } catch (const InputError& e) {
      throw UsageError(std::string("--illumination-change ") + e.what());
    }
  }
  for (const World* w : worlds)
    if (const auto bad = checkIlluminationSchedule(*w, schedule))
      throw UsageError("--illumination-change '" + texts[bad->index] + "': " + bad->message + " (world '" + w->name +
                       "')");
  return schedule;
}

std::optional<double> watchSeconds(const Args& args) {
  const auto text = args.get("watch");
  if (!text) return std::nullopt;
  const auto v = parseDouble(*text);
  if (!v || *v < 0) throw UsageError("--watch '" + *text + "': expected a non-negative number of seconds");
  return *v;
}

}  // namespace cp::cli
