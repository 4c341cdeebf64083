#pragma once
// A headless GL 4.5 core context through OSMesa or EGL (chosen at run time),
// with every GL entry point loaded through that API's GetProcAddress.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "runtime/render/gl/gl_loader.hpp"

namespace csg::render::gl {

// A GL failure at run time: no context, a refused framebuffer, a GL error
// after a call. Shader compile/link failures are ShaderError (gl_shader.hpp).
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Which API makes the context. Auto: an EGL device that is a real GPU, else
// OSMesa. Egl: an EGL GPU device, else EGL surfaceless (Mesa), else Mesa's
// software EGL device. OSMesa: OSMesa only. Window: a context some window
// system made current (the viewer's GLFW window), adopted, never created here.
enum class GlApi { Auto, OSMesa, Egl, Window };

const char* gl_api_name(GlApi api);  // "auto", "osmesa", "egl", "window"
std::optional<GlApi> parse_gl_api(const std::string& name);  // the first three: Window is never asked for by name

class GlBinding;  // gl_binding.hpp

// Current on the creating thread from construction on; one per thread.
class GlContext {
 public:
  explicit GlContext(GlApi api = GlApi::Auto);  // throws GlError naming every route tried
  // Adopts the context current on this thread (a window's), loading GL
  // through `loader`; its owner keeps it current and destroys it after this.
  GlContext(GlProcLoader loader, const std::string& route);  // throws GlError
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  void make_current();
  GlApi api() const;        // the API taken: OSMesa or Egl, never Auto
  std::string route() const;  // "OSMesa", "EGL surfaceless (Mesa Project)", "EGL device /dev/dri/... (NVIDIA)"
  const GlFunctions& gl() const { return gl_; }
  std::string renderer() const;      // GL_RENDERER
  std::string version() const;       // GL_VERSION
  std::string glsl_version() const;  // GL_SHADING_LANGUAGE_VERSION
  int max_image_size() const;        // the largest W or H an FBO draw supports

  // Throws GlError naming `what` when glGetError reports an error.
  void check(const char* what) const;

 private:
  std::unique_ptr<GlBinding> binding_;
  GlFunctions gl_;
};

}  // namespace csg::render::gl

namespace csg::render {

// Whether a GL 4.5 core context can be created and loaded through `api`;
// else false with the reason in `why`.
bool gl_available(gl::GlApi api, std::string* why);
bool osmesa_available(std::string* why);  // gl_available(OSMesa)
bool egl_available(std::string* why);     // gl_available(Egl)

// "route: renderer / version / GLSL version" of a fresh context, or the
// reason none could be made.
std::string gl_info(gl::GlApi api = gl::GlApi::Auto);

}  // namespace csg::render
