#pragma once
// The GL renderer's own GLSL (glsl/*.glsl, embedded at build time): the
// bisection along a ray, shading and the one-loop fragment entry. The GLSL
// backend emits only the scene part (uniforms, constants, the interval
// prelude and the scene functions, docs/glsl-interface.md); a complete
// fragment shader is that part followed by this logic.
#include <string>
#include <string_view>

namespace csg::render::gl {

// The scene part followed by the render logic: the fragment shader.
std::string complete_fragment(std::string_view scene_part);

// One file of the render logic by name ("render_ray.glsl", ...), for tests
// that build their own shader around a piece of it; throws
// std::invalid_argument for an unknown name.
std::string_view render_logic_file(std::string_view name);

}  // namespace csg::render::gl
