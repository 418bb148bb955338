// Drawing on demand, the frame-level half (VtkTextureView is the view-level half): a frame
// whose ImGui draw data and textures are the same as the last one shown is not drawn or
// presented again (ImGuiSession::endFrame). Draw data cannot show that a texture got new
// pixels under the same name, so every texture upload and VTK render counts itself here,
// naming the texture (a frame that is drawn redraws where that texture is shown).
#pragma once

#include <cstdint>
#include <vector>

namespace cp::views {

void noteTextureChange(unsigned texture);
uint64_t textureChanges();
// The textures changed since the last call (each once).
std::vector<unsigned> takeChangedTextures();

// Process-wide: render every VTK view and draw every frame, as before drawing on demand
// (--benchmark-frames measures both; the script's render-every-frame).
void setDrawEveryFrame(bool on);
bool drawEveryFrame();

}  // namespace cp::views
