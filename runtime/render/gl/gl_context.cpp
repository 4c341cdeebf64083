#include "runtime/render/gl/gl_context.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <utility>
#include <vector>

#include "runtime/render/gl/gl_binding.hpp"

namespace csg::render::gl {
namespace {

std::string gl_string(const GlFunctions& gl, GLenum what) {
  const GLubyte* s = gl.GetString(what);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("(null)");
}

// Mesa's and Google's CPU rasterizers: Auto wants a GPU from EGL, and
// OSMesa is the software route it falls back to.
bool software_renderer(const std::string& r) {
  for (const char* s : {"llvmpipe", "softpipe", "swrast", "SwiftShader", "Software Rasterizer"})
    if (r.find(s) != std::string::npos) return true;
  return false;
}

struct Route {
  std::function<std::unique_ptr<GlBinding>()> make;
  bool gpu_only;  // reject a context that renders in software
};

std::vector<Route> routes(GlApi api) {
  const Route osmesa{make_osmesa_binding, false};
  const Route gpu_device{[] { return make_egl_device_binding(true); }, true};
  switch (api) {
    case GlApi::OSMesa: return {osmesa};
    case GlApi::Egl:
      return {gpu_device, {make_egl_surfaceless_binding, false},
              {[] { return make_egl_device_binding(false); }, false}};
    case GlApi::Auto: return {gpu_device, osmesa};
    case GlApi::Window: return {};  // adopted, never made here
  }
  return {};
}

}  // namespace

const char* gl_api_name(GlApi api) {
  switch (api) {
    case GlApi::Auto: return "auto";
    case GlApi::OSMesa: return "osmesa";
    case GlApi::Egl: return "egl";
    case GlApi::Window: return "window";
  }
  return "?";
}

std::optional<GlApi> parse_gl_api(const std::string& name) {
  for (GlApi a : {GlApi::Auto, GlApi::OSMesa, GlApi::Egl})
    if (name == gl_api_name(a)) return a;
  return std::nullopt;
}

GlContext::GlContext(GlApi api) {
  std::string tried;
  for (const Route& r : routes(api)) {
    try {
      std::unique_ptr<GlBinding> b = r.make();
      std::string error;
      if (!load_gl_functions(gl_, b->loader(), &error)) throw GlError(b->route() + ": " + error);
      if (r.gpu_only && software_renderer(renderer()))
        throw GlError(b->route() + " renders in software (" + renderer() + ")");
      binding_ = std::move(b);
      return;
    } catch (const GlError& e) {
      gl_ = GlFunctions{};
      tried += std::string(tried.empty() ? "" : "; ") + e.what();
    }
  }
  throw GlError(std::string("no GL 4.5 core context (--gl ") + gl_api_name(api) + "): " + tried);
}

namespace {

class AdoptedBinding final : public GlBinding {
 public:
  AdoptedBinding(GlProcLoader load, std::string name) : loader_(load), route_(std::move(name)) {}
  void make_current() override {}  // the window's owner keeps it current
  GlProcLoader loader() const override { return loader_; }
  GlApi api() const override { return GlApi::Window; }
  std::string route() const override { return route_; }

 private:
  GlProcLoader loader_;
  std::string route_;
};

}  // namespace

GlContext::GlContext(GlProcLoader loader, const std::string& route) {
  std::string error;
  if (!load_gl_functions(gl_, loader, &error)) throw GlError(route + ": " + error);
  binding_ = std::make_unique<AdoptedBinding>(loader, route);
}

GlContext::~GlContext() = default;

void GlContext::make_current() { binding_->make_current(); }
GlApi GlContext::api() const { return binding_->api(); }
std::string GlContext::route() const { return binding_->route(); }

std::string GlContext::renderer() const { return gl_string(gl_, GL_RENDERER); }
std::string GlContext::version() const { return gl_string(gl_, GL_VERSION); }
std::string GlContext::glsl_version() const { return gl_string(gl_, GL_SHADING_LANGUAGE_VERSION); }

int GlContext::max_image_size() const {
  GLint rb = 0;
  GLint vp[2] = {0, 0};
  gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &rb);
  gl_.GetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
  check("querying size limits");
  return std::min({rb, vp[0], vp[1]});
}

void GlContext::check(const char* what) const {
  GLenum e = gl_.GetError();
  if (e == GL_NO_ERROR) return;
  std::string codes;
  for (int n = 0; e != GL_NO_ERROR && n < 8; e = gl_.GetError(), ++n) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", e);
    codes += (codes.empty() ? "" : " ") + std::string(buf);
  }
  throw GlError(std::string("GL error after ") + what + ": " + codes);
}

}  // namespace csg::render::gl

namespace csg::render {

bool gl_available(gl::GlApi api, std::string* why) {
  try {
    gl::GlContext ctx(api);
    return true;
  } catch (const gl::GlError& e) {
    if (why) *why = e.what();
    return false;
  }
}

bool osmesa_available(std::string* why) { return gl_available(gl::GlApi::OSMesa, why); }
bool egl_available(std::string* why) { return gl_available(gl::GlApi::Egl, why); }

std::string gl_info(gl::GlApi api) {
  try {
    gl::GlContext ctx(api);
    return ctx.route() + ": " + ctx.renderer() + " / " + ctx.version() + " / GLSL " + ctx.glsl_version();
  } catch (const gl::GlError& e) {
    return std::string("no GL: ") + e.what();
  }
}

}  // namespace csg::render
