#include "runtime/render/gl/glsl_render_logic.hpp"

#include <cstddef>
#include <stdexcept>

#include "csg_gl_render_logic_files_embedded.hpp"  // generated: csg_gl_render_logic::kFiles

namespace csg::render::gl {

std::string complete_fragment(std::string_view scene_part) {
  std::string out(scene_part);
  for (std::size_t i = 0; i < csg_gl_render_logic::kFileCount; ++i) {
    const auto& f = csg_gl_render_logic::kFiles[i];
    out += "\n// ";
    out += f.name;
    out += " (the GL renderer, runtime/render/gl/glsl)\n";
    out += f.text();
  }
  return out;
}

std::string_view render_logic_file(std::string_view name) {
  for (std::size_t i = 0; i < csg_gl_render_logic::kFileCount; ++i)
    if (csg_gl_render_logic::kFiles[i].name == name) return csg_gl_render_logic::kFiles[i].text();
  throw std::invalid_argument("no render logic file " + std::string(name));
}

}  // namespace csg::render::gl
