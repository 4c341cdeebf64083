// csgc render FILE -o OUT.png|OUT.exr: ray-casts a scene by interval
// bisection with the GLSL backend (OSMesa, headless) or the CPU reference.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "compiler/driver/driver.hpp"
#include "runtime/image/io.hpp"
#include "runtime/render/osmesa/gl_context.hpp"
#include "runtime/render/osmesa/glsl_renderer.hpp"
#include "runtime/render/reference/render_reference.hpp"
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

// The paper's gradient shading: the normal, mapped to a color.
void shade_by_gradient(image::Image& img) {
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i) {
      std::size_t k = img.index(i, j);
      if (!img.hit(i, j)) continue;
      for (int c = 0; c < 3; ++c) img.rgba[4 * k + static_cast<std::size_t>(c)] = 0.5f + 0.5f * img.normal[3 * k + static_cast<std::size_t>(c)];
    }
}

int run_render(const RenderCommandArgs& a) {
  if (!ends_with(a.output, ".png") && !ends_with(a.output, ".exr")) {
    std::cerr << "csgc: error: -o '" << a.output << "': the output must end in .png or .exr\n";
    return kUsageError;
  }
  auto c = driver::compile_file(a.render.file, {});
  if (!c->ok()) {
    c->diags.print(std::cerr);
    return kUserError;
  }
  auto job = make_job(*c, a.render);
  if (!job) return kUserError;
  image::Image img;
  std::string summary;
  if (a.render.backend == "reference") {
    render::RenderStats st;
    img = render::render_reference(*job, &st);
    char buf[256];
    std::snprintf(buf, sizeof buf, "reference: %.3f s, %lld rays, %lld interval evaluations, %lld capped rays",
                  st.seconds, static_cast<long long>(st.rays), static_cast<long long>(st.interval_evals),
                  static_cast<long long>(st.capped_rays));
    summary = buf;
  } else {
    std::string why;
    if (!render::osmesa_available(&why)) {
      std::cerr << "csgc: error: the glsl backend needs OSMesa: " << why << " (try --backend reference)\n";
      return kUserError;
    }
    render::GlRenderStats st;
    try {
      img = render::render_glsl(*job, &st);
    } catch (const render::gl::GlError& e) {
      std::cerr << "csgc: error: OpenGL (OSMesa) failed: " << e.what() << "\n";
      return kUserError;
    }
    char buf[256];
    std::snprintf(buf, sizeof buf, "glsl (%s): compile %.0f ms, render %.0f ms, readback %.0f ms, %lld capped rays",
                  st.gl_renderer.c_str(), st.compile_ms, st.render_ms, st.readback_ms,
                  static_cast<long long>(st.capped_rays));
    summary = buf;
  }
  if (a.render.gradient_shading) shade_by_gradient(img);
  image::WriteResult w = image::write_image(a.output, img);
  if (!w.ok()) {
    std::cerr << "csgc: error: " << w.error << "\n";
    return kUserError;
  }
  if (a.stats) std::cerr << summary << "\n";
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
