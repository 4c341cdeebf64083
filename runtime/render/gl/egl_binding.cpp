#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "runtime/render/gl/egl_library.hpp"
#include "runtime/render/gl/gl_binding.hpp"

namespace csg::render::gl {
namespace {

std::string egl_error(const EglLibrary& egl) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "EGL error 0x%04x", static_cast<unsigned>(egl.eglGetError()));
  return buf;
}

GlProc egl_proc(const char* name) { return egl_library().eglGetProcAddress(name); }

class EglBinding final : public GlBinding {
 public:
  EglBinding(EGLDisplay dpy, std::string route) : egl_(egl_library()), dpy_(dpy), route_(std::move(route)) {}
  // No eglTerminate: a platform display is one per device and process,
  // shared with every other live context on it.
  ~EglBinding() override {
    if (ctx_ != EGL_NO_CONTEXT) {
      if (egl_.eglGetCurrentContext() == ctx_)
        egl_.eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      egl_.eglDestroyContext(dpy_, ctx_);
    }
    if (surface_ != EGL_NO_SURFACE) egl_.eglDestroySurface(dpy_, surface_);
  }
  EglBinding(const EglBinding&) = delete;
  EglBinding& operator=(const EglBinding&) = delete;

  void create();  // throws GlError; the destructor cleans up a partial one

  void make_current() override {
    // Release first: EGL skips rebinding the context it believes current,
    // though OSMesa may have bound its own since (seen on glvnd + Mesa 22.3).
    if (egl_.eglGetCurrentContext() == ctx_)
      egl_.eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (!egl_.eglMakeCurrent(dpy_, surface_, surface_, ctx_))
      throw GlError(route_ + ": eglMakeCurrent failed (" + egl_error(egl_) + ")");
  }
  GlProcLoader loader() const override { return egl_proc; }
  GlApi api() const override { return GlApi::Egl; }
  std::string route() const override { return route_; }

 private:
  const EglLibrary& egl_;
  EGLDisplay dpy_;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  std::string route_;
};

void EglBinding::create() {
  if (dpy_ == EGL_NO_DISPLAY) throw GlError(route_ + ": no display (" + egl_error(egl_) + ")");
  EGLint major = 0, minor = 0;
  if (!egl_.eglInitialize(dpy_, &major, &minor))
    throw GlError(route_ + ": eglInitialize failed (" + egl_error(egl_) + ")");
  if (const char* vendor = egl_.eglQueryString(dpy_, EGL_VENDOR)) route_ += std::string(" (") + vendor + ")";
  const char* ext = egl_.eglQueryString(dpy_, EGL_EXTENSIONS);
  const bool surfaceless = has_extension(ext, "EGL_KHR_surfaceless_context");
  const bool no_config = surfaceless && has_extension(ext, "EGL_KHR_no_config_context");
  if (!egl_.eglBindAPI(EGL_OPENGL_API)) throw GlError(route_ + ": desktop OpenGL is not offered (eglBindAPI)");

  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!no_config) {
    const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                           EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLint n = 0;
    if (!egl_.eglChooseConfig(dpy_, want, &config, 1, &n) || n < 1)
      throw GlError(route_ + ": no pbuffer config for desktop OpenGL");
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  ctx_ = egl_.eglCreateContext(dpy_, config, EGL_NO_CONTEXT, attribs);
  if (ctx_ == EGL_NO_CONTEXT)
    throw GlError(route_ + ": could not create a GL 4.5 core context (" + egl_error(egl_) + ")");
  if (!surfaceless) {  // draws go to an FBO; the pbuffer only makes the context current
    const EGLint size[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface_ = egl_.eglCreatePbufferSurface(dpy_, config, size);
    if (surface_ == EGL_NO_SURFACE) throw GlError(route_ + ": no 1x1 pbuffer (" + egl_error(egl_) + ")");
  }
  make_current();
}

std::unique_ptr<GlBinding> make_binding(EGLDisplay dpy, std::string route) {
  auto b = std::make_unique<EglBinding>(dpy, std::move(route));
  b->create();
  return b;
}

struct Device {
  EGLDeviceEXT dev;
  std::string name;
  bool software;
};

std::vector<Device> list_devices(const EglLibrary& egl) {
  if (!egl.eglQueryDevicesEXT || !egl.eglQueryDeviceStringEXT || !egl.eglGetPlatformDisplayEXT ||
      !egl.has_client_extension("EGL_EXT_platform_device"))
    throw GlError("EGL device platform unavailable: libEGL lacks EGL_EXT_device_enumeration or "
                  "EGL_EXT_platform_device");
  EGLDeviceEXT devs[16];
  EGLint n = 0;
  if (!egl.eglQueryDevicesEXT(16, devs, &n) || n < 1) throw GlError("EGL device platform: no devices");
  std::vector<Device> out;
  for (EGLint k = 0; k < n; ++k) {
    EGLDeviceEXT d = devs[k];
    const char* ext = egl.eglQueryDeviceStringEXT(d, EGL_EXTENSIONS);
    const char* drm = has_extension(ext, "EGL_EXT_device_drm") ? egl.eglQueryDeviceStringEXT(d, EGL_DRM_DEVICE_FILE_EXT)
                                                                : nullptr;
    const bool software = has_extension(ext, "EGL_MESA_device_software");
    std::string name = drm ? drm : software ? "software" : "#" + std::to_string(k);
    out.push_back({d, std::move(name), software});
  }
  return out;
}

}  // namespace

std::unique_ptr<GlBinding> make_egl_device_binding(bool gpu_only) {
  const EglLibrary& egl = egl_library();
  const std::vector<Device> devices = list_devices(egl);
  std::string tried;
  // GPUs in EGL's order, then (unless gpu_only) Mesa's software device.
  for (int pass = 0; pass < (gpu_only ? 1 : 2); ++pass)
    for (const Device& d : devices) {
      if (d.software != (pass == 1)) continue;
      try {
        return make_binding(egl.eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, d.dev, nullptr),
                            "EGL device " + d.name);
      } catch (const GlError& e) {
        tried += std::string(tried.empty() ? "" : "; ") + e.what();
      }
    }
  if (!tried.empty()) throw GlError(tried);
  throw GlError("EGL device platform: no GPU device, only Mesa's software device");
}

std::unique_ptr<GlBinding> make_egl_surfaceless_binding() {
  const EglLibrary& egl = egl_library();
  if (!egl.eglGetPlatformDisplayEXT || !egl.has_client_extension("EGL_MESA_platform_surfaceless"))
    throw GlError("EGL surfaceless platform unavailable: libEGL lacks EGL_MESA_platform_surfaceless");
  return make_binding(egl.eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, nullptr, nullptr),
                      "EGL surfaceless");
}

}  // namespace csg::render::gl
