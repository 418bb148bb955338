#include "chromaplan/run/learning_run.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "chromaplan/stream/log_source.hpp"
#include "chromaplan/stream/run_log.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp {

namespace {

void record(LearnRunResult& res, const Frame& f, const Planner& p, std::string& lastPhase, std::string& lastEvent) {
  const PlannerState& s = p.state();
  TrajectoryPoint tp;
  tp.t = f.timestamp;
  if (f.truePose) tp.truth = *f.truePose;
  tp.estimate = p.localization().estimate();
  tp.odometry = f.odometryPose;
  tp.phase = toString(s.phase);
  tp.color = s.colorIndex >= 0 ? p.world().colors[s.colorIndex].name : "";
  // Keep the trajectory at 10 Hz: enough for plots, small files.
  if (f.index % 3 == 0) res.trajectory.push_back(tp);
  if (tp.phase != lastPhase || s.lastEvent != lastEvent) {
    PlanEvent e;
    e.t = f.timestamp;
    e.phase = tp.phase;
    e.color = tp.color;
    if (s.targetRegion >= 0) {
      const auto regions = p.world().placedRegions();
      e.target = p.world().objects[regions[s.targetRegion].objectIndex].id;
      e.targetPose = s.targetPose;
    }
    e.event = s.lastEvent;
    res.plan.push_back(e);
    lastPhase = tp.phase;
    lastEvent = s.lastEvent;
  }
}

// {"event":"blocked","t":..,"truth":[x,y,theta]}: where the body met something solid.
// (nlohmann::json orders keys, so every such record starts with kBlockedPrefix.)
constexpr const char* kBlockedPrefix = "{\"event\":\"blocked\"";
std::string blockedEventJson(const Frame& f) {
  nlohmann::json j = {{"event", "blocked"}, {"t", f.timestamp}};
  if (f.truePose) j["truth"] = {f.truePose->x, f.truePose->y, f.truePose->theta};
  return j.dump();
}

// What a live run and a replay do after each planner step; true when the run ends there.
bool endOfStep(LearnRunResult& res, const Frame& f, const Planner& planner,
               const std::function<void(const Frame&, const Planner&)>& onFrame, const std::atomic<bool>* interrupt) {
  if (onFrame) onFrame(f, planner);
  res.robotTime = f.timestamp;
  if (f.truePose) res.finalTruth = *f.truePose;
  if (planner.done()) return true;
  if (interrupt && interrupt->load()) {
    res.interrupted = true;
    return true;
  }
  return false;
}

// Last use of the planner: takes its map.
void finish(LearnRunResult& res, Planner& p) {
  res.colors = p.progress();
  for (auto& c : res.colors)
    if (!c.learnt && c.failure.empty())
      c.failure = c.attempts == 0 ? "the run ended before this color's turn (robot-time budget or interruption)"
                                  : "the run ended during this color's turn (robot-time budget or interruption)";
  res.relearns = p.relearns();
  res.refinements = p.refineLog();
  res.models = p.models();
  res.map = p.takeMap();
  res.recoveries = p.state().recoveries;
  res.relocalizations = p.state().relocalizations;
  res.finalEstimate = p.localization().estimate();
  res.unknownStart = p.options().unknownStart;
  res.bootstrap = p.bootstrap();
  res.success = !res.colors.empty();
  for (const auto& c : res.colors) res.success = res.success && c.learnt && c.valid;
}

}  // namespace

LearnRunResult runLearning(const World& world, const LearnRunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  LearnRunResult res;
  PlannerOptions po = opt.planner;
  po.robot = opt.sim.robot;
  Planner planner(world, po, opt.sim.seed);
  SimSource src(world, opt.sim);

  std::unique_ptr<RunLogWriter> log;
  if (!opt.logPath.empty()) {
    RunLogMetadata meta;
    meta.source = src.describe();
    meta.world = world.name;
    meta.intrinsics = src.intrinsics();
    meta.extra["seed"] = std::to_string(opt.sim.seed);
    meta.extra["illumination"] = src.illuminationName();
    // T:NAME[:RAMP],...: a replay knows the light its frames were rendered under.
    if (!src.illuminationSchedule().empty())
      meta.extra["illumination_schedule"] = formatIlluminationSchedule(src.illuminationSchedule());
    meta.extra["recovery"] = po.recovery ? "on" : "off";
    if (po.unknownStart) meta.extra["unknown_start"] = "on";  // absent in known-start logs (unchanged)
    // Absent at the default, so logs without --chroma-floor are unchanged.
    if (po.varianceFloor != PlannerOptions{}.varianceFloor) {
      std::ostringstream v;
      v << std::setprecision(17) << po.varianceFloor;
      meta.extra["variance_floor"] = v.str();
    }
    meta.extra["background_model"] = po.backgroundModel ? "on" : "off";
    meta.extra["kind"] = "learning-run";
    log = std::make_unique<RunLogWriter>(opt.logPath, meta);
  }

  std::string lastPhase, lastEvent;
  Frame f;
  const double dt = 1.0 / opt.sim.robot.camera.fps;
  bool wasBlocked = false;
  while (true) {
    src.setRenderImage(planner.wantsImage() || res.frames == 0);
    if (!src.next(f)) break;
    ++res.frames;
    res.images += !f.image.empty();
    WalkCommand cmd = planner.step(f);
    src.command(cmd);
    // A new contact with the solid world: the robot pushes while its odometry runs on.
    const bool blocked = src.robot().blocked();
    const bool newContact = blocked && !wasBlocked;
    wasBlocked = blocked;
    if (log) {
      log->writeFrame(f);
      // Before the planner's state, so the state stays the last record after each frame.
      if (newContact) log->writeEvent(blockedEventJson(f));
      log->writeEvent(planner.stateJson(f.timestamp));
    }
    record(res, f, planner, lastPhase, lastEvent);
    if (newContact) {
      PlanEvent e;
      e.t = f.timestamp;
      e.phase = lastPhase;
      e.event = "blocked";
      if (f.truePose) e.targetPose = *f.truePose;
      res.plan.push_back(e);
    }
    // The planner hears of the contact before the next frame; replay does the same from the log.
    if (newContact) planner.noteBlocked();
    if (endOfStep(res, f, planner, opt.onFrame, opt.interrupt)) break;
    if (f.timestamp + dt > opt.maxRobotTime) break;
    if (opt.kidnap)
      if (const auto to = opt.kidnap(f)) src.kidnap(*to);
  }
  res.slipEvents = src.robot().slipEvents();
  res.blockedEvents = src.robot().blockedEvents();
  res.blockedSeconds = src.robot().blockedSteps() * dt;
  for (const IlluminationChange& c : src.illuminationSchedule())
    if (c.t <= res.robotTime) res.lightChanges.push_back(c.t);
  finish(res, planner);
  if (log) log->close();
  res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

LoggedRunSettings loggedRunSettings(const RunLogMetadata& meta, const std::string& source) {
  LoggedRunSettings out;
  const auto& extra = meta.extra;
  // runLearning writes strings; accept a plain JSON value too (hand-made logs).
  auto text = [&](const char* key) {
    const auto& v = extra.at(key);
    return v.is_string() ? v.get<std::string>() : v.dump();
  };
  // The whole of `v` read by `convert` (std::stoull, std::stod), or false.
  auto whole = [](const std::string& v, auto convert, auto& to) {
    size_t used = 0;
    try {
      to = convert(v, &used);
    } catch (const std::exception&) {
      return false;
    }
    return used != 0 && used == v.size();
  };
  if (extra.contains("seed")) {
    const std::string v = text("seed");
    const auto read = [](const std::string& t, size_t* used) { return std::stoull(t, used); };
    if (!whole(v, read, out.seed) || v.front() == '-') throw InputError(source + ": metadata: bad seed '" + v + "'");
  }
  if (extra.contains("recovery")) {
    const std::string v = text("recovery");
    if (v != "on" && v != "off" && v != "true" && v != "false")
      throw InputError(source + ": metadata: bad recovery '" + v + "' (on or off)");
    out.recovery = v == "on" || v == "true";
  }
  if (extra.contains("unknown_start")) {
    const std::string v = text("unknown_start");
    if (v != "on" && v != "off") throw InputError(source + ": metadata: bad unknown_start '" + v + "' (on or off)");
    out.unknownStart = v == "on";
  }
  if (extra.contains("variance_floor")) {
    const std::string v = text("variance_floor");
    const auto read = [](const std::string& t, size_t* used) { return std::stod(t, used); };
    if (!whole(v, read, out.varianceFloor) || !(out.varianceFloor > 0) || !std::isfinite(out.varianceFloor))
      throw InputError(source + ": metadata: bad variance_floor '" + v + "' (a positive number)");
  }
  if (extra.contains("background_model")) {
    const std::string v = text("background_model");
    if (v != "on" && v != "off") throw InputError(source + ": metadata: bad background_model '" + v + "' (on or off)");
    out.backgroundModel = v == "on";
  }
  return out;
}

LearnRunResult replayLearning(const World& world, const std::string& logPath, const ReplayOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  LearnRunResult res;
  LogSource src(logPath);
  const LoggedRunSettings logged = loggedRunSettings(src.metadata(), logPath);
  PlannerOptions po = opt.planner;
  po.recovery = opt.recovery.value_or(logged.recovery);
  po.unknownStart = logged.unknownStart;
  po.varianceFloor = logged.varianceFloor;
  po.backgroundModel = logged.backgroundModel;
  Planner planner(world, po, opt.seed.value_or(logged.seed));
  auto loggedEvent = [&] {
    if (opt.onLoggedEvent && !src.eventsBeforeLastFrame().empty())
      opt.onLoggedEvent(src.eventsBeforeLastFrame().back());
  };
  std::string lastPhase, lastEvent;
  Frame f;
  bool more = true;
  while ((more = src.next(f))) {
    if (res.frames > 0) loggedEvent();  // the record that followed the previous frame
    // A contact after the previous frame: the live planner heard of it before this one.
    for (const std::string& e : src.eventsBeforeLastFrame())
      if (e.rfind(kBlockedPrefix, 0) == 0) planner.noteBlocked();
    ++res.frames;
    res.images += !f.image.empty();
    planner.step(f);
    record(res, f, planner, lastPhase, lastEvent);
    if (endOfStep(res, f, planner, opt.onFrame, opt.interrupt)) break;
  }
  // The last frame's record: at the end of the log it is already read; when the
  // planner finished first it precedes the next frame (read only if wanted).
  if (opt.onLoggedEvent && !res.interrupted && res.frames > 0) {
    if (more) {
      Frame tail;
      src.next(tail);
    }
    loggedEvent();
  }
  finish(res, planner);
  // The light the recorded frames went through, from the schedule the log's metadata names.
  const auto& extra = src.metadata().extra;
  if (extra.contains("illumination_schedule") && extra["illumination_schedule"].is_string()) {
    try {
      for (const IlluminationChange& c : parseIlluminationSchedule(extra["illumination_schedule"].get<std::string>()))
        if (c.t <= res.robotTime) res.lightChanges.push_back(c.t);
    } catch (const InputError& e) {
      throw InputError(logPath + ": metadata: illumination_schedule " + e.what());
    }
  }
  res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace cp
