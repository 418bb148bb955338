// glX overrides for running VTK under OSMesa. COMPILED ONLY INTO chromaplan-snapshot.
//
// Why: Debian's VTK 9.1 is built for X11/GLX only. Its GLEW (system libGLEW 2.2)
// fetches every GL entry point with glXGetProcAddressARB and, during glewInit,
// asks glXGetCurrentDisplay / glXQueryVersion / glXGetClientString about the GLX
// connection. Under OSMesa there is no X server and no GLX context, so libGL's
// real glX functions return null and VTK logs "GLEW could not be initialized"
// (the render is empty). Defining these functions in the executable (exported,
// see ENABLE_EXPORTS in app/gui/CMakeLists.txt) makes the dynamic linker bind
// GLEW's references to them instead of to libGL:
//   glXGetProcAddress[ARB] -> OSMesaGetProcAddress for gl* names, the overrides
//                             below for glX* names (GLEW looks those up too)
//   glXGetCurrentDisplay   -> a non-null dummy (GLEW only checks for null)
//   glXQueryVersion        -> GLX 1.4
//   glXGetClientString     -> "" (no GLX extensions)
//
// Why only here: in any process that renders through a real GPU driver (the
// windowed chromaplan-gui), these overrides would hijack libGL's GLX and break
// it. So they must never be linked into chromaplan-gui or into a library.
#include <GL/osmesa.h>

#include <cstring>

extern "C" {

using GlxProc = void (*)();

void* glXGetCurrentDisplay();
int glXQueryVersion(void* display, int* major, int* minor);
const char* glXGetClientString(void* display, int name);
GlxProc glXGetProcAddressARB(const unsigned char* name);

__attribute__((visibility("default"))) void* glXGetCurrentDisplay() {
  static char dummyDisplay[64];
  return dummyDisplay;
}

__attribute__((visibility("default"))) int glXQueryVersion(void* /*display*/, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}

__attribute__((visibility("default"))) const char* glXGetClientString(void* /*display*/, int /*name*/) {
  return "";
}

// GLEW also looks the glX functions themselves up through glXGetProcAddressARB
// (glxewInit calls the *looked-up* glXGetCurrentDisplay), so glX names must
// resolve to the overrides above; OSMesa knows only gl* names.
__attribute__((visibility("default"))) GlxProc glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (std::strncmp(n, "glX", 3) == 0) {
    if (std::strcmp(n, "glXGetCurrentDisplay") == 0) return reinterpret_cast<GlxProc>(&glXGetCurrentDisplay);
    if (std::strcmp(n, "glXQueryVersion") == 0) return reinterpret_cast<GlxProc>(&glXQueryVersion);
    if (std::strcmp(n, "glXGetClientString") == 0) return reinterpret_cast<GlxProc>(&glXGetClientString);
    if (std::strcmp(n, "glXGetProcAddress") == 0 || std::strcmp(n, "glXGetProcAddressARB") == 0)
      return reinterpret_cast<GlxProc>(&glXGetProcAddressARB);
    return nullptr;  // no other GLX: GLEW marks those extensions unsupported
  }
  return reinterpret_cast<GlxProc>(OSMesaGetProcAddress(n));
}

__attribute__((visibility("default"))) GlxProc glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}

}  // extern "C"
