// Random legal soccer worlds for the generated-world benchmark
// (`chromaplan worlds generate`). Each world is drawn from the distributions
// in docs/world-format.md ("Generated worlds"), checked by the loader and the
// paper's constraint check, and redrawn while illegal. World i of seed S is
// the same whatever the count, so a set can be extended or sharded.
#pragma once

#include <cstdint>
#include <string>

#include "chromaplan/world/world.hpp"

namespace cp {

struct WorldGeneratorOptions {
  double minLength = 4.4, maxLength = 9.0;  // playing area, metres
  double minWidth = 2.9, maxWidth = 6.0;
  int minBeacons = 2, maxBeacons = 6;
  int maxClutter = 10;
  double ballProbability = 0.25;  // an orange ball on the field, learnt as a sixth color
  int maxDraws = 500;             // per world, before the distribution is called impossible
};

struct GeneratedWorld {
  World world;
  std::string json;  // what `worlds generate` writes (the loader read back exactly this)
  int draws = 0;     // how many draws it took to get a legal world
};

// Throws InputError if the options are inconsistent, or if no legal world came
// out of maxDraws draws (the message counts the draws and why they failed).
GeneratedWorld generateWorld(uint64_t seed, int index, const WorldGeneratorOptions& opt = {});

// Checks the options alone (ranges and order); throws InputError naming the option.
void checkGeneratorOptions(const WorldGeneratorOptions& opt);

}  // namespace cp
