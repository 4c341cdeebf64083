// csgc render FILE -o OUT.png|OUT.exr: ray-casts a scene by interval
// bisection with the GLSL backend (OSMesa, headless) or the CPU reference.
#include <iostream>
#include <memory>
#include <string>

#include "compiler/driver/renderers.hpp"
#include "runtime/image/io.hpp"
#include "tools/csgc/commands.hpp"
#include "tools/csgc/render_options.hpp"

namespace csg::cli {
namespace {

struct RenderCommandArgs {
  RenderArgs render;
  std::string output;
  bool stats = false;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int run_render(const RenderCommandArgs& a) {
  if (!ends_with(a.output, ".png") && !ends_with(a.output, ".exr")) {
    std::cerr << "csgc: error: -o '" << a.output << "': the output must end in .png or .exr\n";
    return kUsageError;
  }
  bool usage_error = false;
  auto prepared = driver::prepare_render(a.render, std::cerr, &usage_error);
  if (!prepared) return usage_error ? kUsageError : kUserError;
  const driver::Renderer& renderer = *driver::find_renderer(a.render.renderer);
  auto frame = renderer.render(prepared->job, renderer_options(a.render), std::cerr);
  if (!frame) return kUserError;
  image::Image& img = frame->image;
  if (a.render.gradient_shading) driver::shade_by_gradient(img);
  image::WriteResult w = image::write_image(a.output, img);
  if (!w.ok()) {
    std::cerr << "csgc: error: " << w.error << "\n";
    return kUserError;
  }
  if (a.stats) std::cerr << frame->summary << "\n";
  return kOk;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Ray-cast a scene to PNG or EXR (headless)");
  auto a = std::make_shared<RenderCommandArgs>();
  add_render_options(*cmd, a->render);
  cmd->add_option("-o,--output", a->output, "OUT.png (8-bit sRGB) or OUT.exr (RGBA, Z, N.X N.Y N.Z, materialId)")
      ->required();
  cmd->add_flag("--stats", a->stats, "Print timings and ray counts to standard error");
  return [a] { return run_render(*a); };
}

}  // namespace csg::cli
