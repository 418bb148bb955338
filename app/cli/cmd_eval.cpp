// `chromaplan eval`: reproduce the paper's Table 1 over many worlds and trials.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "chromaplan/color/file_io.hpp"
#include "chromaplan/eval/eval_plots.hpp"
#include "chromaplan/eval/eval_shard.hpp"
#include "chromaplan/eval/evaluation.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/world_io.hpp"
#include "cli/command.hpp"
#include "cli/light_options.hpp"
#include "cli/model_options.hpp"
#include "common/args.hpp"

namespace {

constexpr const char* kHelp = R"(usage: chromaplan eval WORLD|DIR... [--trials 10] [--jobs N] [--seed S]
                       [--illumination NAME] [--illumination-change T:NAME[:RAMP]]...
                       [--watch SECONDS] [--shard i/N] [--no-localization]
                       [--no-baseline] [--color-refinement] [--unknown-start]
                       [--no-background-model] [--chroma-floor] [--quiet]
                       --json OUT.json [--report OUT.md] [--force]
       chromaplan eval merge SHARD.json... --json OUT.json [--report OUT.md] [--force]

Runs planned learning on each world (a directory means every *.json directly in it)
for --trials trials. Each trial runs with recovery and, unless --no-baseline,
again without it (the paper's behaviour); then drives to six test poses with
the learnt map and with two reference maps built from ground truth of other
views (HLabel, a lookup table like the paper's hand-labelled map, and a
Gaussian fit) to measure localization error, and scores every map per color
against ground truth on the drive and on views of every landmark. A trial
succeeds only if the run certified itself and every learnt color reaches 80%
recall and precision over at least 500 scored pixels (--no-localization: not
scored, so no trial counts as a checked success). The report also gives the
failure categories and the honesty checks (true pose off the carpet, body
overlapping something solid).

--color-refinement refines learnt colors from known regions seen later at a
well-localized pose (beyond the paper; see `chromaplan learn --help`).
--no-background-model: the paper's map, without the background model (beyond the
paper and on by default: the learnt map leaves unknown the cells that the background
claims; see `chromaplan learn --help`). --background-model is still accepted.
--chroma-floor: the learnt colors' variance is floored at 16 (sd 4) in every channel
(beyond the paper, off by default; see `chromaplan learn --help`).
--unknown-start: the planner is not told the start (beyond the paper, see
`chromaplan learn --help`); each trial's robot is put at a legal pose drawn
uniformly over the carpet from the trial's seed. Every world needs a carpet and
field lines, of any colors (checked before the first trial, else exit 2). The report
gets an "Unknown start" section: time to the first confident fix, wrong-mode
rates, mode switches and wrong colors kept.
--illumination-change T:NAME[:RAMP] (repeatable, in time order) changes the light
of every trial at robot time T to the world's preset NAME, over RAMP seconds
(default 0: a step), in place of each world's "illumination_schedule". The maps
are then scored under the final light (HLabel included: its views are rendered
under it), and the report's "Changes of light" section gives per configuration
the share of trials whose change was detected, the median detection delay and
relearning time, the share with every color relearnt and valid and the gap to
HLabel. The planner watches after learning for --watch seconds (default: with a
change, until 30 s after the last one ends; without, 0); with --watch and no
change the section counts false alarms (trials that relearnt anyway).

--jobs runs trials in parallel; results do not depend on the job count.
--shard i/N runs only trial t of world w (in the order given) when
(w * trials + t) mod N == i, for job arrays; its OUT.json is a partial result.
`eval merge` combines the N partial results of one sweep (in any order) into
the results and report one unsharded run writes (wall times aside).
The report is printed to stdout and, with --report, written to OUT.md with three
plots beside it, embedded in it: OUT_success.png (success per world),
OUT_localization.png (position error at the test poses, learnt map against
HLabel) and OUT_segmentation_gap.png (HLabel minus learnt accuracy per trial).
Output paths are checked before the first trial. Progress lines on stderr give
an ETA (--quiet: none).

Exit codes: 0 done, 1 a trial failed to run, 2 bad input or usage.
)";

namespace fs = std::filesystem;

std::vector<std::string> expandWorlds(const std::vector<std::string>& in) {
  std::vector<std::string> out;
  for (const auto& p : in) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> files;
      for (const auto& e : fs::directory_iterator(p))
        if (e.path().extension() == ".json") files.push_back(e.path().string());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw cp::InputError(p + ": directory holds no *.json world files");
      out.insert(out.end(), files.begin(), files.end());
    } else {
      out.push_back(p);
    }
  }
  return out;
}

// Every output is checked before the first trial: a sweep of hours must not
// fail at its end for a missing directory.
void checkWritable(const std::string& path, bool force) {
  cp::color::checkOutputPath(path, force);
  const fs::path parent = fs::path(path).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();
  if (::access(dir.c_str(), W_OK) != 0) throw cp::InputError(path + ": output directory " + dir + " is not writable");
}

// "1h02m", "3m05s", "42s".
std::string duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

// "eval: 3/150 trials, 2m05s elapsed, ETA 1h41m" from the mean time per finished
// trial. On a terminal the line is rewritten in place; in a log (a batch job's
// output) each update is its own line.
class Progress {
 public:
  void operator()(int done, int total) const {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::cerr << (tty_ ? "\r" : "") << "eval: " << done << "/" << total << " trials, " << duration(elapsed)
              << " elapsed";
    if (done < total) std::cerr << ", ETA " << duration(elapsed / done * (total - done)) << (tty_ ? "   " : "");
    std::cerr << (done == total || !tty_ ? "\n" : "") << std::flush;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool tty_ = ::isatty(STDERR_FILENO) != 0;
};

int writeResults(const nlohmann::json& json, const std::vector<cp::TrialResult>& trials, const cp::EvalOptions& opt,
                 const cp::cli::Args& args) {
  const std::string report = cp::evaluationReport(trials, opt);
  cp::writeFileAtomic(*args.get("json"), json.dump(1) + "\n");
  // The plots go next to the Markdown and are embedded in it (not in stdout's copy).
  if (auto md = args.get("report")) cp::writeFileAtomic(*md, report + cp::writeEvalPlots(trials, *md));
  std::cout << report;
  return cp::cli::kOk;
}

int merge(const std::vector<std::string>& files, const cp::cli::Args& args) {
  if (files.empty()) throw cp::cli::UsageError("eval merge needs the shard result files");
  std::vector<cp::ShardFile> parts;
  for (const auto& path : files) {
    cp::ShardFile part{path, {}};
    try {
      part.json = nlohmann::json::parse(cp::readFileText(path));
    } catch (const nlohmann::json::exception& e) {
      throw cp::InputError(path + ": malformed JSON: " + e.what());
    }
    parts.push_back(std::move(part));
  }
  const cp::MergedResults m = cp::mergeShards(parts);
  return writeResults(cp::trialsToJson(m.trials, m.options), m.trials, m.options, args);
}

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(
      argv, {"trials", "jobs", "seed", "illumination", "shard", "json", "report", "illumination-change", "watch"},
      {"no-localization", "no-baseline", "force", "quiet", "color-refinement", "unknown-start", "background-model",
       "no-background-model", "chroma-floor"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  if (!args.get("json")) throw cp::cli::UsageError("--json OUT.json is required");
  checkWritable(*args.get("json"), args.has("force"));
  if (auto md = args.get("report")) {
    checkWritable(*md, args.has("force"));
    for (const std::string& plot : cp::evalPlotPaths(*md)) checkWritable(plot, args.has("force"));
  }
  auto pos = args.positional();
  if (!pos.empty() && pos[0] == "merge") return merge({pos.begin() + 1, pos.end()}, args);
  if (pos.empty()) throw cp::cli::UsageError("expected at least one WORLD file or directory");
  cp::EvalOptions opt;
  opt.trials = static_cast<int>(args.getInt("trials", 10));
  opt.jobs = static_cast<int>(args.getInt("jobs", 1));
  opt.seed = args.getU64("seed", 1);
  opt.illumination = args.getOr("illumination", "");
  opt.measureLocalization = !args.has("no-localization");
  opt.withoutRecovery = !args.has("no-baseline");
  opt.run.planner.refine = args.has("color-refinement");
  opt.run.planner.backgroundModel = cp::cli::backgroundModelOption(args);
  if (args.has("chroma-floor")) opt.run.planner.varianceFloor = cp::PlannerOptions::kChromaVarianceFloor;
  if (opt.trials < 1 || opt.jobs < 1) throw cp::cli::UsageError("--trials and --jobs must be at least 1");
  if (auto s = args.get("shard")) {
    const cp::ShardSpec shard = cp::parseShard(*s);
    opt.shardIndex = shard.index;
    opt.shardCount = shard.count;
  }
  const auto worlds = expandWorlds(pos);
  opt.unknownStart = args.has("unknown-start");
  if (opt.unknownStart)
    for (const auto& w : worlds) {
      const std::string problem = cp::Planner::unknownStartProblem(cp::loadWorld(w));
      if (!problem.empty()) throw cp::InputError(w + ": --unknown-start: " + problem);
    }
  opt.watchTime = cp::cli::watchSeconds(args);
  if (args.has("illumination-change")) {
    // Checked against every world before the first trial (runEvaluation loads them again).
    std::vector<cp::World> loaded;
    for (const auto& w : worlds) loaded.push_back(cp::loadWorld(w));
    std::vector<const cp::World*> ptrs;
    for (const auto& w : loaded) ptrs.push_back(&w);
    opt.illuminationChanges = cp::cli::illuminationChanges(args, ptrs);
  }
  const Progress progress;
  auto trials = cp::runEvaluation(worlds, opt, [&](int done, int total) {
    if (!args.has("quiet")) progress(done, total);
  });
  return writeResults(cp::shardResultsToJson(trials, opt, worlds), trials, opt, args);
}

}  // namespace

CHROMAPLAN_COMMAND("eval", "reproduce the paper's Table 1: success, localization, segmentation", run);
