// `chromaplan worlds generate`: random legal worlds for the generated-world
// benchmark (core/world/world_generator.hpp). All worlds are drawn before
// anything is written, then the whole set appears at once (a sibling temporary
// directory renamed into place), so a failed or interrupted run leaves nothing.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/world_generator.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

namespace fs = std::filesystem;

const char* kHelp =
    "usage: chromaplan worlds generate --count N --seed S --out DIR [options]\n"
    "\n"
    "Writes N random legal soccer worlds DIR/gen_<seed>_<i>.json (i = 0..N-1) and\n"
    "DIR/generated.md (the seed, the options and what each world drew). Each world\n"
    "passes the loader's validation and the paper's constraint check; an illegal\n"
    "draw is redrawn. World i of seed S is the same whatever N. The distributions\n"
    "are in docs/world-format.md (\"Generated worlds\").\n"
    "  --count N            number of worlds (1..100000)\n"
    "  --seed S             unsigned 64-bit seed\n"
    "  --out DIR            a new or empty directory\n"
    "  --force              replace DIR if it is a directory this command wrote\n"
    "  --length MIN:MAX     playing-area length range in metres (default 4.4:9)\n"
    "  --width MIN:MAX      playing-area width range (default 2.9:6)\n"
    "  --beacons MIN:MAX    beacon count range (default 2:6)\n"
    "  --clutter MAX        most clutter panels (default 10)\n"
    "  --ball-probability P chance of an orange ball, learnt as a sixth color (default 0.25)\n"
    "  --max-draws K        draws per world before the distribution is called impossible (default 500)\n";

constexpr const char* kManifest = "generated.md";

std::pair<double, double> range(const cp::cli::Args& args, const std::string& opt, std::pair<double, double> fallback) {
  const auto v = args.get(opt);
  if (!v) return fallback;
  const auto colon = v->find(':');
  try {
    size_t a = 0, b = 0;
    if (colon != std::string::npos) {
      const double lo = std::stod(v->substr(0, colon), &a), hi = std::stod(v->substr(colon + 1), &b);
      if (a == colon && b == v->size() - colon - 1 && std::isfinite(lo) && std::isfinite(hi)) return {lo, hi};
    }
  } catch (const std::exception&) {
  }
  throw cp::cli::UsageError("option --" + opt + " expects MIN:MAX, got '" + *v + "'");
}

// The output must be new, empty, or (with --force) a directory this command wrote.
void checkOut(const fs::path& out, bool force) {
  std::error_code ec;
  const auto st = fs::symlink_status(out, ec);
  if (!fs::exists(st)) {
    if (!fs::is_directory(out.parent_path().empty() ? "." : out.parent_path()))
      throw cp::InputError(out.string() + ": parent directory does not exist");
    return;
  }
  if (!fs::is_directory(st)) throw cp::InputError(out.string() + ": exists and is not a directory");
  if (fs::is_empty(out)) return;
  if (!force) throw cp::InputError(out.string() + ": directory is not empty (use --force to replace generated worlds)");
  if (!fs::is_regular_file(out / kManifest))
    throw cp::InputError(out.string() + ": not a directory written by 'worlds generate' (no " + kManifest +
                         "); --force replaces only those");
}

int generate(const cp::cli::Args& args) {
  if (!args.has("count")) throw cp::cli::UsageError("--count N is required");
  if (!args.has("seed")) throw cp::cli::UsageError("--seed S is required");
  const auto outOpt = args.get("out");
  if (!outOpt) throw cp::cli::UsageError("--out DIR is required");
  const long count = args.getInt("count", 0);
  if (count < 1 || count > 100000)
    throw cp::cli::UsageError("--count must be in 1..100000, got " + std::to_string(count));
  const uint64_t seed = args.getU64("seed", 0);
  cp::WorldGeneratorOptions opt;
  std::tie(opt.minLength, opt.maxLength) = range(args, "length", {opt.minLength, opt.maxLength});
  std::tie(opt.minWidth, opt.maxWidth) = range(args, "width", {opt.minWidth, opt.maxWidth});
  const auto beacons = range(args, "beacons", {opt.minBeacons, opt.maxBeacons});
  if (beacons.first != std::floor(beacons.first) || beacons.second != std::floor(beacons.second))
    throw cp::cli::UsageError("option --beacons expects whole numbers");
  opt.minBeacons = static_cast<int>(beacons.first), opt.maxBeacons = static_cast<int>(beacons.second);
  opt.maxClutter = static_cast<int>(args.getInt("clutter", opt.maxClutter));
  opt.ballProbability = args.getDouble("ball-probability", opt.ballProbability);
  opt.maxDraws = static_cast<int>(args.getInt("max-draws", opt.maxDraws));
  cp::checkGeneratorOptions(opt);
  const fs::path out = *outOpt;
  checkOut(out, args.has("force"));

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<cp::GeneratedWorld> worlds;
  worlds.reserve(static_cast<size_t>(count));
  int64_t draws = 0;
  for (long i = 0; i < count; ++i) {
    worlds.push_back(cp::generateWorld(seed, static_cast<int>(i), opt));
    draws += worlds.back().draws;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::ostringstream manifest;
  manifest << "# Generated worlds\n\nWritten by `chromaplan worlds generate`: " << count << " worlds, seed " << seed
           << ", " << draws << " draws in all (illegal draws are redrawn).\n\nOptions: length " << opt.minLength << ":"
           << opt.maxLength << " m, width " << opt.minWidth << ":" << opt.maxWidth << " m, beacons " << opt.minBeacons
           << ":" << opt.maxBeacons << ", clutter up to " << opt.maxClutter << ", ball probability "
           << opt.ballProbability << ".\n\n| file | draws | what was drawn |\n|---|---|---|\n";
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  const fs::path tmp = parent / ("." + out.filename().string() + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directory(tmp);
  try {
    for (const auto& g : worlds) {
      const std::string file = g.world.name + ".json";
      cp::writeFileAtomic((tmp / file).string(), g.json);
      manifest << "| " << file << " | " << g.draws << " | " << g.world.description << " |\n";
    }
    cp::writeFileAtomic((tmp / kManifest).string(), manifest.str());
    if (fs::exists(out)) {
      const fs::path old = parent / ("." + out.filename().string() + ".old-" + std::to_string(::getpid()));
      fs::rename(out, old);
      fs::rename(tmp, out);
      fs::remove_all(old);
    } else {
      fs::rename(tmp, out);
    }
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  std::cout << "wrote " << count << " worlds to " << out.string() << " (seed " << seed << ", " << draws << " draws, "
            << seconds << " s)\n";
  return cp::cli::kOk;
}

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv,
                     {"count", "seed", "out", "length", "width", "beacons", "clutter", "ball-probability", "max-draws"},
                     {"force"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  if (args.positional().size() != 1 || args.positional()[0] != "generate")
    throw cp::cli::UsageError("expected 'worlds generate' (see chromaplan worlds --help)");
  return generate(args);
}

}  // namespace

CHROMAPLAN_COMMAND("worlds", "generate random legal worlds for the generated-world benchmark", run);
