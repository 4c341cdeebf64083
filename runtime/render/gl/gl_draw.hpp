#pragma once
// Runs a program of the docs/glsl-interface.md kind: one full-screen
// triangle into four float color attachments, drawn in horizontal bands,
// read back exactly with row 0 at the top.
#include <functional>
#include <string>
#include <vector>

#include "runtime/render/gl/gl_context.hpp"
#include "runtime/render/gl/gl_shader.hpp"

namespace csg::render::gl {

enum class UniformKind { Float, Int, Vec2, Vec3 };

struct UniformValue {
  std::string name;
  UniformKind kind = UniformKind::Float;
  float v[3] = {0, 0, 0};  // Float, Vec2, Vec3
  int i = 0;               // Int

  static UniformValue f1(std::string name, float x);
  static UniformValue i1(std::string name, int x);
  static UniformValue v2(std::string name, float x, float y);
  static UniformValue v3(std::string name, float x, float y, float z);
};

struct DrawOptions {
  int width = 0, height = 0;
  int band_rows = 128;  // rows per draw + glFinish, so no draw runs for long
  // Called after each band with the rows done so far (top down) and the total.
  std::function<void(int rows_done, int rows_total)> progress;
};

// The four fragment outputs, row-major, row 0 at the top.
struct FrameOutputs {
  int width = 0, height = 0;
  std::vector<float> color;         // 4 per pixel (o_color)
  std::vector<float> normal_depth;  // 4 per pixel (o_normal_depth)
  std::vector<float> material;      // 1 per pixel (o_material)
  std::vector<float> steps;         // 1 per pixel (o_steps)
};

struct DrawStats {
  double compile_ms = 0;     // compile + link
  double first_draw_ms = 0;  // a one-pixel draw: llvmpipe JITs the shader here
  double render_ms = 0;      // every band
  double readback_ms = 0;
  int bands = 0;
  std::vector<std::string> skipped_uniforms;  // not active in the linked program
};

// Throws ShaderError (compile/link), GlError (size limits, GL errors, a
// uniform whose kind does not match the shader's declaration).
FrameOutputs draw_program(GlContext& ctx, const ShaderSources& src, const std::vector<UniformValue>& uniforms,
                          const DrawOptions& options, DrawStats* stats = nullptr);
// The same with a program already linked in `ctx` (compile_ms stays 0).
FrameOutputs draw_program(GlContext& ctx, const GlProgram& program, const std::vector<UniformValue>& uniforms,
                          const DrawOptions& options, DrawStats* stats = nullptr);

}  // namespace csg::render::gl
