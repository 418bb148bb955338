// Illumination schedules (World::illuminationSchedule, `--illumination-change`):
// checking one against a world's presets, the light at a given robot time, the
// text form T:NAME[:RAMP] and how long a run watches after the last change.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/world/world.hpp"

namespace cp {

// What is wrong with a schedule: the change (index) and field ("t", "preset", "ramp").
struct ScheduleProblem {
  size_t index = 0;
  std::string field;
  std::string message;
};
// Presets must be among `world.illuminations`; times non-negative, finite and strictly
// increasing; ramps non-negative and finite, each over before the next change begins.
std::optional<ScheduleProblem> checkIlluminationSchedule(const World& world,
                                                         const std::vector<IlluminationChange>& schedule);

// The light at robot time `t`: `from` blended into `to` with weight `weight` in [0, 1]
// (irradiance = (1 - weight) * E_from + weight * E_to). Before any change and after
// a ramp, from == to and weight == 1. `base` is the light before the first change.
struct LightBlend {
  const Illumination* from = nullptr;
  const Illumination* to = nullptr;
  double weight = 1;
  bool operator==(const LightBlend& o) const { return from == o.from && to == o.to && weight == o.weight; }
  bool operator!=(const LightBlend& o) const { return !(*this == o); }
};
// The schedule must have passed checkIlluminationSchedule for `world`.
LightBlend lightAt(const World& world, const Illumination& base, const std::vector<IlluminationChange>& schedule,
                   double t);
// "lab", or "lab -> dim 40%" within a ramp.
std::string describeLight(const LightBlend& b);

// "T:NAME" or "T:NAME:RAMP" (seconds). Throws InputError quoting `text` if malformed;
// whether NAME is a preset of a world is checkIlluminationSchedule's business.
IlluminationChange parseIlluminationChange(const std::string& text);
// Changes joined by "," (formatIlluminationSchedule's text); "" is the empty schedule.
std::vector<IlluminationChange> parseIlluminationSchedule(const std::string& text);
// The inverse: "60:dim" or "60:dim:5"; changes joined by ",".
std::string formatIlluminationChange(const IlluminationChange& c);
std::string formatIlluminationSchedule(const std::vector<IlluminationChange>& schedule);

// [{"t": 60, "preset": "dim", "ramp": 0}, ...], as in a world file; the reader throws
// nlohmann::json exceptions on a missing field (callers add the file and path).
nlohmann::json scheduleToJson(const std::vector<IlluminationChange>& schedule);
std::vector<IlluminationChange> scheduleFromJson(const nlohmann::json& a);

// Robot seconds a run keeps watching after every color had its turn so that it lasts at
// least kWatchAfterChange seconds past the end of the last change: the last change's end
// plus that margin (an upper bound, since learning may finish any time after 0); 0 for
// an empty schedule.
constexpr double kWatchAfterChange = 30;
double watchTimeFor(const std::vector<IlluminationChange>& schedule);

}  // namespace cp
