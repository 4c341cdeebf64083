#pragma once
// `--backend glsl`: a ray-casting program emitted by the GLSL backend (as
// text, with its uniform list), run headless by OSMesa or EGL
// (GlRenderOptions::api) for a RenderJob, read back into an image::Image.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "runtime/image/image.hpp"
#include "runtime/render/gl/gl_context.hpp"  // osmesa_available, gl_info
#include "runtime/render/gl/gl_session.hpp"
#include "runtime/render/core/render_job.hpp"
#include "runtime/render/core/scene.hpp"

namespace csg::render {

// A uniform the fragment shader declares (docs/glsl-interface.md).
enum class ShaderUniformType { Float, Int, Vec2, Vec3 };
struct ShaderUniform {
  std::string name;  // e.g. "u_eye", "u_param_radius"
  ShaderUniformType type = ShaderUniformType::Float;
  int param_index = -1;  // for params: the index in SceneDesc::params
};

// What the GLSL backend hands the renderer.
struct ShaderProgram {
  std::string vertex;    // the full-screen triangle
  std::string fragment;  // the ray caster
  std::vector<ShaderUniform> uniforms;
};

struct GlRenderStats {
  double context_ms = 0;     // GL context creation (every route tried)
  double compile_ms = 0;     // compile + link + the first one-pixel draw (llvmpipe JIT)
  bool program_reused = false;  // linked by an earlier render of the session: no compile + link
  double first_draw_ms = 0;  // the JIT part of compile_ms
  double render_ms = 0;      // every band of the full frame
  double readback_ms = 0;    // glReadPixels of the four outputs
  std::int64_t capped_rays = 0;  // primary rays that hit the max_steps cap
  double total_steps = 0;        // interval evaluations of the primary rays
  std::string gl_renderer, gl_version;
  std::string gl_api;    // the API taken: "osmesa" or "egl"
  std::string gl_route;  // GlContext::route(): "OSMesa", "EGL surfaceless (Mesa Project)", ...
};

struct GlRenderOptions {
  int band_rows = 128;
  gl::GlApi api = gl::GlApi::Auto;
  std::function<void(int rows_done, int rows_total)> progress;
  // When set, its context and linked programs serve the render (api is then
  // the session's): a program text seen before is not compiled again.
  gl::GlSession* session = nullptr;
};

// Throws gl::ShaderError when the program does not compile or link (with
// the log and the shader lines it names), gl::GlError when no GL context can
// be had or GL fails, std::logic_error when the program declares a uniform
// the renderer does not know, std::invalid_argument on a bad job.
image::Image render_glsl(const ShaderProgram& program, const SceneDesc& scene, const RenderJob& job,
                         GlRenderStats* stats = nullptr, const GlRenderOptions& options = {});

}  // namespace csg::render
