#include "chromaplan/views/run/recorded_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "chromaplan/color/segment.hpp"
#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/stream/run_log.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/views/run/state_views.hpp"
#include "chromaplan/views/run/timeline_events.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp::views {

namespace {

bool sameModels(const color::ColorModelSet& a, const color::ColorModelSet& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto& x = a.colors()[i];
    const auto& y = b.colors()[i];
    if (x.enabled != y.enabled || x.valid != y.valid || x.stats.count() != y.stats.count()) return false;
    for (int c = 0; c < 3; ++c)
      if (x.stats.mean(c) != y.stats.mean(c) || x.stats.variance(c) != y.stats.variance(c)) return false;
  }
  return true;
}

bool showsCandidate(PlannerPhase p) {
  return p == PlannerPhase::Search || p == PlannerPhase::Learn || p == PlannerPhase::Rotate;
}

bool showsTarget(PlannerPhase p) {
  return p != PlannerPhase::SelectColor && p != PlannerPhase::Done;
}

}  // namespace

namespace {
// The bootstrap's pose hypotheses once the first fix is taken (read, never changed): the
// chosen mode is where the estimate is; each other one is where the same robot would be
// under it (ModeHypothesis::toThis applied to the estimate).
void captureModes(const BootstrapState& b, RecordedFrame& r) {
  if (b.hypotheses.empty()) return;
  r.modes.push_back({r.estimate, "chosen mode", true, true});
  char buf[96];
  for (size_t i = 0; i < b.hypotheses.size(); ++i) {
    const ModeHypothesis& h = b.hypotheses[i];
    if (h.symmetry)
      std::snprintf(buf, sizeof buf, "mode %zu: %+.0f deg (symmetry)", i + 2, h.toThis.dtheta * 180 / kPi);
    else
      // weightAtFix: the line likelihood at the fix relative to the chosen mode's (1 = as likely).
      std::snprintf(buf, sizeof buf, "mode %zu: likelihood %.2f x chosen", i + 2, h.weightAtFix);
    std::string label = buf;
    if (!h.alive) label += ", dropped";
    r.modes.push_back({h.toThis.apply(r.estimate), label, false, h.alive});
  }
}
}  // namespace

int RecordedRun::frameShowingModes() const {
  int first = -1, last = -1;
  for (const RecordedFrame& f : frames_)
    if (!f.modes.empty()) {
      if (first < 0) first = f.index;
      last = f.index;
    }
  return first < 0 ? -1 : (first + last) / 2;
}

RecordedRun::RecordedRun(const World& world, const RecorderOptions& opt)
    : world_(world), opt_(opt), regions_(world.placedRegions()) {
  paletteToSchedule_.assign(world_.colors.size(), -1);
  for (const auto& name : world_.schedule.colors) {
    const int ci = world_.colorIndex(name);
    if (ci >= 0) paletteToSchedule_[ci] = static_cast<int>(schedule_.size());
    schedule_.push_back(ci);
  }
}

void RecordedRun::capture(const Frame& f, const Planner& p) {
  const PlannerState& s = p.state();
  RecordedFrame r;
  r.index = static_cast<int>(frames_.size());
  r.time = f.timestamp;
  r.truth = f.truePose;
  const ParticleFilter& pf = p.localization();
  r.estimate = pf.estimate();
  const auto& parts = pf.particles();
  const size_t step = std::max<size_t>(1, (parts.size() + opt_.maxParticles - 1) / std::max(1, opt_.maxParticles));
  for (size_t i = 0; i < parts.size(); i += step) r.particles.push_back(parts[i].pose);
  r.phase = s.phase;
  if (s.phase == PlannerPhase::Bootstrap) captureModes(p.bootstrap(), r);
  r.colorIndex = s.colorIndex;
  r.orderIndex = s.orderIndex;
  r.recoveries = s.recoveries;
  r.relearning = s.relearning;
  r.event = s.lastEvent;
  r.timeInColor = s.colorIndex >= 0 ? f.timestamp - s.colorStartTime : 0.0;
  r.timeLimit = s.timeLimit;
  r.rotation = s.rotation;
  r.targetRegion = s.targetRegion;
  r.targetPose = s.targetPose;
  r.path = s.path;
  r.hadImage = !f.image.empty();
  const bool fresh = r.hadImage && s.candidate.area > 0 && showsCandidate(s.phase) &&
                     (s.phase != PlannerPhase::Rotate || s.phaseFrames == 0);
  if (fresh) {
    r.candidateValid = true;
    r.candidateFound = s.candidate.found;
    r.candidateBox = s.candidate.box;
    r.expectedBox = s.candidate.expectedBox;
  }
  if (s.targetRegion >= 0 && s.targetRegion < static_cast<int>(regions_.size()) && showsTarget(s.phase) &&
      s.phase != PlannerPhase::PlanTarget && s.phase != PlannerPhase::Walk)
    r.expectedPolygon = projectRegionPolygon(regions_[s.targetRegion], p.estimatedCamera(f.head));
  if (r.hadImage) {
    for (const auto& lm : p.lastObservations().landmarks) {
      DetectionBox d;
      d.box = lm.box;
      d.label = lm.objectIndex >= 0 && lm.objectIndex < static_cast<int>(world_.objects.size())
                    ? world_.objects[lm.objectIndex].id
                    : "?";
      if (lm.colorIndex >= 0 && lm.colorIndex < static_cast<int>(world_.colors.size()))
        d.rgb = world_.colors[lm.colorIndex].display;
      r.detections.push_back(d);
    }
  }
  // Models: deduplicated (they change only while learning).
  if (models_.empty() || !sameModels(*models_.back(), p.models()))
    models_.push_back(std::make_shared<const color::ColorModelSet>(p.models()));
  r.models = static_cast<int>(models_.size()) - 1;
  const auto& prog = p.progress();
  for (size_t i = 0; i < schedule_.size(); ++i) {
    ColorProgressView v;
    v.name = world_.schedule.colors[i];
    if (schedule_[i] >= 0) v.rgb = world_.colors[schedule_[i]].display;
    if (i < prog.size()) {
      v.learnt = prog[i].learnt;
      v.valid = prog[i].valid;
      v.gaveUp = prog[i].gaveUp;
      v.attempts = prog[i].attempts;
      v.timeToLearn = prog[i].timeToLearn;
    }
    v.active = schedule_[i] >= 0 && schedule_[i] == s.colorIndex;
    if (schedule_[i] >= 0 && static_cast<size_t>(schedule_[i]) < p.models().size())
      v.pixels = static_cast<long long>(p.models().at(static_cast<color::Label>(schedule_[i] + 1)).stats.count());
    r.progress.push_back(v);
  }
  // Images: every imageEvery-th image frame, frame 0, and every frame pixels were learnt from.
  if (r.hadImage) {
    const bool learning = fresh && r.candidateFound && s.phase == PlannerPhase::Learn;
    if (imageFrames_ % std::max(1, opt_.imageEvery) == 0 || learning || frames_.empty()) {
      RecordedImage im;
      im.frame = r.index;
      im.ycbcr = f.image.clone();
      color::segment(p.map(), f.image, im.segmentation);  // the run's map at this moment
      if (!f.labels.empty()) im.groundTruth = f.labels.clone();
      if (fresh && !s.candidate.mask.empty() && s.candidate.mask.size() == f.image.size())
        im.accepted = s.candidate.mask.clone();
      r.image = static_cast<int>(images_.size());
      images_.push_back(std::move(im));
    }
    ++imageFrames_;
  }
  fps_ = p.options().robot.camera.fps > 0 ? p.options().robot.camera.fps : 30.0;
  frames_.push_back(std::move(r));
}

void RecordedRun::attachLoggedEvent(const std::string& json) {
  if (frames_.empty()) return;
  ++loggedEvents_;
  RecordedFrame& r = frames_.back();
  try {
    const auto j = nlohmann::json::parse(json);
    r.loggedPhase = j.value("phase", std::string());
    if (r.loggedPhase != toString(r.phase)) {
      ++logMismatches_;
      diverged_ = true;
    }
    if (!diverged_) return;
    // Once diverged, the planner that replays differs from the one that recorded the log (its frames
    // came from a closed loop with the recording planner's commands). What the robot
    // did is the log's record: take the state fields from it. Models, segmentation
    // and particles stay the replay's.
    for (int p = 0; p <= static_cast<int>(PlannerPhase::Done); ++p)
      if (r.loggedPhase == toString(static_cast<PlannerPhase>(p))) r.phase = static_cast<PlannerPhase>(p);
    r.colorIndex = world_.colorIndex(j.value("color", std::string()));
    r.orderIndex = j.value("i", r.orderIndex);
    r.event = j.value("event", r.event);
    r.timeInColor = j.value("time_in_color", r.timeInColor);
    r.timeLimit = j.value("time_limit", r.timeLimit);
    r.rotation = j.value("rotation", r.rotation);
    r.recoveries = j.value("recoveries", r.recoveries);
    if (j.contains("estimate") && j["estimate"].size() == 3)
      r.estimate =
          Pose2{j["estimate"][0].get<double>(), j["estimate"][1].get<double>(), j["estimate"][2].get<double>()};
    const int target = j.value("target_region", -1);
    if (target != r.targetRegion) r.expectedPolygon.clear();
    r.targetRegion = target;
    if (j.contains("target_pose") && j["target_pose"].size() == 3)
      r.targetPose = Pose2{j["target_pose"][0].get<double>(), j["target_pose"][1].get<double>(),
                           j["target_pose"][2].get<double>()};
    r.path.clear();
    if (j.contains("path"))
      for (const auto& q : j["path"]) r.path.emplace_back(q[0].get<double>(), q[1].get<double>());
    r.candidateValid = false;
    if (j.contains("candidate") && showsCandidate(r.phase) && r.hadImage) {
      const auto& c = j["candidate"];
      auto rect = [](const nlohmann::json& b) {
        return cv::Rect(b[0].get<int>(), b[1].get<int>(), b[2].get<int>(), b[3].get<int>());
      };
      r.candidateValid = true;
      r.candidateFound = c.value("found", false);
      r.candidateBox = rect(c["box"]);
      r.expectedBox = rect(c["expected_box"]);
    }
  } catch (const std::exception&) {
    // An event that is not a planner state: keep the replayed state.
  }
}

void RecordedRun::finish() {
  series_.assign(schedule_.size(), {});
  seriesTimes_.clear();
  for (size_t i = 0; i < frames_.size(); i += 3) {
    seriesTimes_.push_back(static_cast<float>(frames_[i].time));
    for (size_t c = 0; c < schedule_.size(); ++c)
      series_[c].push_back(static_cast<float>(frames_[i].progress[c].pixels));
  }
  std::vector<TimelineFrame> tf;
  tf.reserve(frames_.size());
  for (const auto& f : frames_) tf.push_back({f.time, f.phase, f.event, f.relearning, f.progress});
  events_ = timelineEvents(tf);
}

size_t RecordedRun::memoryBytes() const {
  size_t b = frames_.size() * sizeof(RecordedFrame);
  for (const auto& f : frames_)
    b += f.particles.size() * sizeof(Pose2) + f.path.size() * sizeof(Eigen::Vector2d) +
         f.progress.size() * sizeof(ColorProgressView) + f.event.size();
  for (const auto& im : images_)
    for (const cv::Mat* m : {&im.ycbcr, &im.segmentation, &im.groundTruth, &im.accepted})
      b += m->total() * m->elemSize();
  return b;
}

double RecordedRun::timeOf(int frame) const {
  if (frames_.empty()) return 0;
  return frames_[std::clamp(frame, 0, frameCount() - 1)].time;
}

int RecordedRun::frameAfterColor(const std::string& color) const {
  int pos = -1;
  for (size_t i = 0; i < world_.schedule.colors.size(); ++i)
    if (world_.schedule.colors[i] == color) pos = static_cast<int>(i);
  if (pos < 0) return -1;
  for (const auto& f : frames_) {
    const auto& p = f.progress[pos];
    if ((p.learnt || p.gaveUp) && !p.active) return f.index;
  }
  return -1;
}

int RecordedRun::frameLearning(const std::string& color) const {
  const int ci = world_.colorIndex(color);
  if (ci < 0) return -1;
  for (const auto& f : frames_)
    if (f.phase == PlannerPhase::Learn && f.colorIndex == ci && f.candidateFound && f.image >= 0 &&
        !images_[f.image].accepted.empty())
      return f.index;
  return -1;
}

int RecordedRun::frameAtTime(double t) const {
  auto it = std::lower_bound(frames_.begin(), frames_.end(), t,
                             [](const RecordedFrame& f, double v) { return f.time < v - 1e-9; });
  if (it == frames_.end()) return std::max(0, frameCount() - 1);
  return it->index;
}

int RecordedRun::nextPhaseFrame(int f) const {
  if (f < 0 || f >= frameCount()) return -1;
  for (int i = f + 1; i < frameCount(); ++i)
    if (frames_[i].phase != frames_[f].phase) return i;
  return -1;
}

int RecordedRun::nextColorFrame(int f) const {
  if (f < 0 || f >= frameCount()) return -1;
  // The next frame where a new color's turn begins (SelectColor picked a different one).
  for (int i = f + 1; i < frameCount(); ++i)
    if (frames_[i].colorIndex != frames_[f].colorIndex && frames_[i].colorIndex >= 0) return i;
  return -1;
}

std::shared_ptr<const color::ColorModelSet> RecordedRun::modelsAt(int frame) const {
  if (frames_.empty()) return nullptr;
  return models_[frames_[std::clamp(frame, 0, frameCount() - 1)].models];
}

RunState RecordedRun::state(int frame) const {
  RunState st;
  if (frames_.empty()) return st;
  frame = std::clamp(frame, 0, frameCount() - 1);
  const RecordedFrame& r = frames_[frame];
  st.frame = frame;
  st.time = r.time;
  st.phase = toString(r.phase);
  st.currentColor = r.colorIndex >= 0 ? world_.colors[r.colorIndex].name : "";
  st.event = r.event;
  st.timeInColor = r.timeInColor;
  st.timeLimit = r.timeLimit;
  st.rotation = r.rotation;
  st.rotationLimit = world_.schedule.rotationThreshold;
  st.colorsDone = r.orderIndex;
  st.colorsTotal = static_cast<int>(schedule_.size());
  st.recoveries = r.recoveries;
  if (r.targetRegion >= 0 && r.targetRegion < static_cast<int>(regions_.size()))
    st.target = world_.objects[regions_[r.targetRegion].objectIndex].id;
  st.progress = r.progress;

  FieldOverlay& o = st.field;
  o.robot = r.estimate;
  o.robotTruth = r.truth;
  if (r.targetRegion >= 0 && showsTarget(r.phase)) {
    o.target = r.targetPose;
    o.targetRegion = r.targetRegion;
  }
  o.path = r.path;
  o.particles = r.particles;
  o.modes = r.modes;
  for (int i = 0; i <= frame; i += 3)
    o.trajectory.push_back(frames_[i].truth ? *frames_[i].truth : frames_[i].estimate);

  const color::ColorModelSet& set = *models_[r.models];
  for (size_t i = 0; i < schedule_.size(); ++i) {
    GaussianDisplay g;
    g.name = world_.schedule.colors[i];
    const int ci = schedule_[i];
    if (ci < 0 || static_cast<size_t>(ci) >= set.size()) {
      st.gaussians.push_back(g);
      continue;
    }
    st.gaussians.push_back(gaussianDisplay(set, static_cast<color::Label>(ci + 1)));
  }

  // Camera: the latest kept image at or before this frame, with that frame's overlays.
  auto it = std::upper_bound(images_.begin(), images_.end(), frame,
                             [](int v, const RecordedImage& im) { return v < im.frame; });
  CameraFrameView& cam = st.camera;
  cam.labelPalette.push_back({0, 0, 0});
  for (const auto& c : world_.colors) cam.labelPalette.push_back(c.display);
  if (it != images_.begin()) {
    const RecordedImage& im = *std::prev(it);
    const RecordedFrame& at = frames_[im.frame];
    cam.ycbcr = im.ycbcr;
    cam.segmentation = im.segmentation;
    cam.groundTruth = im.groundTruth;
    cam.accepted = im.accepted;
    cam.imageFrame = im.frame;
    cam.expectedRegion = at.expectedPolygon;
    if (at.candidateValid) {
      cam.expectedBox = at.expectedBox;
      cam.foundRegion = at.candidateBox;
      cam.found = at.candidateFound;
    }
    cam.detections = at.detections;
    char buf[160];
    std::snprintf(buf, sizeof buf, "image of frame %d (t %.2f s)%s", im.frame, at.time,
                  im.frame == frame ? "" : ", latest kept");
    cam.caption = buf;
    // Color-space samples: an even grid over the image, labelled by the segmentation.
    const int n = im.ycbcr.rows * im.ycbcr.cols;
    const int stride = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n) / opt_.maxSamples))));
    st.samples = colorSamples(im.ycbcr, im.segmentation, stride, [this](int l) {
      return l > 0 && l - 1 < static_cast<int>(paletteToSchedule_.size()) ? paletteToSchedule_[l - 1] : -1;
    });
  }
  return st;
}

// ---------------------------------------------------------------- builders

namespace {

std::string describeRun(const char* kind, const World& w, const LearnRunResult& res, const std::string& extra) {
  int learnt = 0;
  for (const auto& c : res.colors) learnt += c.learnt && c.valid;
  char buf[320];
  std::snprintf(buf, sizeof buf, "%s: world %s, %s; %d frames, %.1f s robot time, %d/%zu colors learnt%s", kind,
                w.name.c_str(), extra.c_str(), res.frames, res.robotTime, learnt, res.colors.size(),
                res.interrupted ? " (interrupted)" : "");
  return buf;
}

}  // namespace

std::unique_ptr<RecordedRun> recordLearningRun(const World& world, const LiveRunRequest& req,
                                               const RunProgressFn& progress, const std::atomic<bool>* cancel) {
  auto run = std::make_unique<RecordedRun>(world);
  LearnRunOptions opt;
  opt.sim.seed = req.seed;
  opt.sim.illumination = req.illumination;
  opt.planner.recovery = req.recovery;
  opt.planner.unknownStart = req.unknownStart;
  opt.maxRobotTime = req.maxRobotTime;
  opt.logPath = req.logPath;
  opt.interrupt = cancel;
  const float total = std::max<size_t>(1, world.schedule.colors.size());
  RecordedRun* r = run.get();
  opt.onFrame = [&](const Frame& f, const Planner& p) {
    r->capture(f, p);
    if (progress && f.index % 10 == 0) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "t %.1f s, %d/%d colors", f.timestamp, p.state().orderIndex,
                    static_cast<int>(total));
      progress(std::min(1.0f, p.state().orderIndex / total), buf);
    }
  };
  const std::string illum = world.illumination(req.illumination).name;  // InputError if unknown
  run->result = runLearning(world, opt);
  run->finish();
  run->setDescription(describeRun("learning run", world, run->result,
                                  "seed " + std::to_string(req.seed) + ", illumination " + illum + ", recovery " +
                                      (req.recovery ? "on" : "off") + (req.unknownStart ? ", unknown start" : "")));
  if (progress) progress(1.0f, "done");
  return run;
}

std::unique_ptr<RecordedRun> recordReplay(const World& world, const std::string& logPath, const RunProgressFn& progress,
                                          const std::atomic<bool>* cancel) {
  auto run = std::make_unique<RecordedRun>(world);
  const RunLogMetadata meta = RunLogReader(logPath).metadata();
  const LoggedRunSettings logged = loggedRunSettings(meta, logPath);
  ReplayOptions opt;
  opt.interrupt = cancel;
  RecordedRun* r = run.get();
  opt.onLoggedEvent = [r](const std::string& json) { r->attachLoggedEvent(json); };
  const float total = std::max<size_t>(1, world.schedule.colors.size());
  opt.onFrame = [&](const Frame& f, const Planner& p) {
    r->capture(f, p);
    if (progress && f.index % 10 == 0) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "replaying t %.1f s", f.timestamp);
      progress(std::min(1.0f, p.state().orderIndex / total), buf);
    }
  };
  run->result = replayLearning(world, logPath, opt);
  run->finish();
  std::string extraText = "log " + std::filesystem::path(logPath).filename().string() + ", seed " +
                          std::to_string(logged.seed) + ", recovery " + (logged.recovery ? "on" : "off") +
                          (logged.unknownStart ? ", unknown start" : "");
  if (run->loggedEvents() > 0)
    extraText += run->logMismatches() == 0
                     ? ", matches the logged planner state"
                     : ", planner differs from the recording one in " + std::to_string(run->logMismatches()) +
                           " frames (state shown from the log, models re-learnt)";
  if (!meta.world.empty() && meta.world != world.name) extraText += " (log recorded in world '" + meta.world + "')";
  run->setDescription(describeRun("replayed run", world, run->result, extraText));
  if (progress) progress(1.0f, "done");
  return run;
}

std::string findWorldForLog(const std::string& logPath, const std::string& explicitWorld,
                            const std::vector<std::string>& searchDirs) {
  namespace fs = std::filesystem;
  if (!explicitWorld.empty()) return explicitWorld;
  RunLogReader reader(logPath);
  const std::string name = reader.metadata().world;
  if (name.empty()) throw InputError(logPath + ": the log names no world; pass --world FILE");
  std::vector<fs::path> dirs;
  dirs.push_back(fs::path(logPath).parent_path());
  for (const auto& d : searchDirs) {
    dirs.push_back(fs::path(d));
    dirs.push_back(fs::path(d) / "worlds");
  }
  for (const auto& d : dirs) {
    std::error_code ec;
    const fs::path cand = d / (name + ".json");
    if (fs::is_regular_file(cand, ec)) return cand.lexically_normal().string();
  }
  for (const auto& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) continue;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (e.path().extension() != ".json") continue;
      try {
        if (loadWorld(e.path().string()).name == name) return e.path().lexically_normal().string();
      } catch (const std::exception&) {
      }
    }
  }
  throw InputError(logPath + ": world '" + name + "' not found (looked for worlds/" + name +
                   ".json); pass --world FILE");
}

}  // namespace cp::views
