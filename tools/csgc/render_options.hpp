#pragma once
// The options `csgc render` and `csgc bench` share: CLI11 flags bound to a
// driver::RenderRequest (scene preparation itself is compiler/driver's).
#include <CLI/CLI.hpp>

#include "compiler/driver/render_setup.hpp"

namespace csg::cli {

struct RenderArgs : driver::RenderRequest {
  bool gradient_shading = false;
};

void add_render_options(CLI::App& cmd, RenderArgs& a);

}  // namespace csg::cli
