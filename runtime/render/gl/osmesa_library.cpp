#include "runtime/render/gl/gl_binding.hpp"
#include "runtime/render/gl/osmesa_library.hpp"

#include <dlfcn.h>

#include <mutex>
#include <string>
#include <type_traits>

namespace csg::render::gl {
namespace {

// The versioned name first (no -dev package needed at run time).
constexpr const char* kSonames[] = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"};

bool load(OsmesaLibrary& lib, std::string& why) {
  void* handle = nullptr;
  for (const char* name : kSonames)
    if ((handle = dlopen(name, RTLD_NOW | RTLD_LOCAL)) != nullptr) break;
  if (handle == nullptr) {
    const char* e = dlerror();
    why = std::string("cannot load libOSMesa (tried libOSMesa.so.8, .so.6, .so): ") + (e ? e : "unknown error");
    return false;
  }
  std::string missing;
  const auto sym = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(handle, name));
    if (fn == nullptr) missing += (missing.empty() ? "" : ", ") + std::string(name);
  };
  sym(lib.CreateContextAttribs, "OSMesaCreateContextAttribs");
  sym(lib.DestroyContext, "OSMesaDestroyContext");
  sym(lib.MakeCurrent, "OSMesaMakeCurrent");
  sym(lib.GetProcAddress, "OSMesaGetProcAddress");
  if (!missing.empty()) {
    why = "libOSMesa lacks " + missing;
    return false;
  }
  return true;
}

}  // namespace

const OsmesaLibrary& osmesa_library() {
  static OsmesaLibrary lib;
  static std::string why;
  static std::once_flag once;
  static bool ok = false;
  std::call_once(once, [] { ok = load(lib, why); });
  if (!ok) throw GlError(why);
  return lib;
}

}  // namespace csg::render::gl
