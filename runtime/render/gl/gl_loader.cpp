#include "runtime/render/gl/gl_loader.hpp"

namespace csg::render::gl {

bool load_gl_functions(GlFunctions& gl, GlProcLoader loader, std::string* error) {
  std::string missing;
#define CSG_GL_LOAD(type, name)                                 \
  gl.name = reinterpret_cast<type>(loader("gl" #name));         \
  if (gl.name == nullptr) missing += (missing.empty() ? "" : ", ") + std::string("gl" #name);
  CSG_GL_FUNCTIONS(CSG_GL_LOAD)
#undef CSG_GL_LOAD
  if (missing.empty()) return true;
  if (error) *error = "missing GL entry points: " + missing;
  return false;
}

}  // namespace csg::render::gl
