// csgc view FILE: the live viewer (tools/viewer), with render's options.
#include <memory>

#include "tools/csgc/commands.hpp"
#include "tools/csgc/render_options.hpp"
#include "tools/viewer/viewer.hpp"

namespace csg::cli {

Runner add_view_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("view", "Show a scene in a window that reloads on save (GLFW, ImGui)");
  struct Args {
    RenderArgs render;
    std::string script;
  };
  auto a = std::make_shared<Args>();
  add_render_options(*cmd, a->render);
  cmd->add_option("--script", a->script, "Drive the viewer from STEPS, one command a line (docs/cli.md), then exit");
  return [a] {
    viewer::ViewerOptions o;
    o.request = a->render;
    o.renderer = renderer_options(a->render);
    o.gradient_shading = a->render.gradient_shading;
    o.script = a->script;
    return viewer::run_viewer(o);
  };
}

}  // namespace csg::cli
