#include "chromaplan/eval/eval_shard.hpp"

#include <algorithm>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/illumination_schedule.hpp"

namespace cp {

namespace {

// A whole number in [0, INT_MAX] written with digits only ("+1", " 1", "1e2" are not).
bool parseCount(const std::string& s, int& out) {
  if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  out = std::stoi(s);
  return true;
}

nlohmann::json sweepJson(const EvalOptions& opt, const std::vector<std::string>& worldPaths) {
  return {
      {"worlds", worldPaths},
      {"illumination", opt.illumination},
      {"illumination_changes", opt.illuminationChanges ? scheduleToJson(*opt.illuminationChanges) : nlohmann::json()},
      {"watch_s", opt.watchTime ? nlohmann::json(*opt.watchTime) : nlohmann::json()},
      {"baseline", opt.withoutRecovery},
      {"localization", opt.measureLocalization}};
}

// What a results file says about the sweep it belongs to.
struct Header {
  int trialsPerWorld = 0;
  uint64_t baseSeed = 0;
  ShardSpec shard;
  const nlohmann::json* sweep = nullptr;  // into the file's JSON; null without --shard
};

Header readHeader(const ShardFile& f) {
  Header h;
  try {
    h.trialsPerWorld = f.json.at("trials_per_world").get<int>();
    h.baseSeed = f.json.at("base_seed").get<uint64_t>();
    const auto& s = f.json.at("shard");
    if (!s.is_array() || s.size() != 2) throw InputError(f.path + ": $.shard: expected [i, N]");
    h.shard = {s[0].get<int>(), s[1].get<int>()};
    if (f.json.contains("sweep")) h.sweep = &f.json["sweep"];
  } catch (const nlohmann::json::exception& e) {
    throw InputError(f.path + ": " + e.what());
  }
  if (h.trialsPerWorld < 1) throw InputError(f.path + ": $.trials_per_world: must be at least 1");
  if (h.shard.count < 1 || h.shard.index < 0 || h.shard.index >= h.shard.count)
    throw InputError(f.path + ": $.shard: needs 0 <= i < N");
  if (h.shard.count > 1 &&
      (!h.sweep || !h.sweep->is_object() || !h.sweep->contains("worlds") || !(*h.sweep)["worlds"].is_array()))
    throw InputError(f.path + ": $.sweep.worlds: missing (a shard file is written by eval --shard)");
  return h;
}

std::string shardName(ShardSpec s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

}  // namespace

ShardSpec parseShard(const std::string& text) {
  const auto slash = text.find('/');
  ShardSpec s;
  if (slash == std::string::npos || !parseCount(text.substr(0, slash), s.index) ||
      !parseCount(text.substr(slash + 1), s.count) || s.count < 1 || s.index >= s.count)
    throw InputError("shard '" + text + "': expected i/N with 0 <= i < N");
  return s;
}

std::vector<TrialSlot> shardSlots(int worldCount, int trialsPerWorld, ShardSpec shard) {
  std::vector<TrialSlot> out;
  for (int w = 0, g = 0; w < worldCount; ++w)
    for (int t = 0; t < trialsPerWorld; ++t, ++g)
      if (g % shard.count == shard.index) out.push_back({w, t});
  return out;
}

nlohmann::json shardResultsToJson(const std::vector<TrialResult>& trials, const EvalOptions& opt,
                                  const std::vector<std::string>& worldPaths) {
  nlohmann::json j = trialsToJson(trials, opt);
  if (opt.shardCount > 1) j["sweep"] = sweepJson(opt, worldPaths);
  return j;
}

MergedResults mergeShards(const std::vector<ShardFile>& files) {
  if (files.empty()) throw InputError("eval merge: no results files given");
  const Header first = readHeader(files[0]);
  MergedResults m;
  m.options.trials = first.trialsPerWorld;
  m.options.seed = first.baseSeed;
  if (first.shard.count == 1) {
    // A whole sweep in one file: merging it rewrites its results and report.
    if (files.size() > 1)
      throw InputError(files[0].path + ": holds a whole sweep (shard 0/1); it cannot be merged with other files");
    m.trials = trialsFromJson(files[0].json, files[0].path);
    return m;
  }
  const nlohmann::json& sweep = *first.sweep;
  std::vector<std::string> worlds;
  try {
    worlds = sweep.at("worlds").get<std::vector<std::string>>();
    m.options.illumination = sweep.value("illumination", "");
    if (sweep.contains("illumination_changes") && !sweep["illumination_changes"].is_null())
      m.options.illuminationChanges = scheduleFromJson(sweep["illumination_changes"]);
    if (sweep.contains("watch_s") && !sweep["watch_s"].is_null()) m.options.watchTime = sweep["watch_s"].get<double>();
    m.options.withoutRecovery = sweep.value("baseline", true);
    m.options.measureLocalization = sweep.value("localization", true);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(files[0].path + ": $.sweep: " + e.what());
  }

  const int count = first.shard.count;
  std::vector<const ShardFile*> byIndex(count, nullptr);
  std::vector<TrialResult> all(worlds.size() * first.trialsPerWorld);
  for (const ShardFile& f : files) {
    const Header h = readHeader(f);
    if (h.shard.count != count || h.trialsPerWorld != first.trialsPerWorld || h.baseSeed != first.baseSeed ||
        *h.sweep != sweep)
      throw InputError(f.path + ": shard " + shardName(h.shard) + " of another sweep than " + files[0].path +
                       " (shard count, trials per world, base seed, worlds and settings must all match)");
    if (byIndex[h.shard.index])
      throw InputError(f.path + ": shard " + shardName(h.shard) + " is also given as " + byIndex[h.shard.index]->path);
    byIndex[h.shard.index] = &f;
    const std::vector<TrialResult> trials = trialsFromJson(f.json, f.path);
    const std::vector<TrialSlot> slots = shardSlots(static_cast<int>(worlds.size()), first.trialsPerWorld, h.shard);
    if (trials.size() != slots.size())
      throw InputError(f.path + ": shard " + shardName(h.shard) + " holds " + std::to_string(trials.size()) +
                       " trials, the sweep gives it " + std::to_string(slots.size()));
    for (size_t k = 0; k < slots.size(); ++k) {
      const TrialSlot& s = slots[k];
      if (trials[k].worldPath != worlds[s.world] || trials[k].trial != s.trial)
        throw InputError(f.path + ": results[" + std::to_string(k) + "]: expected trial " + std::to_string(s.trial) +
                         " of " + worlds[s.world] + ", found trial " + std::to_string(trials[k].trial) + " of " +
                         trials[k].worldPath);
      all[static_cast<size_t>(s.world) * first.trialsPerWorld + s.trial] = trials[k];
    }
  }
  std::string missing;
  for (int i = 0; i < count; ++i)
    if (!byIndex[i]) missing += (missing.empty() ? "" : ", ") + shardName({i, count});
  if (!missing.empty()) throw InputError("eval merge: shard(s) " + missing + " missing");
  m.trials = std::move(all);
  return m;
}

}  // namespace cp
