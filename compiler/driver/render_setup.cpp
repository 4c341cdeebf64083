#include "compiler/driver/render_setup.hpp"

#include <cmath>
#include <ostream>

#include "compiler/driver/numbers.hpp"
#include "compiler/driver/renderers.hpp"
#include "compiler/driver/scene_bounds.hpp"
#include "compiler/ir/interpreter.hpp"
#include "compiler/ir/printer.hpp"

namespace csg::driver {

std::optional<std::vector<double>> resolve_params(const ir::Module& m, const std::vector<std::string>& assignments,
                                                  std::string& error) {
  std::vector<double> values = ir::default_params(m);
  for (const std::string& a : assignments) {
    auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      error = "--param '" + a + "': expected NAME=VALUE";
      return std::nullopt;
    }
    std::string name = a.substr(0, eq);
    auto value = parse_number(a.substr(eq + 1));
    if (!value || !std::isfinite(*value)) {
      error = "--param " + name + ": '" + a.substr(eq + 1) + "' is not a finite number";
      return std::nullopt;
    }
    std::size_t i = 0;
    while (i < m.params.size() && m.params[i].name != name) ++i;
    if (i == m.params.size()) {
      std::string known;
      for (const auto& p : m.params) known += (known.empty() ? "" : ", ") + p.name;
      error = "--param " + name + ": no such parameter (parameters: " + (known.empty() ? "none" : known) +
              ") [unknown-param]";
      return std::nullopt;
    }
    const ir::ParamInfo& p = m.params[i];
    if (*value < p.lo || *value > p.hi) {
      error = "--param " + name + "=" + a.substr(eq + 1) + ": outside the declared range [" + ir::format_number(p.lo) +
              ", " + ir::format_number(p.hi) + "] [param-value-out-of-range]";
      return std::nullopt;
    }
    values[i] = *value;
  }
  return values;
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

namespace {

// A scene without bounds is cast in its proven box (an empty shape keeps the
// default box: nothing is there to frame); its warnings go to err.
void use_proven_bounds(Compilation& c, const ir::Function& scene, const SceneJob& job, std::ostream& err) {
  const std::size_t seen = c.diags.warnings().size();
  const ir::ProvenBounds proven = prove_scene_bounds(c, scene, job.t, job.params);
  for (std::size_t i = seen; i < c.diags.warnings().size(); ++i) c.diags.print(err, c.diags.warnings()[i]);
  if (proven.empty) return;
  ir::Function& fn = c.module->scenes[static_cast<std::size_t>(&scene - c.module->scenes.data())];
  for (int k = 0; k < 3; ++k) {
    fn.bounds_lo[k] = proven.box.lo[k];
    fn.bounds_hi[k] = proven.box.hi[k];
  }
}

}  // namespace

std::optional<SceneJob> make_job(Compilation& c, const RenderRequest& a, std::ostream& err) {
  const ir::Function* scene = select_scene(c, a.scene);
  if (!scene) {
    c.diags.print(err);
    return std::nullopt;
  }
  SceneJob job;
  job.module = &*c.module;
  job.scene = scene;
  if (!parse_size(a.size, job.width, job.height)) {
    err << "csgc: error: --size '" << a.size << "': expected WxH, each 1..16384\n";
    return std::nullopt;
  }
  auto eps = parse_eps(a.eps);
  auto shadow_eps = parse_eps(a.shadow_eps);
  if (!eps || !shadow_eps) {
    err << "csgc: error: --" << (eps ? "shadow-eps" : "eps") << " '" << (eps ? a.shadow_eps : a.eps)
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
    err << "csgc: error: " << error << "\n";
    return std::nullopt;
  }
  job.params = std::move(*params);
  if (!scene->instances.empty()) {
    const std::size_t seen = c.diags.warnings().size();
    prove_instance_bounds(c, *scene, job.t, job.params);
    for (std::size_t i = seen; i < c.diags.warnings().size(); ++i) c.diags.print(err, c.diags.warnings()[i]);
  } else if (!scene->bounds_declared) {
    use_proven_bounds(c, *scene, job, err);
  }
  job.camera = render::default_camera(scene->bounds_lo, scene->bounds_hi, job.width, job.height);
  if (!a.camera.empty()) {
    auto cam = render::parse_camera(a.camera, job.camera, error);
    if (!cam) {
      err << "csgc: error: " << error << "\n";
      return std::nullopt;
    }
    job.camera = *cam;
  }
  job.effects.shadows = a.shadows;
  job.effects.reflections = a.reflections;
  job.effects.transparency = a.transparency;
  job.open_bounds = a.open_bounds;
  return job;
}

std::optional<PreparedRender> prepare_render(const RenderRequest& a, std::ostream& err, bool* usage_error) {
  const Renderer* renderer = find_renderer(a.renderer);
  if (!renderer) {
    err << "csgc: error: unknown renderer '" << a.renderer << "'\n";
    return std::nullopt;
  }
  std::string why;
  if (!renderer->available(RendererOptions{a.gl, 0}, &why)) {
    err << "csgc: error: " << why << "\n";
    return std::nullopt;
  }
  PreparedRender p;
  CompileOptions options;
  options.sandbox_dir = a.sandbox;
  options.optimize_scenes_of_instances = !(a.renders && renderer->walks_instances);
  p.compilation = compile_file(a.file, options);
  if (!p.compilation->ok()) {
    p.compilation->diags.print(err);
    return std::nullopt;
  }
  if (std::string bad = unknown_scene_message(*p.compilation->module, a.scene); !bad.empty()) {
    err << "csgc: error: " << bad << "\n";
    if (usage_error) *usage_error = true;
    return std::nullopt;
  }
  auto job = make_job(*p.compilation, a, err);
  if (!job) return std::nullopt;
  p.job = *job;
  return p;
}

SceneJob scene_job(const ir::Module& module, const ir::Function& scene, int width, int height) {
  SceneJob job;
  job.module = &module;
  job.scene = &scene;
  job.width = width;
  job.height = height;
  job.camera = render::default_camera(scene.bounds_lo, scene.bounds_hi, width, height);
  return job;
}

}  // namespace csg::driver
