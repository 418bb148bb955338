#include "chromaplan/run/light_change.hpp"

namespace cp {

std::vector<LightChangeOutcome> matchLightChanges(const std::vector<double>& changes,
                                                  const std::vector<RelearnEpisode>& relearns) {
  std::vector<LightChangeOutcome> out;
  for (size_t i = 0; i < changes.size(); ++i) {
    LightChangeOutcome o;
    o.changeAt = changes[i];
    const double next = i + 1 < changes.size() ? changes[i + 1] : 1e300;
    for (size_t k = 0; k < relearns.size(); ++k) {
      const RelearnEpisode& e = relearns[k];
      if (e.detectedAt < o.changeAt || e.detectedAt >= next) continue;
      o.episode = static_cast<int>(k);
      o.detectionDelay = e.detectedAt - o.changeAt;
      if (e.relearntAt >= 0) o.relearnTime = e.relearntAt - e.detectedAt;
      o.relearnt = e.relearntAt >= 0 && e.failed.empty();
      break;
    }
    out.push_back(o);
  }
  return out;
}

int falseAlarms(const std::vector<double>& changes, const std::vector<RelearnEpisode>& relearns) {
  int answered = 0;
  for (const auto& o : matchLightChanges(changes, relearns)) answered += o.episode >= 0;
  return static_cast<int>(relearns.size()) - answered;
}

}  // namespace cp
