#include "runtime/render/gl/egl_library.hpp"

#include <dlfcn.h>

#include <cstring>
#include <mutex>

#include "runtime/render/gl/gl_context.hpp"

namespace csg::render::gl {

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool starts = p == list || p[-1] == ' ';
    if (starts && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

bool EglLibrary::has_client_extension(const char* name) const {
  return has_extension(client_extensions.c_str(), name);
}

bool load_egl_library(EglLibrary& lib, const char* soname, std::string* why) {
  lib = EglLibrary{};
  lib.handle = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (lib.handle == nullptr) {
    const char* e = dlerror();
    if (why) *why = std::string("cannot load ") + soname + ": " + (e ? e : "unknown error");
    return false;
  }
  std::string missing;
#define CSG_EGL_LOAD(type, name)                               \
  lib.name = reinterpret_cast<type>(dlsym(lib.handle, #name)); \
  if (lib.name == nullptr) missing += (missing.empty() ? "" : ", ") + std::string(#name);
  CSG_EGL_CORE(CSG_EGL_LOAD)
#undef CSG_EGL_LOAD
  if (!missing.empty()) {
    if (why) *why = std::string(soname) + " lacks " + missing;
    return false;
  }
  const char* ext = lib.eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  lib.client_extensions = ext ? ext : "";
#define CSG_EGL_LOAD_EXT(type, name) lib.name = reinterpret_cast<type>(lib.eglGetProcAddress(#name));
  CSG_EGL_EXT(CSG_EGL_LOAD_EXT)
#undef CSG_EGL_LOAD_EXT
  return true;
}

const EglLibrary& egl_library() {
  static EglLibrary lib;
  static std::string why;
  static std::once_flag once;
  static bool ok = false;
  std::call_once(once, [] { ok = load_egl_library(lib, "libEGL.so.1", &why); });
  if (!ok) throw GlError(why);
  return lib;
}

}  // namespace csg::render::gl
