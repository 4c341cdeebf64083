#pragma once
// libEGL loaded at run time (dlopen + eglGetProcAddress), so binaries never
// link libEGL or libGL and run where neither is installed.
#include <string>

#define EGL_NO_PLATFORM_SPECIFIC_TYPES  // keep Xlib out of eglplatform.h
#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace csg::render::gl {

#define CSG_EGL_CORE(X)                                    \
  X(PFNEGLGETPROCADDRESSPROC, eglGetProcAddress)           \
  X(PFNEGLQUERYSTRINGPROC, eglQueryString)                 \
  X(PFNEGLGETERRORPROC, eglGetError)                       \
  X(PFNEGLINITIALIZEPROC, eglInitialize)                   \
  X(PFNEGLBINDAPIPROC, eglBindAPI)                         \
  X(PFNEGLCHOOSECONFIGPROC, eglChooseConfig)               \
  X(PFNEGLCREATECONTEXTPROC, eglCreateContext)             \
  X(PFNEGLDESTROYCONTEXTPROC, eglDestroyContext)           \
  X(PFNEGLCREATEPBUFFERSURFACEPROC, eglCreatePbufferSurface) \
  X(PFNEGLDESTROYSURFACEPROC, eglDestroySurface)           \
  X(PFNEGLMAKECURRENTPROC, eglMakeCurrent)                 \
  X(PFNEGLGETCURRENTCONTEXTPROC, eglGetCurrentContext)

// Client extensions: null when absent.
#define CSG_EGL_EXT(X)                                         \
  X(PFNEGLGETPLATFORMDISPLAYEXTPROC, eglGetPlatformDisplayEXT) \
  X(PFNEGLQUERYDEVICESEXTPROC, eglQueryDevicesEXT)             \
  X(PFNEGLQUERYDEVICESTRINGEXTPROC, eglQueryDeviceStringEXT)

struct EglLibrary {
  void* handle = nullptr;
  std::string client_extensions;  // eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)
#define CSG_EGL_MEMBER(type, name) type name = nullptr;
  CSG_EGL_CORE(CSG_EGL_MEMBER)
  CSG_EGL_EXT(CSG_EGL_MEMBER)
#undef CSG_EGL_MEMBER
  bool has_client_extension(const char* name) const;
};

// Loads `soname`; false with the reason in `why`. The handle is never closed:
// GL drivers do not survive being unloaded.
bool load_egl_library(EglLibrary& lib, const char* soname, std::string* why);

// The process-wide libEGL.so.1, loaded once; throws GlError when absent.
const EglLibrary& egl_library();

// Whether the space-separated `list` holds `name` exactly.
bool has_extension(const char* list, const char* name);

}  // namespace csg::render::gl
