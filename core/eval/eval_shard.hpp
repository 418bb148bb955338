// Splitting one evaluation sweep over many processes (a Slurm job array, say)
// and merging the parts back into exactly the single run's results.
//
// The split: a sweep's trials are numbered in the order one process runs them,
// g = w * trials + t for world w (in the order given, directories expanded) and
// trial t. Shard i of N runs the trials with g mod N == i. Round robin keeps the
// shards within one trial of each other and mixes the worlds, so a slow world
// does not land on one shard. A trial's result depends only on its seed, which
// depends on the base seed, the world's name and t (trialSeed), never on the
// shard, so every split gives the same trials.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "chromaplan/eval/evaluation.hpp"

namespace cp {

struct ShardSpec {
  int index = 0, count = 1;
};

// "i/N" with 0 <= i < N; anything else throws InputError quoting the text.
ShardSpec parseShard(const std::string& text);

// The (world, trial) pairs of `shard`, in run order.
struct TrialSlot {
  int world = 0, trial = 0;
};
std::vector<TrialSlot> shardSlots(int worldCount, int trialsPerWorld, ShardSpec shard);

// A shard's results file: the single run's format plus a "sweep" object (the
// world list and the settings every shard must share) that `mergeShards`
// checks. Without sharding (0/1) this is exactly trialsToJson.
nlohmann::json shardResultsToJson(const std::vector<TrialResult>& trials, const EvalOptions& opt,
                                  const std::vector<std::string>& worldPaths);

struct ShardFile {
  std::string path;  // for messages
  nlohmann::json json;
};
struct MergedResults {
  std::vector<TrialResult> trials;  // in single-run order
  EvalOptions options;              // trials per world and base seed of the sweep; shard 0/1
};
// Combines the N shard files of one sweep, given in any order, into the results
// a single run writes. Throws InputError naming the file when a file is not a
// shard of the same sweep as the first, a shard is missing or given twice, or
// a shard's trials are not the ones its index selects. Wall times are kept
// as each shard measured them.
MergedResults mergeShards(const std::vector<ShardFile>& files);

}  // namespace cp
