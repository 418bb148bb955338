// `chromaplan eval`: reproduce the paper's Table 1 over many worlds and trials.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "chromaplan/eval/evaluation.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

constexpr const char* kHelp = R"(usage: chromaplan eval WORLD|DIR... [--trials 10] [--jobs N] [--seed S]
                       [--illumination NAME] [--shard i/N] [--no-localization]
                       [--no-baseline] [--quiet] --json OUT.json --report OUT.md [--force]
       chromaplan eval merge RESULTS.json... --json OUT.json --report OUT.md [--force]

Runs planned learning on each world (a directory means every *.json directly in it)
for --trials trials. Each trial runs with recovery and, unless --no-baseline,
again without it (the paper's behaviour); then drives to six test poses with
the learnt map and with a supervised reference map to measure localization
error, and scores both maps' segmentation against ground truth.

--jobs runs trials in parallel; results do not depend on the job count.
--shard i/N runs every N-th trial starting at i (0-based), for job arrays;
`eval merge` combines shard result files into one table and report.

Exit codes: 0 done, 1 a trial failed to run, 2 bad input or usage.
)";

std::vector<std::string> expandWorlds(const std::vector<std::string>& in) {
  namespace fs = std::filesystem;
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

void checkOut(const std::string& path, bool force) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !force) throw cp::InputError(path + ": exists (use --force to overwrite)");
}

int writeResults(const std::vector<cp::TrialResult>& trials, const cp::EvalOptions& opt, const cp::cli::Args& args) {
  const std::string report = cp::evaluationReport(trials);
  cp::writeFileAtomic(*args.get("json"), cp::trialsToJson(trials, opt).dump(1) + "\n");
  cp::writeFileAtomic(*args.get("report"), report);
  std::cout << report;
  return cp::cli::kOk;
}

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv, {"trials", "jobs", "seed", "illumination", "shard", "json", "report"},
                     {"no-localization", "no-baseline", "force", "quiet"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  if (!args.get("json") || !args.get("report"))
    throw cp::cli::UsageError("--json OUT and --report OUT.md are required");
  checkOut(*args.get("json"), args.has("force"));
  checkOut(*args.get("report"), args.has("force"));
  auto pos = args.positional();
  cp::EvalOptions opt;
  if (!pos.empty() && pos[0] == "merge") {
    std::vector<cp::TrialResult> all;
    for (size_t i = 1; i < pos.size(); ++i) {
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(cp::readFileText(pos[i]));
      } catch (const nlohmann::json::exception& e) {
        throw cp::InputError(pos[i] + ": malformed JSON: " + e.what());
      }
      auto t = cp::trialsFromJson(j, pos[i]);
      // Shards of one sweep share its settings; refuse to merge different sweeps.
      const int tpw = j.value("trials_per_world", 0);
      const uint64_t seed = j.value("base_seed", uint64_t{0});
      if (i == 1) {
        opt.trials = tpw;
        opt.seed = seed;
      } else if (tpw != opt.trials || seed != opt.seed) {
        throw cp::InputError(pos[i] + ": trials_per_world/base_seed (" + std::to_string(tpw) + "/" +
                             std::to_string(seed) + ") differ from " + pos[1] + " (" + std::to_string(opt.trials) +
                             "/" + std::to_string(opt.seed) + "): not shards of one sweep");
      }
      all.insert(all.end(), t.begin(), t.end());
    }
    if (all.empty()) throw cp::cli::UsageError("eval merge needs at least one results file");
    // Same order whatever the shard split: by world path, then trial.
    std::sort(all.begin(), all.end(), [](const cp::TrialResult& a, const cp::TrialResult& b) {
      return std::tie(a.worldPath, a.illumination, a.trial) < std::tie(b.worldPath, b.illumination, b.trial);
    });
    return writeResults(all, opt, args);
  }
  if (pos.empty()) throw cp::cli::UsageError("expected at least one WORLD file or directory");
  opt.trials = static_cast<int>(args.getInt("trials", 10));
  opt.jobs = static_cast<int>(args.getInt("jobs", 1));
  opt.seed = args.getU64("seed", 1);
  opt.illumination = args.getOr("illumination", "");
  opt.measureLocalization = !args.has("no-localization");
  opt.withoutRecovery = !args.has("no-baseline");
  if (opt.trials < 1 || opt.jobs < 1) throw cp::cli::UsageError("--trials and --jobs must be at least 1");
  if (auto s = args.get("shard")) {
    auto slash = s->find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument(*s);
      opt.shardIndex = std::stoi(s->substr(0, slash));
      opt.shardCount = std::stoi(s->substr(slash + 1));
    } catch (const std::exception&) {
      throw cp::cli::UsageError("--shard expects i/N, got '" + *s + "'");
    }
    if (opt.shardCount < 1 || opt.shardIndex < 0 || opt.shardIndex >= opt.shardCount)
      throw cp::cli::UsageError("--shard i/N needs 0 <= i < N");
  }
  const auto worlds = expandWorlds(pos);
  const bool quiet = args.has("quiet");
  auto trials = cp::runEvaluation(worlds, opt, [&](int done, int total) {
    if (!quiet)
      std::cerr << "\reval: " << done << "/" << total << " trials" << (done == total ? "\n" : "") << std::flush;
  });
  return writeResults(trials, opt, args);
}

}  // namespace

CHROMAPLAN_COMMAND("eval", "reproduce the paper's Table 1: success, localization, segmentation", run);
