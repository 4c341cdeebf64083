#include "tools/csgc/render_options.hpp"

#include <string>

#include "compiler/driver/renderers.hpp"
#include "tools/csgc/option_checks.hpp"
#include "tools/csgc/sandbox_option.hpp"

namespace csg::cli {
namespace {

// "glsl (...) or reference (...)": the registry's names and descriptions.
std::string backend_help() {
  std::string help;
  const auto& all = driver::renderers();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i > 0) help += i + 1 == all.size() ? " or " : ", ";
    help += std::string(all[i].name) + " (" + all[i].description + ")";
  }
  return help;
}

}  // namespace

void add_render_options(CLI::App& cmd, RenderArgs& a) {
  cmd.add_option("file", a.file, "The .csg (or .csgir) file")->required();
  cmd.add_option("--scene", a.scene, "The scene (default: 'main', else the only one)");
  cmd.add_option("--size", a.size, "Image size WxH")->check(size_check())->capture_default_str();
  cmd.add_option("--eps", a.eps, "Bisection epsilon along the ray (a number or 2^N)")
      ->check(eps_check())->capture_default_str();
  cmd.add_option("--shadow-eps", a.shadow_eps, "Epsilon of shadow rays")->check(eps_check())->capture_default_str();
  cmd.add_option("--max-steps", a.max_steps, "Interval evaluations per ray before the cap answers a hit")
      ->check(CLI::Range(1, 100000000))->capture_default_str();
  cmd.add_option("--camera", a.camera, "eye=X,Y,Z,at=X,Y,Z,up=X,Y,Z,fov=DEG or ortho=WIDTH (any subset; default frames the bounds)")
      ->check(camera_check());
  cmd.add_option("--t", a.t, "Time (the 4th coordinate)")->check(finite_number_check())->capture_default_str();
  cmd.add_option("--param", a.params, "Set a parameter: NAME=VALUE (repeatable)")->check(param_assignment_check());
  cmd.add_flag("--shadows", a.shadows, "Cast shadow rays");
  cmd.add_option("--reflections", a.reflections, "Reflection rays per pixel chain")->check(CLI::Range(0, 16));
  cmd.add_option("--transparency", a.transparency, "Alpha of surfaces whose material sets none (0 = opaque)")
      ->check(finite_number_check() & CLI::Range(0.0, 1.0));
  cmd.add_flag("--open-bounds", a.open_bounds,
               "The bounds only clip rays, which see inside solids they cut (default: a cut solid shows its cut "
               "face, docs/rendering.md)");
  cmd.add_flag("--gradient-shading", a.gradient_shading, "Color by the surface normal (the paper's gradient shading)");
  cmd.add_option("--backend", a.renderer, backend_help())
      ->check(CLI::IsMember(driver::renderer_names()))->capture_default_str();
  cmd.add_option("--gl", a.gl, "GL context for glsl: auto (an EGL GPU device, else OSMesa), osmesa or egl")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}))->capture_default_str();
  cmd.add_option("--threads", a.threads, "Threads of the CPU renderers (reference, cpu, embree; default: one per core)")
      ->check(CLI::Range(1u, 1024u));
  cmd.add_flag("--no-region-cull", a.no_region_cull, "cpu: bisect every ray over its whole span (no tile x depth culling)");
  cmd.add_flag("--no-lookahead", a.no_lookahead,
               "cpu: a packet's idle lanes stay idle (no evaluation of the working rays' next segments)");
  cmd.add_flag("--refine", a.refine,
               "cpu: refine each hit inside its eps leaf by regula falsi where IA proves a sign change");
  cmd.add_flag("--no-packets", a.no_packets, "embree: cast primary rays one at a time (rtcIntersect1), not in 8-ray packets");
  cmd.add_option("--specialize", a.specialize,
                 "cpu: specialize the field per region: on, off or auto (on with the tape VM, off with the interpreter)")
      ->check(CLI::IsMember({"auto", "on", "off"}))->capture_default_str();
  cmd.add_option("--eval", a.eval,
                 "cpu: the evaluator: interp (the interpreter), vm (the interval tape VM), kernel (the scene's "
                 "compiled C++ kernel, built through csgc build's cache) or auto (the kernel when the cache holds "
                 "it and the tape is short, else vm: docs/rendering.md)")
      ->check(CLI::IsMember({"auto", "vm", "interp", "kernel"}))->capture_default_str();
  cmd.add_option("--precision", a.precision,
                 "cpu: evaluate the field over float boxes (the tape VM's 8-lane path) or double boxes")
      ->check(CLI::IsMember({"float", "double"}))->capture_default_str();
  add_sandbox_option(cmd, a.sandbox);
}

driver::RendererOptions renderer_options(const RenderArgs& a) {
  driver::RendererOptions o;
  o.gl = a.gl;
  o.threads = a.threads;
  o.cpu_region_cull = !a.no_region_cull;
  o.cpu_lookahead = !a.no_lookahead;
  o.embree_packets = !a.no_packets;
  o.cpu_refine = a.refine;
  if (a.specialize != "auto") o.cpu_specialize = a.specialize == "on";
  o.cpu_float = a.precision == "float";
  o.cpu_eval = a.eval == "vm"       ? driver::CpuEval::Vm
               : a.eval == "auto"   ? driver::CpuEval::Auto
               : a.eval == "kernel" ? driver::CpuEval::Kernel
                                    : driver::CpuEval::Interp;
  return o;
}

}  // namespace csg::cli
