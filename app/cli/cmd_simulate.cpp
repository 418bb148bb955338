// `chromaplan simulate WORLD --out DIR`: runs the closed-loop simulator with a
// scripted motion and writes viewable frames, label images, a run log and a
// summary. Everything is validated before anything is created.
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/stream/run_log.hpp"
#include "chromaplan/stream/sim_source.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/world_io.hpp"
#include "cli/command.hpp"
#include "cli/frame_files.hpp"
#include "cli/light_options.hpp"
#include "common/args.hpp"

namespace cp::cli {
namespace {

namespace fs = std::filesystem;

const char* kHelp =
    "usage: chromaplan simulate WORLD --out DIR [options]\n"
    "\n"
    "Runs the camera simulator in closed loop on WORLD (a world JSON file) with a\n"
    "scripted motion (walk forward slowly while turning, head panning) and writes:\n"
    "  DIR/frames/frame_NNNNN.png        camera frames (YCbCr converted to BGR for viewing)\n"
    "  DIR/labels/label_NNNNN.png        ground-truth labels (0 = background, k = color k)\n"
    "  DIR/labels/label_NNNNN_color.png  labels drawn in each color's display color\n"
    "  DIR/run.cplog                     the run log (docs/log-format.md)\n"
    "  DIR/summary.json                  final poses, odometry drift, slips, label fractions, timing\n"
    "\n"
    "options:\n"
    "  --out DIR             output directory (required; must be empty or absent unless --force)\n"
    "  --frames N            number of frames (default 90 = 3 s at 30 Hz)\n"
    "  --seed S              random seed, a non-negative integer (default 1)\n"
    "  --illumination NAME   illumination preset of the world (default: its first)\n"
    "  --illumination-change T:NAME[:RAMP]  at T seconds the light starts to change to\n"
    "                        the preset NAME over RAMP seconds (default 0: a step);\n"
    "                        repeatable, in time order; replaces the world's schedule\n"
    "  --walk F,T            forward speed m/s and turn rate deg/s (default 0.10,20)\n"
    "  --static x,y,z,yaw,pitch,roll   a camera that never moves, at this pose (metres,\n"
    "                        degrees; the convention of `learn --camera-pose`): frames\n"
    "                        to try static-camera learning on; --walk does not apply\n"
    "  --force               write into a non-empty DIR (replaces earlier outputs)\n"
    "  --help                this text\n"
    "\n"
    "exit codes: 0 ok, 1 runtime failure, 2 bad input or usage\n";

nlohmann::json poseJson(const Pose2& p) {
  return {{"x", p.x}, {"y", p.y}, {"theta_deg", p.theta * 180 / kPi}};
}

int run(const std::vector<std::string>& argv) {
  Args args(argv, {"out", "frames", "seed", "illumination", "walk", "static", "illumination-change"}, {"force"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return kOk;
  }
  // ---- validate everything before touching the file system ----
  if (args.positional().size() != 1) throw UsageError("expected exactly one WORLD file");
  const std::string worldPath = args.positional()[0];
  const auto outOpt = args.get("out");
  if (!outOpt || outOpt->empty()) throw UsageError("--out DIR is required");
  const std::string out = *outOpt;
  const long frames = args.getInt("frames", 90);
  if (frames < 1 || frames > 1000000) throw UsageError("--frames must be between 1 and 1000000");
  const std::string seedText = args.getOr("seed", "1");
  uint64_t seed = 0;
  {
    size_t used = 0;
    bool ok = !seedText.empty() && seedText[0] != '-';
    try {
      if (ok) seed = std::stoull(seedText, &used);
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok || used != seedText.size())
      throw UsageError("--seed expects a non-negative integer, got '" + seedText + "'");
  }
  double walkForward = 0.10, walkTurnDeg = 20;
  if (auto w = args.get("walk")) {
    const auto comma = w->find(',');
    bool ok = comma != std::string::npos;
    size_t u1 = 0, u2 = 0;
    try {
      if (ok) {
        const std::string a = w->substr(0, comma), b = w->substr(comma + 1);
        walkForward = std::stod(a, &u1);
        walkTurnDeg = std::stod(b, &u2);
        ok = u1 == a.size() && u2 == b.size() && std::isfinite(walkForward) && std::isfinite(walkTurnDeg);
      }
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok) throw UsageError("--walk expects FORWARD_M_S,TURN_DEG_S, e.g. 0.1,20; got '" + *w + "'");
  }

  std::optional<std::array<double, 6>> staticPose;
  if (auto st = args.get("static")) {
    if (args.has("walk")) throw UsageError("--static and --walk exclude each other (a static camera does not walk)");
    std::array<double, 6> v{};
    std::stringstream ss(*st);
    std::string item;
    size_t n = 0;
    while (std::getline(ss, item, ',')) {
      const auto d = parseDouble(item);
      if (!d || n >= 6) throw UsageError("--static expects x,y,z,yaw,pitch,roll (six numbers), got '" + *st + "'");
      v[n++] = *d;
    }
    if (n != 6) throw UsageError("--static expects x,y,z,yaw,pitch,roll (six numbers), got '" + *st + "'");
    staticPose = v;
    walkForward = walkTurnDeg = 0;
  }

  const World world = loadWorld(worldPath);  // InputError -> exit 2, nothing created yet
  SimSourceConfig cfg;
  if (staticPose) {
    const auto& v = *staticPose;
    cfg.fixedCamera =
        CameraPose::fromEuler(Eigen::Vector3d(v[0], v[1], v[2]), v[3] * kDegToRad, v[4] * kDegToRad, v[5] * kDegToRad);
  }
  cfg.seed = seed;
  cfg.illumination = args.getOr("illumination", "");
  if (!cfg.illumination.empty()) (void)world.illumination(cfg.illumination);  // throws InputError if unknown
  cfg.illuminationSchedule = illuminationChanges(args, {&world});

  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec)) throw InputError(out + ": exists and is not a directory");
    if (!fs::is_empty(out, ec) && !args.has("force")) {
      std::cerr << "chromaplan simulate: output directory " << out
                << " exists and is not empty; use --force to overwrite its outputs\n";
      return kBadInput;
    }
  }
  SimSource sim(world, cfg);

  // ---- create outputs ----
  const std::string framesDir = (fs::path(out) / "frames").string();
  const std::string labelsDir = (fs::path(out) / "labels").string();
  ensureDirectory(framesDir);
  ensureDirectory(labelsDir);
  if (args.has("force")) {  // drop outputs of an earlier (possibly longer) run
    for (const auto& dir : {framesDir, labelsDir})
      for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (e.is_regular_file() && (n.rfind("frame_", 0) == 0 || n.rfind("label_", 0) == 0) &&
            e.path().extension() == ".png")
          fs::remove(e.path(), ec);
      }
  }
  const std::string logPath = (fs::path(out) / "run.cplog").string();
  RunLogMetadata meta;
  meta.source = sim.describe();
  meta.intrinsics = sim.intrinsics();
  meta.world = world.name;
  meta.extra = {{"tool", "chromaplan simulate"},
                {"world_file", worldPath},
                {"seed", std::to_string(seed)},
                {"illumination", sim.illuminationName()},
                {"illumination_schedule", formatIlluminationSchedule(sim.illuminationSchedule())},
                {"frames", frames},
                {"walk_forward_m_s", walkForward},
                {"static_camera", staticPose ? nlohmann::json(*staticPose) : nlohmann::json()},
                {"walk_turn_deg_s", walkTurnDeg}};
  RunLogWriter log(logPath, meta);

  // Label palette for the color-coded images (display colors are RGB).
  std::vector<cv::Vec3b> palette(256, cv::Vec3b(0, 0, 0));
  for (size_t i = 0; i < world.colors.size() && i < 255; ++i) {
    const auto& d = world.colors[i].display;
    palette[i + 1] = cv::Vec3b(d[2], d[1], d[0]);
  }
  std::vector<uint64_t> labelCounts(256, 0);
  uint64_t labelPixels = 0;

  const bool tty = ::isatty(2);
  const auto t0 = std::chrono::steady_clock::now();
  double renderSeconds = 0;
  const double fps = sim.intrinsics().fps > 0 ? sim.intrinsics().fps : 30;
  Frame f;
  int lastDecile = -1;
  for (long i = 0; i < frames; ++i) {
    // Scripted motion: the command for the step that produces frame i.
    const double t = static_cast<double>(i) / fps;
    WalkCommand cmd;
    cmd.forward = walkForward;
    cmd.turn = walkTurnDeg * kPi / 180;
    if (!staticPose) {  // a static camera's frames log no head motion
      cmd.headTarget.pan = 0.7 * std::sin(2 * kPi * t / 3.0);
      cmd.headTarget.tilt = -0.25 + 0.1 * std::sin(2 * kPi * t / 5.0);
    }
    sim.command(cmd);
    log.writeEvent(nlohmann::json({{"frame", i},
                                   {"command",
                                    {{"forward", cmd.forward},
                                     {"turn", cmd.turn},
                                     {"pan", cmd.headTarget.pan},
                                     {"tilt", cmd.headTarget.tilt}}}})
                       .dump());
    const auto r0 = std::chrono::steady_clock::now();
    sim.next(f);
    renderSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
    log.writeFrame(f);

    color::writeImageFile((fs::path(framesDir) / cp::cli::numberedFile("frame_", f.index, ".png")).string(),
                          color::ycbcrToBgr(f.image));
    if (!f.labels.empty()) {
      color::writeImageFile((fs::path(labelsDir) / cp::cli::numberedFile("label_", f.index, ".png")).string(),
                            f.labels);
      cv::Mat colored(f.labels.size(), CV_8UC3);
      for (int y = 0; y < f.labels.rows; ++y) {
        const uint8_t* l = f.labels.ptr<uint8_t>(y);
        cv::Vec3b* c = colored.ptr<cv::Vec3b>(y);
        for (int x = 0; x < f.labels.cols; ++x) {
          c[x] = palette[l[x]];
          ++labelCounts[l[x]];
        }
      }
      labelPixels += static_cast<uint64_t>(f.labels.total());
      color::writeImageFile((fs::path(labelsDir) / cp::cli::numberedFile("label_", f.index, "_color.png")).string(),
                            colored);
    }
    const int decile = static_cast<int>((i + 1) * 10 / frames);
    if (decile != lastDecile) {
      lastDecile = decile;
      std::cerr << "simulate: " << decile * 10 << "% (" << (i + 1) << "/" << frames << " frames)" << (tty ? "\r" : "\n")
                << std::flush;
    }
  }
  if (tty) std::cerr << "\n";
  log.close();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const RobotModel& robot = sim.robot();
  const Pose2 tp = robot.truePose(), op = robot.odometryPose();
  nlohmann::json fractions = nlohmann::json::object();
  if (labelPixels > 0) {
    fractions["background"] = static_cast<double>(labelCounts[0]) / labelPixels;
    for (size_t i = 0; i < world.colors.size(); ++i)
      fractions[world.colors[i].name] = static_cast<double>(labelCounts[i + 1]) / labelPixels;
  }
  nlohmann::json summary = {{"world", world.name},
                            {"world_file", worldPath},
                            {"illumination", sim.illuminationName()},
                            {"illumination_schedule", formatIlluminationSchedule(sim.illuminationSchedule())},
                            {"final_light", sim.currentLight()},
                            {"seed", std::to_string(seed)},
                            {"frames", frames},
                            {"fps", fps},
                            {"duration_s", static_cast<double>(frames - 1) / fps},
                            {"walk", {{"forward_m_s", walkForward}, {"turn_deg_s", walkTurnDeg}}},
                            {"start_pose", poseJson(world.start)},
                            {"final_true_pose", poseJson(tp)},
                            {"final_odometry_pose", poseJson(op)},
                            {"odometry_drift",
                             {{"dx", op.x - tp.x},
                              {"dy", op.y - tp.y},
                              {"distance", std::hypot(op.x - tp.x, op.y - tp.y)},
                              {"dtheta_deg", wrapAngle(op.theta - tp.theta) * 180 / kPi}}},
                            {"slip_events", robot.slipEvents()},
                            {"blocked_events", robot.blockedEvents()},
                            {"label_pixel_fractions", fractions},
                            {"log",
                             {{"path", "run.cplog"},
                              {"frames", log.framesWritten()},
                              {"events", log.eventsWritten()},
                              {"bytes", log.bytesWritten()}}},
                            {"timing",
                             {{"wall_s", wall},
                              {"render_s", renderSeconds},
                              {"render_ms_per_frame", 1000 * renderSeconds / frames},
                              {"frames_per_s", frames / std::max(wall, 1e-9)}}}};
  writeFileAtomic((fs::path(out) / "summary.json").string(), summary.dump(2) + "\n");
  std::cout << "simulated " << frames << " frames of " << world.name << " into " << out << " (" << std::fixed
            << std::setprecision(2) << wall << " s)\n";
  return kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("simulate", "run the camera simulator along a scripted walk; write frames, labels, log", run);

}  // namespace cp::cli
