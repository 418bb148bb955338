// `chromaplan replay LOG`: reads a run log, prints what it holds, optionally
// writes its frames as images and checks the stream's consistency.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/stream/run_log.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/math.hpp"
#include "cli/command.hpp"
#include "cli/frame_files.hpp"
#include "common/args.hpp"

namespace cp::cli {
namespace {

namespace fs = std::filesystem;

const char* kHelp =
    "usage: chromaplan replay LOG [--frames-out DIR [--force]] [--verify]\n"
    "\n"
    "Reads a run log (docs/log-format.md), checking every record's CRC, and prints a\n"
    "summary: frames, duration, source metadata and number of event records.\n"
    "\n"
    "options:\n"
    "  --frames-out DIR  write DIR/frame_NNNNN.png (BGR) and, when the log has labels,\n"
    "                    DIR/label_NNNNN.png; DIR must be empty or absent\n"
    "  --force           write into a non-empty DIR, removing its earlier frame_*/label_* PNGs\n"
    "  --verify          also check the stream: frame indices increase, timestamps do\n"
    "                    not decrease, images are 8-bit 3-channel of the recorded size,\n"
    "                    labels match the image size (frames without an image, as\n"
    "                    `learn` records while walking, are allowed: its logs pass)\n"
    "  --help            this text\n"
    "\n"
    "A truncated or corrupt log: every intact record before the bad one is replayed,\n"
    "the error (with record number and byte offset) goes to stderr, exit code 2.\n"
    "exit codes: 0 ok, 1 runtime failure, 2 bad input (corrupt log, failed --verify) or usage\n";

// Frames of another log must not be overwritten silently, nor mixed with this
// one's: DIR must be empty unless --force, which removes the earlier frames.
void checkFramesDir(const std::string& dir, bool force) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": --frames-out exists and is not a directory");
  if (fs::is_empty(dir, ec)) return;
  if (!force) throw InputError(dir + ": --frames-out directory is not empty (use --force to replace its frames)");
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (e.is_regular_file() && (n.rfind("frame_", 0) == 0 || n.rfind("label_", 0) == 0) &&
        e.path().extension() == ".png")
      fs::remove(e.path());
  }
}

int run(const std::vector<std::string>& argv) {
  Args args(argv, {"frames-out"}, {"verify", "force"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return kOk;
  }
  const std::string path = args.requirePositional({"LOG"})[0];
  const bool verify = args.has("verify");
  const auto framesOut = args.get("frames-out");
  if (framesOut) checkFramesDir(*framesOut, args.has("force"));

  RunLogReader reader(path);  // bad header -> InputError -> exit 2
  const RunLogMetadata& meta = reader.metadata();
  std::cout << "log:         " << path << "\n"
            << "version:     " << reader.version() << "\n"
            << "source:      " << meta.source << "\n"
            << "world:       " << (meta.world.empty() ? "-" : meta.world) << "\n"
            << "intrinsics:  " << meta.intrinsics.width << "x" << meta.intrinsics.height << " @ " << meta.intrinsics.fps
            << " fps, fov " << std::setprecision(4) << meta.intrinsics.hfov * 180 / kPi << " x "
            << meta.intrinsics.vfov * 180 / kPi << " deg\n";
  if (!meta.extra.empty()) std::cout << "metadata:    " << meta.extra.dump() << "\n";
  if (framesOut) ensureDirectory(*framesOut);

  uint64_t frames = 0, withLabels = 0, withTruth = 0;
  double firstTs = 0, lastTs = 0;
  uint64_t lastIndex = 0;
  std::vector<std::string> problems;
  std::string error;
  LogRecord rec;
  try {
    while (reader.next(rec)) {
      if (rec.type != LogRecordType::Frame) continue;
      const Frame& f = rec.frame;
      if (verify) {
        const std::string where =
            "record " + std::to_string(rec.recordIndex) + " (frame " + std::to_string(f.index) + ")";
        if (frames > 0 && f.index <= lastIndex) problems.push_back(where + ": frame index does not increase");
        if (frames > 0 && f.timestamp < lastTs) problems.push_back(where + ": timestamp decreases");
        // Planned runs record frames without images (odometry only) while the
        // planner needs no vision; an empty image is valid, a malformed one is not.
        if (!f.image.empty() && f.image.type() != CV_8UC3)
          problems.push_back(where + ": image is not 8-bit 3-channel YCbCr");
        if (!f.image.empty() && (f.image.cols != meta.intrinsics.width || f.image.rows != meta.intrinsics.height))
          problems.push_back(where + ": image is " + std::to_string(f.image.cols) + "x" + std::to_string(f.image.rows) +
                             ", header says " + std::to_string(meta.intrinsics.width) + "x" +
                             std::to_string(meta.intrinsics.height));
        if (!f.labels.empty() && (f.labels.size() != f.image.size() || f.labels.type() != CV_8UC1))
          problems.push_back(where + ": labels are not an 8-bit image of the frame's size");
      }
      if (frames == 0) firstTs = f.timestamp;
      lastTs = f.timestamp;
      lastIndex = f.index;
      ++frames;
      if (!f.labels.empty()) ++withLabels;
      if (f.truePose) ++withTruth;
      if (framesOut) {
        if (f.image.type() == CV_8UC3)
          color::writeImageFile((fs::path(*framesOut) / cp::cli::numberedFile("frame_", f.index, ".png")).string(),
                                color::ycbcrToBgr(f.image));
        if (!f.labels.empty())
          color::writeImageFile((fs::path(*framesOut) / cp::cli::numberedFile("label_", f.index, ".png")).string(),
                                f.labels);
      }
    }
  } catch (const InputError& e) {
    error = e.what();
  }
  std::cout << "frames:      " << frames << " (" << withLabels << " with labels, " << withTruth << " with true pose)\n"
            << "duration:    " << std::fixed << std::setprecision(3) << (frames > 1 ? lastTs - firstTs : 0.0) << " s\n"
            << "events:      " << reader.eventsRead() << "\n"
            << "complete:    " << (reader.complete() ? "yes" : "no") << "\n";
  if (framesOut) std::cout << "frames out:  " << *framesOut << "\n";
  if (!error.empty()) {
    std::cerr << "chromaplan replay: error: " << error << "\n"
              << "chromaplan replay: replayed " << reader.recordsRead() << " intact records (" << reader.framesRead()
              << " frames, " << reader.eventsRead() << " events) before the error\n";
    return kBadInput;
  }
  if (verify) {
    for (const auto& p : problems) std::cerr << "chromaplan replay: verify: " << path << ": " << p << "\n";
    if (!problems.empty()) return kBadInput;
    std::cout << "verify:      ok\n";
  }
  return kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("replay", "read a run log: summary, integrity check, optional frame export", run);

}  // namespace cp::cli
