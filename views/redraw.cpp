#include "chromaplan/views/redraw.hpp"

#include <algorithm>

namespace cp::views {
namespace {
// GL work happens on the GUI thread only.
uint64_t gTextureChanges = 0;
std::vector<unsigned> gChanged;
bool gEveryFrame = false;
}  // namespace

void noteTextureChange(unsigned texture) {
  ++gTextureChanges;
  if (std::find(gChanged.begin(), gChanged.end(), texture) == gChanged.end()) gChanged.push_back(texture);
}

std::vector<unsigned> takeChangedTextures() {
  std::vector<unsigned> out;
  out.swap(gChanged);
  return out;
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
