// `chromaplan learn`: a complete autonomous planned-learning run on the
// simulator, or static-camera learning from a real camera with a known pose.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "chromaplan/perception/pose_refinement.hpp"
#include "chromaplan/run/learning_run.hpp"
#include "chromaplan/run/run_outputs.hpp"
#include "chromaplan/run/run_pictures.hpp"
#include "chromaplan/run/static_learning.hpp"
#include "chromaplan/run/unknown_start.hpp"
#include "chromaplan/stream/video_source.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/illumination_schedule.hpp"
#include "chromaplan/world/world_io.hpp"
#include "cli/command.hpp"
#include "cli/light_options.hpp"
#include "cli/model_options.hpp"
#include "common/args.hpp"

namespace {

constexpr const char* kHelp =
    R"(usage: chromaplan learn WORLD [--illumination NAME] [--illumination-change T:NAME[:RAMP]]...
                        [--seed S] --out DIR [options]
       chromaplan learn WORLD --camera DEVICE|VIDEO|IMAGES --camera-pose x,y,z,yaw,pitch,roll --out DIR

Planned autonomous color learning (Sridharan & Stone, Algorithm 1) on the
camera simulator: the robot plans its motion from the world model, finds each
color's region, learns it as a YCbCr Gaussian and localizes with what it knows.

With --camera, a fixed camera learns the colors of the regions it sees, with no
planning. --camera-pose gives its lens position x,y,z in the field frame
(metres, z up) and yaw, pitch, roll in degrees: yaw about z from +x
(counter-clockwise seen from above), pitch positive up, roll about the optical
axis, positive with the camera's right side down (docs/cli.md has a picture).
The pose is first refined from the frames: within 30 cm and 10 degrees, the
pose whose projected world-model edges (carpet border, lines, walls, landmark
outlines) lie best on the image's edges. The refined pose and its residual are
printed; if nothing matches, nothing is learnt (exit 2). --no-refine uses the
given pose as it is.

Writes into DIR the color map in every format (`chromaplan export --help`:
colormap.cpmap, colormap.col, colors.txt, robocup-ssl-cam-0-lut-yuv.xml,
colormap_atlas.png, colors.json), run.cplog (replayable log, not in camera
mode), plan.json, trajectory.csv, report.md, summary.json. The set is
committed as one: it is built beside DIR and swapped in when complete, so an
interrupted or killed run leaves DIR as it was.

Options:
  --illumination NAME  illumination preset of the world (default: its first)
  --illumination-change T:NAME[:RAMP]
                       at robot time T seconds the light starts to change to the
                       preset NAME, over RAMP seconds (default 0: a step).
                       Repeatable, in time order; replaces the world's
                       "illumination_schedule". The report and summary.json give
                       when each change was detected and how long relearning took
  --watch SECONDS      after every color had its turn, keep watching known
                       regions this long for a change of light (default: 0, or
                       with a schedule the last change's end + 30 s, so the run
                       outlasts it; --max-time then defaults to 420 + this)
  --seed S             random seed (default 1)
  --no-recovery        the paper's behaviour: no recovery when a region is not found
  --unknown-start      beyond the paper: the planner is not told the world's start
                       (the simulator still puts the robot there). It learns the
                       floor and line colors without a pose, localizes globally
                       and settles symmetric modes with the colors it learns;
                       summary.json's "unknown_start" and the report give the
                       time to the first confident fix and the mode chosen. The
                       world needs a carpet and field lines, of any colors
                       (else exit 2); not with --camera
  --color-refinement   beyond the paper: refine learnt colors from known regions
                       seen later at a well-localized pose (geometry-gated, with
                       forgetting; with --watch, the robot also visits the
                       regions seen least)
  --no-background-model  the paper's map: do not leave unknown the color cells
                       that the background claims. By default (beyond the paper)
                       what the world model shows as nothing modelled (the room
                       beyond the walls, sampled at a well-localized pose) is
                       counted, and the learnt map leaves unknown the cells where
                       it is denser than the color (docs/planner.md).
                       --background-model (the default) is still accepted
  --chroma-floor       beyond the paper: floor the learnt colors' variance at 16
                       (sd 4) in every channel instead of 2.25: colors learnt from
                       one centred view then also label their surfaces towards the
                       image corners, which the camera's vignetting darkens and
                       shifts towards blue; they also claim more of the room
                       (docs/results/landmark-recall.md). Off by default
  --max-time SEC       robot-time budget (default 420)
  --no-log             do not write run.cplog
  --frames N           camera mode: frames to read (default 60)
  --no-refine          camera mode: do not refine --camera-pose from the frames
  --debug-dir DIR      write an annotated image of every target search into DIR
  --force              replace an earlier run's DIR (only if it holds nothing but
                       the files above)
  --quiet              no progress output

Exit codes: 0 every color learnt and valid, 1 some color not learnt (the report
says which and why; what was learnt is still written), 2 bad input,
130 interrupted (Ctrl-C: the log and the latest valid color map are kept).
)";

std::atomic<bool> gInterrupted{false};
extern "C" void onSigint(int) {
  gInterrupted.store(true);
}

std::vector<double> parseNumbers(const std::string& s, size_t n, const std::string& opt) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw cp::cli::UsageError("--" + opt + ": '" + item + "' is not a number");
    }
  }
  if (v.size() != n)
    throw cp::cli::UsageError("--" + opt + " expects " + std::to_string(n) + " comma-separated numbers");
  return v;
}

int runCameraMode(const cp::World& world, const cp::cli::Args& args, const std::string& out) {
  auto pose = parseNumbers(*args.get("camera-pose"), 6, "camera-pose");
  const double d2r = M_PI / 180;
  cp::VideoSourceConfig vc;
  vc.input = *args.get("camera");
  vc.fixedCameraPose = cp::CameraPose::fromEuler(Eigen::Vector3d(pose[0], pose[1], pose[2]), pose[3] * d2r,
                                                 pose[4] * d2r, pose[5] * d2r);  // the frames' pose as given
  cp::VideoSource src(vc);  // InputError on a bad path: before anything is written
  const std::vector<cp::Frame> frames = cp::readStaticFrames(src, static_cast<int>(args.getInt("frames", 60)));
  if (frames.empty()) throw cp::InputError(vc.input + ": the camera delivered no frames");
  cp::StaticCameraPose given;
  given.position = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  given.yaw = pose[3] * d2r, given.pitch = pose[4] * d2r, given.roll = pose[5] * d2r;
  cp::StaticCameraPose used = given;
  nlohmann::json refinement = {{"refined", false}};
  if (!args.has("no-refine")) {
    std::vector<cv::Mat> images;
    for (const auto& f : frames) images.push_back(f.image);
    const cp::PoseRefinement r = cp::refineStaticPose(world, src.intrinsics(), given, images);
    if (!r.matched)
      throw cp::InputError("--camera-pose " + *args.get("camera-pose") + ": " + r.reason +
                           " (check the pose convention in `chromaplan learn --help`, or pass --no-refine)");
    used = r.pose;
    std::printf("camera pose refined: %.3f,%.3f,%.3f,%.2f,%.2f,%.2f (residual %.2f px -> %.2f px, %d poses tried)\n",
                used.position.x(), used.position.y(), used.position.z(), used.yaw / d2r, used.pitch / d2r,
                used.roll / d2r, r.initialResidual, r.residual, r.evaluations);
    refinement = {
        {"refined", true},
        {"pose",
         {used.position.x(), used.position.y(), used.position.z(), used.yaw / d2r, used.pitch / d2r, used.roll / d2r}},
        {"residual_px_given", r.initialResidual},
        {"residual_px", r.residual}};
  }
  cp::StagedDirectory staged(out, args.has("force"), cp::runOutputFiles());
  cp::PlannerOptions po;
  auto res = cp::learnStaticFrames(world, frames, src.intrinsics(), used.cameraPose(), po);
  cp::color::MapBundle b{res.models, res.map, {}};
  std::vector<std::string> notes;
  cp::writeColorMapExports(staged.path(), b, &notes);
  nlohmann::json summary = {{"mode", "static-camera"},
                            {"world", world.name},
                            {"camera", vc.input},
                            {"frames_read", res.framesRead},
                            {"camera_pose_given", {pose[0], pose[1], pose[2], pose[3], pose[4], pose[5]}},
                            {"pose_refinement", refinement}};
  bool all = true;
  for (const auto& c : res.colors) {
    summary["colors"][c.name] = {
        {"learnt", c.learnt}, {"frames", c.framesUsed}, {"pixels", c.pixelsAccepted}, {"note", c.failure}};
    all = all && c.learnt;
  }
  cp::writeFileAtomic(staged.path() + "/summary.json", summary.dump(2) + "\n");
  staged.commit();
  std::cout << cp::colorTable(res.colors);
  for (const auto& n : notes) std::cout << "note: " << n << "\n";
  return all ? cp::cli::kOk : cp::cli::kRuntimeFailure;
}

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv,
                     {"illumination", "seed", "out", "max-time", "camera", "camera-pose", "frames", "debug-dir",
                      "illumination-change", "watch"},
                     {"no-recovery", "force", "quiet", "no-log", "no-refine", "color-refinement", "unknown-start",
                      "background-model", "no-background-model", "chroma-floor"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  args.requirePositional({"WORLD"});
  const auto out = args.get("out");
  if (!out) throw cp::cli::UsageError("--out DIR is required");
  // Validate every input before creating anything.
  const cp::World world = cp::loadWorld(args.positional()[0]);
  if (args.has("camera") != args.has("camera-pose"))
    throw cp::cli::UsageError("--camera and --camera-pose go together");
  if (args.has("camera") && (args.has("illumination-change") || args.has("watch")))
    throw cp::cli::UsageError("--illumination-change and --watch drive the simulator; they do not go with --camera");
  if (args.has("camera") && args.has("unknown-start"))
    throw cp::cli::UsageError("--unknown-start drives the simulator; a --camera has a known pose");
  if (args.has("unknown-start")) {
    // Nothing to bootstrap from: refuse before any run starts.
    const std::string problem = cp::Planner::unknownStartProblem(world);
    if (!problem.empty()) throw cp::InputError(args.positional()[0] + ": --unknown-start: " + problem);
  }
  if (args.has("camera")) return runCameraMode(world, args, *out);

  cp::LearnRunOptions opt;
  opt.sim.seed = args.getU64("seed", 1);
  opt.sim.illumination = args.getOr("illumination", "");
  const std::string illumination = world.illumination(opt.sim.illumination).name;  // InputError if unknown
  opt.sim.illuminationSchedule = cp::cli::illuminationChanges(args, {&world});
  const std::vector<cp::IlluminationChange> schedule =
      opt.sim.illuminationSchedule.value_or(world.illuminationSchedule);
  // With a change of light the run must last past it: watch after learning (the planner
  // detects the change and relearns), and a budget that leaves room for the watch.
  opt.planner.watchTime = cp::cli::watchSeconds(args).value_or(cp::watchTimeFor(schedule));
  opt.planner.recovery = !args.has("no-recovery");
  opt.planner.refine = args.has("color-refinement");
  opt.planner.backgroundModel = cp::cli::backgroundModelOption(args);
  if (args.has("chroma-floor")) opt.planner.varianceFloor = cp::PlannerOptions::kChromaVarianceFloor;
  opt.planner.unknownStart = args.has("unknown-start");
  opt.maxRobotTime = args.getDouble("max-time", 420 + opt.planner.watchTime);
  opt.planner.debugDir = args.getOr("debug-dir", "");
  if (!opt.planner.debugDir.empty()) cp::ensureDirectory(opt.planner.debugDir);
  if (!(opt.maxRobotTime > 0)) throw cp::cli::UsageError("--max-time must be positive");
  // Every output goes into a staging directory beside DIR that replaces DIR in
  // one rename at the end: a kill at any moment leaves the old set or the new.
  cp::StagedDirectory staged(*out, args.has("force"), cp::runOutputFiles(world));
  const std::string dir = staged.path();
  if (!args.has("no-log")) opt.logPath = dir + "/run.cplog";
  opt.interrupt = &gInterrupted;
  std::signal(SIGINT, onSigint);
  const bool quiet = args.has("quiet");
  double nextReport = 0;
  cp::LearntFrameRecorder shots;
  opt.onFrame = [&](const cp::Frame& f, const cp::Planner& p) {
    shots.onFrame(f, p);
    if (quiet || f.timestamp < nextReport) return;
    nextReport = f.timestamp + 10;
    const auto& s = p.state();
    std::cerr << "[t=" << static_cast<int>(f.timestamp) << " s] " << cp::toString(s.phase) << " "
              << (s.colorIndex >= 0 ? world.colors[s.colorIndex].name : "") << ": " << s.lastEvent << "\n";
  };

  cp::LearnRunResult res = cp::runLearning(world, opt);

  cp::color::MapBundle b{res.models, res.map, {}};
  std::vector<std::string> notes;
  cp::writeColorMapExports(dir, b, &notes);
  cp::writeTrajectoryCsv(dir + "/trajectory.csv", res.trajectory);
  cp::writePlanJson(dir + "/plan.json", res.plan);
  const std::vector<std::string> pictures = cp::writeRunPictures(dir, world, res, shots);
  cp::writeFileAtomic(dir + "/report.md", cp::learnReport(world, res, illumination, opt.sim.seed, pictures, schedule));
  nlohmann::json summary = {{"world", world.name},
                            {"illumination", illumination},
                            {"seed", opt.sim.seed},
                            {"recovery", opt.planner.recovery},
                            {"success", res.success},
                            {"interrupted", res.interrupted},
                            {"robot_time_s", res.robotTime},
                            {"wall_time_s", res.wallSeconds},
                            {"frames", res.frames},
                            {"images", res.images},
                            {"slip_events", res.slipEvents},
                            {"recoveries", res.recoveries},
                            {"relocalizations", res.relocalizations},
                            {"blocked_events", res.blockedEvents},
                            {"blocked_s", res.blockedSeconds},
                            {"watch_s", opt.planner.watchTime},
                            {"color_refinement", opt.planner.refine}};
  summary.update(cp::lightChangeJson(schedule, res));
  if (res.unknownStart) summary["unknown_start"] = cp::unknownStartJson(res);
  // Per color: online updates accepted and refused (beyond the paper; all 0 without --color-refinement).
  for (const auto& c : res.colors) summary["refinement"][c.name] = {{"accepted", 0}, {"refused", 0}};
  for (const auto& u : res.refinements) {
    auto& n = summary["refinement"][u.color][u.accepted ? "accepted" : "refused"];
    n = n.get<int>() + 1;
  }
  for (const auto& c : res.colors)
    summary["colors"][c.name] = {{"learnt", c.learnt},
                                 {"valid", c.valid},
                                 {"time_to_learn_s", c.timeToLearn},
                                 {"frames", c.framesUsed},
                                 {"pixels_accepted", c.pixelsAccepted},
                                 {"attempts", c.attempts},
                                 {"note", c.failure}};
  cp::writeFileAtomic(dir + "/summary.json", summary.dump(2) + "\n");
  staged.commit();

  std::cout << cp::colorTable(res.colors);
  std::cout << "robot time " << res.robotTime << " s, wall " << res.wallSeconds << " s ("
            << static_cast<int>(res.wallSeconds > 0 ? res.robotTime / res.wallSeconds : 0) << "x real time), "
            << res.recoveries << " recoveries; results in " << *out << "\n";
  for (const auto& n : notes) std::cout << "note: " << n << "\n";
  for (const auto& c : res.colors)
    if (!c.learnt) std::cerr << "color '" << c.name << "' was not learnt: " << c.failure << "\n";
  if (res.interrupted) {
    std::cerr << "interrupted: kept the log and the latest valid color map\n";
    return cp::cli::kInterrupted;
  }
  return res.success ? cp::cli::kOk : cp::cli::kRuntimeFailure;
}

}  // namespace

CHROMAPLAN_COMMAND("learn", "planned autonomous color learning on the simulator (or a fixed camera)", run);
