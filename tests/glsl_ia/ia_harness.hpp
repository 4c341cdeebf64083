#pragma once
// Runs one prelude interval op over many cases on the GL path (one fragment
// per case, inputs from ia_cases, results read back from the float render
// targets) and checks every result against a long double reference.
#include <string>
#include <vector>

#include "runtime/render/gl/gl_context.hpp"

namespace csg::glsl_ia {

enum class Shape {
  Unary,    // vec2 f(vec2)
  Binary,   // vec2 f(vec2, vec2)
  Pown,     // vec2 ipown(vec2, int n)
  Compare,  // int f(vec2, vec2), tri-state
  Hull,     // vec2 ihull(vec2, vec2)
  Select,   // vec2 iselect(int c, vec2, vec2)
  Blend,    // vec2 f(vec2 a, vec2 b, vec2 p), p a point from the op's parameter table
  RayAxis,  // vec2 ray_axis(float o, float d, vec2 T)
  SegEnd,   // float seg_end(float t0, float t1, uint k, int depth)
};

struct OpSpec {
  const char* name;     // the prelude function (for seg_end: the section before the renderer file)
  Shape shape;
  bool rounds;          // has a rounding step or error bound that IA_OUTWARD = false removes
};

// Every op the harness covers.
const std::vector<OpSpec>& all_ops();

struct OpReport {
  std::string op;
  int cases = 0;        // checked (inputs with no real point are skipped)
  int violations = 0;   // results that miss a reference value, NaN bounds, ...
  std::vector<std::string> examples;  // the first few, readable
  double gl_ms = 0;     // compile, first draw (llvmpipe's JIT), draw, readback
};

struct RunOptions {
  bool outward_rounding = true;  // IA_OUTWARD, as the backend's --no-outward-rounding sets it
  int width = 64, height = 64;   // cases = width * height
};

// Throws GlError/ShaderError when the program cannot run.
OpReport run_op(render::gl::GlContext& ctx, const OpSpec& op, const RunOptions& options);

}  // namespace csg::glsl_ia
