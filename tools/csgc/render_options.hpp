#pragma once
// The options `csgc render` and `csgc bench` share: CLI11 flags bound to a
// driver::RenderRequest (scene preparation itself is compiler/driver's).
#include <CLI/CLI.hpp>

#include "compiler/driver/render_setup.hpp"
#include "compiler/driver/renderers.hpp"

namespace csg::cli {

struct RenderArgs : driver::RenderRequest {
  bool gradient_shading = false;
  unsigned threads = 0;  // CPU renderers; 0: one per core
  bool no_region_cull = false;
  bool no_lookahead = false;
  bool refine = false;
  bool no_packets = false;  // embree: rtcIntersect1 per primary ray
  std::string eval = "auto";         // cpu: interp, vm, kernel or auto
  std::string specialize = "auto";  // cpu: on, off, or auto (the evaluator's choice)
  std::string precision = "float";    // cpu: the boxes the field is evaluated over, float or double
};

// What the renderer takes from the flags (gl_session left null).
driver::RendererOptions renderer_options(const RenderArgs& a);

void add_render_options(CLI::App& cmd, RenderArgs& a);

}  // namespace csg::cli
