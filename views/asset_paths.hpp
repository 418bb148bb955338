// Where the GUI finds its data (assets/ and worlds/), for a binary run from its build
// tree and for one installed by `cmake --install`.
#pragma once

#include <string>

namespace cp::views {

// The directory holding assets/ and worlds/: <prefix>/share/chromaplan when the running
// executable sits in <prefix>/bin next to an installed tree (found from /proc/self/exe),
// else the source tree this binary was built from. The installed tree wins, so an
// installed binary never reads a checkout that happens to still exist.
const std::string& dataDir();
// dataDir()/assets/rel if that file exists, else "".
std::string assetPath(const std::string& rel);
// The UI font (a TTF) found at build time, if it is still there; "" means ImGui's
// built-in bitmap font. See views.cmake for why the system file is used in place.
std::string uiFontPath();

}  // namespace cp::views
