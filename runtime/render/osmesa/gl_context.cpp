#include "runtime/render/osmesa/gl_context.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstdio>

namespace csg::render::gl {
namespace {

constexpr int kPbufferSize = 4;

GlProc osmesa_proc(const char* name) { return OSMesaGetProcAddress(name); }

std::string gl_string(const GlFunctions& gl, GLenum what) {
  const GLubyte* s = gl.GetString(what);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("(null)");
}

}  // namespace

GlContext::GlContext() {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx_ == nullptr) throw GlError("OSMesa could not create a GL 4.5 core context");
  pbuffer_.assign(kPbufferSize * kPbufferSize * 4, 0);
  if (!OSMesaMakeCurrent(ctx_, pbuffer_.data(), GL_UNSIGNED_BYTE, kPbufferSize, kPbufferSize)) {
    OSMesaDestroyContext(ctx_);
    throw GlError("OSMesaMakeCurrent failed");
  }
  std::string error;
  if (!load_gl_functions(gl_, osmesa_proc, &error)) {
    OSMesaDestroyContext(ctx_);
    throw GlError("OSMesa context: " + error);
  }
}

GlContext::~GlContext() { OSMesaDestroyContext(ctx_); }

void GlContext::make_current() {
  if (!OSMesaMakeCurrent(ctx_, pbuffer_.data(), GL_UNSIGNED_BYTE, kPbufferSize, kPbufferSize))
    throw GlError("OSMesaMakeCurrent failed");
}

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

bool osmesa_available(std::string* why) {
  try {
    gl::GlContext ctx;
    return true;
  } catch (const gl::GlError& e) {
    if (why) *why = e.what();
    return false;
  }
}

std::string gl_info() {
  try {
    gl::GlContext ctx;
    return ctx.renderer() + " / " + ctx.version() + " / GLSL " + ctx.glsl_version();
  } catch (const gl::GlError& e) {
    return std::string("no GL: ") + e.what();
  }
}

}  // namespace csg::render
