// csgc render FILE -o OUT.png|OUT.exr: ray-casts a scene by interval
// bisection with the GLSL backend (OSMesa, headless) or the CPU reference.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "compiler/driver/render_2d.hpp"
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
  bool two_d = false;
  bool eval_given = false;  // --eval on the command line (--2d defaults to auto)
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// --2d: the f < 0 region of z = 0 over [-1, 1]^2 as a grayscale PNG.
int run_render_2d(const RenderCommandArgs& a) {
  if (!ends_with(a.output, ".png")) {
    std::cerr << "csgc: error: -o '" << a.output << "': a --2d mask is written as .png\n";
    return kUsageError;
  }
  driver::RenderRequest request = a.render;
  request.renderer = "cpu";  // needs no GL context; the camera and effects do not apply
  request.renders = false;     // the mask evaluates the scene's own Field
  bool usage_error = false;
  auto prepared = driver::prepare_render(request, std::cerr, &usage_error);
  if (!prepared) return usage_error ? kUsageError : kUserError;
  const driver::RendererOptions ro = renderer_options(a.render);
  render::MaskOptions o;
  o.threads = ro.threads;
  o.specialize = ro.cpu_specialize.value_or(true);
  render::MaskStats st;
  driver::CpuFieldInfo eval;
  render::Mask mask;
  try {
    mask = driver::render_2d(prepared->job, a.eval_given ? ro.cpu_eval : driver::CpuEval::Auto, o, &st, &eval,
                             ro.cpu_specialize.value_or(false));
  } catch (const std::runtime_error& e) {  // --eval vm where this CPU cannot run it; no compiler for --eval kernel
    std::cerr << "csgc: error: " << e.what() << "\n";
    return kUserError;
  }
  image::WriteResult w = image::write_gray_png(a.output, mask.width, mask.height, mask.inside);
  if (!w.ok()) {
    std::cerr << "csgc: error: " << w.error << "\n";
    return kUserError;
  }
  if (a.stats)
    std::fprintf(stderr, "2d (%s): %.3f ms (cpu %.3f ms), %lld box evaluations, %lld point evaluations, %lld specializations, %lld pixels decided by boxes%s\n",
                 driver::eval_name(eval.eval), st.seconds * 1000, st.cpu_seconds * 1000, static_cast<long long>(st.box_evals),
                 static_cast<long long>(st.point_evals), static_cast<long long>(st.specializations),
                 static_cast<long long>(st.pixels_by_box), driver::kernel_build_note(eval).c_str());
  return kOk;
}

int run_render(const RenderCommandArgs& a) {
  if (a.two_d) return run_render_2d(a);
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
  auto* two_d = cmd->add_flag("--2d", a->two_d,
                              "Render the f < 0 region of the plane z = 0 over [-1, 1]^2 as a mask PNG (white inside)");
  for (const char* ray_only : {"--camera", "--shadows", "--reflections", "--transparency", "--gradient-shading",
                               "--open-bounds", "--backend", "--gl", "--no-region-cull", "--no-lookahead", "--eps",
                               "--shadow-eps", "--max-steps"})
    two_d->excludes(ray_only);
  CLI::Option* eval = cmd->get_option("--eval");
  return [a, eval] {
    a->eval_given = eval->count() > 0;
    return run_render(*a);
  };
}

}  // namespace csg::cli
