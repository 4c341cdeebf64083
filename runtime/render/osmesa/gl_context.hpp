#pragma once
// A headless GL 4.5 core context through OSMesa (llvmpipe here), with every
// GL entry point loaded through OSMesaGetProcAddress.
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/render/osmesa/gl_loader.hpp"

struct osmesa_context;  // OSMesaContext; keeps <GL/osmesa.h> out of headers

namespace csg::render::gl {

// A GL failure at run time: no context, a refused framebuffer, a GL error
// after a call. Shader compile/link failures are ShaderError (gl_shader.hpp).
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Current on the creating thread from construction on; one per thread.
class GlContext {
 public:
  GlContext();  // throws GlError
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  void make_current();
  const GlFunctions& gl() const { return gl_; }
  std::string renderer() const;      // GL_RENDERER
  std::string version() const;       // GL_VERSION
  std::string glsl_version() const;  // GL_SHADING_LANGUAGE_VERSION
  int max_image_size() const;        // the largest W or H an FBO draw supports

  // Throws GlError naming `what` when glGetError reports an error.
  void check(const char* what) const;

 private:
  osmesa_context* ctx_ = nullptr;
  std::vector<unsigned char> pbuffer_;  // OSMesaMakeCurrent needs a buffer
  GlFunctions gl_;
};

}  // namespace csg::render::gl

namespace csg::render {

// Whether a GL 4.5 core OSMesa context can be created and loaded; else false
// with the reason in `why`.
bool osmesa_available(std::string* why);

// "renderer / version / GLSL version" of a fresh context, or the reason none
// could be made.
std::string gl_info();

}  // namespace csg::render
