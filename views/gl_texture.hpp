// One GL texture name the Workbench re-uploads CPU images into (camera frame, map
// slice). Needs a current GL context for upload() and destruction, nothing else.
#pragma once

#include <cstdint>

namespace cp::views {

class GlTexture {
 public:
  GlTexture() = default;
  ~GlTexture();
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;

  // RGBA8, tightly packed, w x h; nearest filtering; clampToEdge also clamps s and t.
  // Returns the texture name.
  unsigned int upload(const uint8_t* rgba, int w, int h, bool clampToEdge);
  unsigned int id() const { return id_; }

 private:
  unsigned int id_ = 0;
};

}  // namespace cp::views
