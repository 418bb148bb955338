// The floor and line colors of a field, from the world model's carpet and field lines rather
// than from color names: line and carpet-edge detection, the line distance field and the
// unknown-start bootstrap (issue 13) work on any field whose carpet and lines are modelled.
// Every bundled and generated field has a "green" carpet and "white" lines, so nothing changes
// there. A world without both (a room without lines) keeps the names "green" / "white" (-1 when
// absent), as before.
#pragma once

#include "chromaplan/world/world.hpp"

namespace cp {

struct FieldColors {
  int floor = -1, line = -1;  // palette indices
};

inline FieldColors fieldColors(const World& world) {
  int floor = -1, line = -1;
  for (const auto& o : world.objects) {
    if (o.regions.empty()) continue;
    if (o.kind == ObjectKind::Carpet && floor < 0) floor = o.regions.front().colorIndex;
    if (o.kind == ObjectKind::Line && line < 0) line = o.regions.front().colorIndex;
  }
  if (floor >= 0 && line >= 0) return {floor, line};
  return {world.colorIndex("green"), world.colorIndex("white")};
}

}  // namespace cp
