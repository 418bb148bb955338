#include "chromaplan/world/illumination_schedule.hpp"

#include <cmath>
#include <sstream>

#include "chromaplan/util/errors.hpp"

namespace cp {

namespace {

std::string num(double d) {
  std::ostringstream ss;
  ss << d;
  return ss.str();
}

const Illumination* find(const World& w, const std::string& name) {
  for (const auto& il : w.illuminations)
    if (il.name == name) return &il;
  return nullptr;
}

// A whole-string finite number; nullopt otherwise.
std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  try {
    size_t used = 0;
    const double d = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(d)) return std::nullopt;
    return d;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::optional<ScheduleProblem> checkIlluminationSchedule(const World& world,
                                                         const std::vector<IlluminationChange>& schedule) {
  for (size_t i = 0; i < schedule.size(); ++i) {
    const IlluminationChange& c = schedule[i];
    if (!std::isfinite(c.t) || c.t < 0)
      return ScheduleProblem{i, "t", "expected a non-negative time in seconds, got " + num(c.t)};
    if (i > 0 && !(c.t > schedule[i - 1].t))
      return ScheduleProblem{i, "t",
                             "times out of order: " + num(c.t) + " s does not come after the previous change at " +
                                 num(schedule[i - 1].t) + " s"};
    if (!find(world, c.preset)) {
      std::string known;
      for (const auto& il : world.illuminations) known += (known.empty() ? "" : ", ") + il.name;
      return ScheduleProblem{i, "preset", "unknown preset '" + c.preset + "' (known: " + known + ")"};
    }
    if (!std::isfinite(c.ramp) || c.ramp < 0)
      return ScheduleProblem{i, "ramp", "expected a non-negative ramp in seconds, got " + num(c.ramp)};
    // (A next change out of order is reported as such, at its own index.)
    if (i + 1 < schedule.size() && schedule[i + 1].t > c.t && c.t + c.ramp > schedule[i + 1].t)
      return ScheduleProblem{
          i, "ramp",
          "the ramp runs to " + num(c.t + c.ramp) + " s, into the next change at " + num(schedule[i + 1].t) + " s"};
  }
  return std::nullopt;
}

LightBlend lightAt(const World& world, const Illumination& base, const std::vector<IlluminationChange>& schedule,
                   double t) {
  LightBlend b{&base, &base, 1.0};
  for (const IlluminationChange& c : schedule) {
    if (t < c.t) break;
    const Illumination* next = find(world, c.preset);
    if (!next) throw InputError("illumination schedule: unknown preset '" + c.preset + "'");
    const Illumination* prev = b.to;
    if (c.ramp > 0 && t < c.t + c.ramp)
      b = LightBlend{prev, next, (t - c.t) / c.ramp};
    else
      b = LightBlend{next, next, 1.0};
  }
  return b;
}

std::string describeLight(const LightBlend& b) {
  if (b.from == b.to || b.weight >= 1) return b.to->name;
  return b.from->name + " -> " + b.to->name + " " + std::to_string(static_cast<int>(std::lround(100 * b.weight))) + "%";
}

IlluminationChange parseIlluminationChange(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return InputError("'" + text + "': " + why + " (expected T:NAME or T:NAME:RAMP, seconds)");
  };
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ':')) parts.push_back(item);
  if (!text.empty() && text.back() == ':') parts.push_back("");
  if (parts.size() < 2 || parts.size() > 3) throw bad("wrong number of ':'-separated fields");
  IlluminationChange c;
  const auto t = number(parts[0]);
  if (!t) throw bad("time '" + parts[0] + "' is not a number");
  if (*t < 0) throw bad("time " + parts[0] + " is negative");
  c.t = *t;
  if (parts[1].empty()) throw bad("no preset name");
  c.preset = parts[1];
  if (parts.size() == 3) {
    const auto r = number(parts[2]);
    if (!r) throw bad("ramp '" + parts[2] + "' is not a number");
    if (*r < 0) throw bad("ramp " + parts[2] + " is negative");
    c.ramp = *r;
  }
  return c;
}

std::vector<IlluminationChange> parseIlluminationSchedule(const std::string& text) {
  std::vector<IlluminationChange> out;
  if (text.empty()) return out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parseIlluminationChange(item));
  if (text.back() == ',') out.push_back(parseIlluminationChange(""));
  return out;
}

std::string formatIlluminationChange(const IlluminationChange& c) {
  return num(c.t) + ":" + c.preset + (c.ramp > 0 ? ":" + num(c.ramp) : "");
}

std::string formatIlluminationSchedule(const std::vector<IlluminationChange>& schedule) {
  std::string s;
  for (const auto& c : schedule) s += (s.empty() ? "" : ",") + formatIlluminationChange(c);
  return s;
}

nlohmann::json scheduleToJson(const std::vector<IlluminationChange>& schedule) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& c : schedule) a.push_back({{"t", c.t}, {"preset", c.preset}, {"ramp", c.ramp}});
  return a;
}

std::vector<IlluminationChange> scheduleFromJson(const nlohmann::json& a) {
  std::vector<IlluminationChange> s;
  for (const auto& c : a)
    s.push_back({c.at("t").get<double>(), c.at("preset").get<std::string>(), c.value("ramp", 0.0)});
  return s;
}

double watchTimeFor(const std::vector<IlluminationChange>& schedule) {
  if (schedule.empty()) return 0;
  return schedule.back().t + schedule.back().ramp + kWatchAfterChange;
}

}  // namespace cp
