#pragma once
// `--backend glsl`: a RenderJob through the GLSL backend's program, run
// headless by OSMesa or EGL (GlRenderOptions::api), read back into an
// image::Image.
#include <cstdint>
#include <functional>
#include <string>

#include "runtime/image/image.hpp"
#include "runtime/render/osmesa/gl_context.hpp"  // osmesa_available, gl_info
#include "runtime/render/render_job.hpp"

namespace csg::render {

struct GlRenderStats {
  double context_ms = 0;     // GL context creation (every route tried)
  double compile_ms = 0;     // compile + link + the first one-pixel draw (llvmpipe JIT)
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
};

// Throws InternalError when the generated program does not compile or link
// (with the log and the shader lines it names), gl::GlError when no GL
// context can be had or GL fails, std::invalid_argument on a bad job.
image::Image render_glsl(const RenderJob& job, GlRenderStats* stats = nullptr,
                         const GlRenderOptions& options = {});

}  // namespace csg::render
