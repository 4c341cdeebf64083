#pragma once
// The GLSL backend: one scene of an IR module -> the scene part of a GL 4.5
// core program that ray-casts it by interval bisection (docs/rendering.md),
// with the uniform interface of docs/glsl-interface.md: uniforms, constants,
// the interval prelude and the scene functions. The GL renderer appends its
// logic (render::gl::complete_fragment); driver::glsl_program does both.
// Only what the scene and the chosen effects need is emitted.
#include <string>
#include <vector>

#include "compiler/ir/ir.hpp"

namespace csg::backend::glsl {

struct GlslOptions {
  bool shadows = false;
  bool reflections = false;   // compiles the reflection loop; its count is a uniform
  bool transparency = false;  // compiles the layer loop; the alpha is a uniform
  bool outward_rounding = true;  // off only to measure the cost of soundness
};

enum class UniformType { Float, Int, Vec2, Vec3 };

struct UniformInfo {
  std::string name;  // e.g. "u_eye", "u_param_radius"
  UniformType type;
  std::string meaning;
  // For params: the IR param index and its range; -1 otherwise.
  int param_index = -1;
  double lo = 0, hi = 0;
};

struct GlslProgram {
  std::string vertex;    // the full-screen triangle
  std::string fragment;  // the scene part of the ray caster (no main)
  std::vector<UniformInfo> uniforms;  // every uniform the fragment shader declares
};

GlslProgram emit_glsl(const ir::Module& module, const ir::Function& scene, const GlslOptions& options);

}  // namespace csg::backend::glsl
