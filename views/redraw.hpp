// Drawing on demand, the frame-level half (VtkTextureView is the view-level half): a frame
// whose ImGui draw data and textures are the same as the last one shown is not drawn or
// presented again (ImGuiSession::endFrame). Draw data cannot show that a texture got new
// pixels under the same name, so every texture upload and VTK render counts itself here.
#pragma once

#include <cstdint>

namespace cp::views {

void noteTextureChange();
uint64_t textureChanges();

// Process-wide: render every VTK view and draw every frame, as before drawing on demand
// (--benchmark-frames measures both; the script's render-every-frame).
void setDrawEveryFrame(bool on);
bool drawEveryFrame();

}  // namespace cp::views
