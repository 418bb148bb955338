#include "chromaplan/views/redraw.hpp"

namespace cp::views {
namespace {
// GL work happens on the GUI thread only.
uint64_t gTextureChanges = 0;
bool gEveryFrame = false;
}  // namespace

void noteTextureChange() {
  ++gTextureChanges;
}

uint64_t textureChanges() {
  return gTextureChanges;
}

void setDrawEveryFrame(bool on) {
  gEveryFrame = on;
}

bool drawEveryFrame() {
  return gEveryFrame;
}

}  // namespace cp::views
