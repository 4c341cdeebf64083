#include "tools/csgc/render_options.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "runtime/render/osmesa/gl_context.hpp"
#include "runtime/render/osmesa/glsl_renderer.hpp"
#include "runtime/render/reference/render_reference.hpp"
#include "tools/csgc/batch_input.hpp"
#include "tools/csgc/evaluator.hpp"
#include "tools/csgc/option_checks.hpp"
#include "tools/csgc/sandbox_option.hpp"

namespace csg::cli {

void add_render_options(CLI::App& cmd, RenderArgs& a) {
  cmd.add_option("file", a.file, "The .csg (or .csgir) file")->required();
  cmd.add_option("--scene", a.scene, "The scene (default: 'main', else the only one)");
  cmd.add_option("--size", a.size, "Image size WxH")->check(size_check())->capture_default_str();
  cmd.add_option("--eps", a.eps, "Bisection epsilon along the ray (a number or 2^N)")
      ->check(eps_check())->capture_default_str();
  cmd.add_option("--shadow-eps", a.shadow_eps, "Epsilon of shadow rays")->check(eps_check())->capture_default_str();
  cmd.add_option("--max-steps", a.max_steps, "Interval evaluations per ray before the cap answers a hit")
      ->check(CLI::Range(1, 100000000))->capture_default_str();
  cmd.add_option("--camera", a.camera, "eye=X,Y,Z,at=X,Y,Z,up=X,Y,Z,fov=DEG (any subset; default frames the bounds)")
      ->check(camera_check());
  cmd.add_option("--t", a.t, "Time (the 4th coordinate)")->check(finite_number_check())->capture_default_str();
  cmd.add_option("--param", a.params, "Set a parameter: NAME=VALUE (repeatable)")->check(param_assignment_check());
  cmd.add_flag("--shadows", a.shadows, "Cast shadow rays");
  cmd.add_option("--reflections", a.reflections, "Reflection rays per pixel chain")->check(CLI::Range(0, 16));
  cmd.add_option("--transparency", a.transparency, "Alpha of surfaces whose material sets none (0 = opaque)")
      ->check(finite_number_check() & CLI::Range(0.0, 1.0));
  cmd.add_flag("--gradient-shading", a.gradient_shading, "Color by the surface normal (the paper's gradient shading)");
  cmd.add_option("--backend", a.backend, "glsl (OpenGL, headless: see --gl) or reference (CPU, double precision)")
      ->check(CLI::IsMember({"glsl", "reference"}))->capture_default_str();
  cmd.add_option("--gl", a.gl, "GL context for glsl: auto (an EGL GPU device, else OSMesa), osmesa or egl")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}))->capture_default_str();
  add_sandbox_option(cmd, a.sandbox);
}

bool parse_size(const std::string& text, int& w, int& h) {
  auto x = text.find('x');
  if (x == std::string::npos) return false;
  auto a = parse_number(text.substr(0, x));
  auto b = parse_number(text.substr(x + 1));
  if (!a || !b || *a != std::floor(*a) || *b != std::floor(*b) || *a < 1 || *b < 1 || *a > 16384 || *b > 16384)
    return false;
  w = static_cast<int>(*a);
  h = static_cast<int>(*b);
  return true;
}

std::optional<double> parse_eps(const std::string& text) {
  std::optional<double> v;
  if (text.rfind("2^", 0) == 0) {
    auto e = parse_number(text.substr(2));
    if (e && *e == std::floor(*e) && std::abs(*e) <= 60) v = std::ldexp(1.0, static_cast<int>(*e));
  } else {
    v = parse_number(text);
  }
  if (!v || !std::isfinite(*v) || *v <= 0) return std::nullopt;
  return v;
}

std::optional<render::RenderJob> make_job(driver::Compilation& c, const RenderArgs& a) {
  const ir::Function* scene = driver::select_scene(c, a.scene);
  if (!scene) {
    c.diags.print(std::cerr);
    return std::nullopt;
  }
  render::RenderJob job;
  job.module = &*c.module;
  job.scene = scene;
  if (!parse_size(a.size, job.width, job.height)) {
    std::cerr << "csgc: error: --size '" << a.size << "': expected WxH, each 1..16384\n";
    return std::nullopt;
  }
  auto eps = parse_eps(a.eps);
  auto shadow_eps = parse_eps(a.shadow_eps);
  if (!eps || !shadow_eps) {
    std::cerr << "csgc: error: --" << (eps ? "shadow-eps" : "eps") << " '" << (eps ? a.shadow_eps : a.eps)
              << "': expected a positive number or 2^N\n";
    return std::nullopt;
  }
  job.eps = *eps;
  job.shadow_eps = *shadow_eps;
  job.max_steps = a.max_steps;
  job.t = a.t;
  std::string error;
  auto params = resolve_params(*c.module, a.params, error);
  if (!params) {
    std::cerr << "csgc: error: " << error << "\n";
    return std::nullopt;
  }
  job.params = std::move(*params);
  job.camera = render::default_camera(scene->bounds_lo, scene->bounds_hi, job.width, job.height);
  if (!a.camera.empty()) {
    auto cam = render::parse_camera(a.camera, job.camera, error);
    if (!cam) {
      std::cerr << "csgc: error: " << error << "\n";
      return std::nullopt;
    }
    job.camera = *cam;
  }
  job.effects.shadows = a.shadows;
  job.effects.reflections = a.reflections;
  job.effects.transparency = a.transparency;
  return job;
}

std::optional<PreparedRender> prepare_render(const RenderArgs& a) {
  if (a.backend == "glsl") {
    std::string why;
    const auto api = render::gl::parse_gl_api(a.gl).value_or(render::gl::GlApi::Auto);
    if (!render::gl_available(api, &why)) {
      std::cerr << "csgc: error: the glsl backend needs a GL 4.5 context: " << why << " (try --backend reference)\n";
      return std::nullopt;
    }
  }
  PreparedRender p;
  driver::CompileOptions options;
  options.sandbox_dir = a.sandbox;
  p.compilation = driver::compile_file(a.file, options);
  if (!p.compilation->ok()) {
    p.compilation->diags.print(std::cerr);
    return std::nullopt;
  }
  auto job = make_job(*p.compilation, a);
  if (!job) return std::nullopt;
  p.job = *job;
  return p;
}

std::optional<Frame> render_frame(const render::RenderJob& job, const std::string& backend,
                                  const std::string& gl) {
  Frame f;
  char line[256];
  if (backend == "reference") {
    render::RenderStats st;
    f.image = render::render_reference(job, &st);
    f.render_ms = st.seconds * 1000;
    f.capped_rays = st.capped_primary;
    std::snprintf(line, sizeof line, "reference: %.3f s, %lld rays, %lld interval evaluations, %lld capped rays",
                  st.seconds, static_cast<long long>(st.rays), static_cast<long long>(st.interval_evals),
                  static_cast<long long>(st.capped_rays));
  } else {
    render::GlRenderStats st;
    render::GlRenderOptions options;
    options.api = render::gl::parse_gl_api(gl).value_or(render::gl::GlApi::Auto);
    try {
      f.image = render::render_glsl(job, &st, options);
    } catch (const render::gl::GlError& e) {
      std::cerr << "csgc: error: OpenGL (--gl " << gl << ") failed: " << e.what() << "\n";
      return std::nullopt;
    }
    f.render_ms = st.render_ms + st.readback_ms;
    f.compile_ms = st.compile_ms;
    f.capped_rays = st.capped_rays;
    std::snprintf(line, sizeof line,
                  "glsl (%s, %s): compile %.0f ms, render %.0f ms, readback %.0f ms, %lld capped rays",
                  st.gl_route.c_str(), st.gl_renderer.c_str(), st.compile_ms, st.render_ms, st.readback_ms,
                  static_cast<long long>(st.capped_rays));
  }
  f.summary = line;
  return f;
}

}  // namespace csg::cli
