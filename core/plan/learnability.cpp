#include "chromaplan/plan/learnability.hpp"

#include <cmath>

namespace cp {

bool regionLearnable(const World& world, const std::vector<PlacedRegion>& regions, int ri, int colorIndex,
                     const std::vector<bool>& known) {
  const PlacedRegion& r = regions[ri];
  if (r.colorIndex != colorIndex) return false;
  const WorldObject& o = world.objects[r.objectIndex];
  if (!o.labelled()) return false;
  for (const auto& reg : o.regions)
    if (reg.colorIndex != colorIndex && !known[reg.colorIndex]) return false;
  if (o.kind == ObjectKind::Line || o.kind == ObjectKind::Border) {
    for (const auto& obj : world.objects)
      if (obj.kind == ObjectKind::Carpet)
        for (const auto& reg : obj.regions)
          if (reg.colorIndex != colorIndex && !known[reg.colorIndex]) return false;
  }
  const bool flat = std::abs(r.normal.z()) > 0.7;
  if (flat && o.kind != ObjectKind::Carpet && r.center.z() < 0.05) return false;
  return true;
}

}  // namespace cp
