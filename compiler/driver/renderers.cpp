#include "compiler/driver/renderers.hpp"

#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "compiler/backend/glsl/glsl_backend.hpp"
#include "compiler/ir/interpreter_field.hpp"
#include "compiler/support/internal_error.hpp"
#include "runtime/render/core/instance_walk.hpp"
#include "runtime/render/gl/gl_context.hpp"
#include "runtime/render/gl/gl_shader.hpp"
#include "runtime/render/gl/glsl_render_logic.hpp"

namespace csg::driver {
namespace {

namespace glsl = backend::glsl;

render::gl::GlApi gl_api(const std::string& name) {
  return render::gl::parse_gl_api(name).value_or(render::gl::GlApi::Auto);
}

// The effects the program must compile in: those asked for, and material
// transparency wherever a material has its own.
glsl::GlslOptions glsl_options(const SceneJob& sj) {
  const render::Effects& fx = sj.effects;
  glsl::GlslOptions o;
  o.shadows = fx.shadows;
  o.reflections = fx.reflections > 0;
  bool material_transparency = false;
  for (const ir::MaterialInfo& m : sj.module->materials) material_transparency |= m.transparency > 0;
  o.transparency = fx.transparency > 0 || material_transparency;
  return o;
}

render::ShaderUniformType uniform_type(glsl::UniformType t) {
  switch (t) {
    case glsl::UniformType::Float: return render::ShaderUniformType::Float;
    case glsl::UniformType::Int: return render::ShaderUniformType::Int;
    case glsl::UniformType::Vec2: return render::ShaderUniformType::Vec2;
    case glsl::UniformType::Vec3: return render::ShaderUniformType::Vec3;
  }
  internal_error("glsl: unknown uniform type");
}

render::ShaderProgram shader_program(const SceneJob& sj) { return glsl_program(*sj.module, *sj.scene, glsl_options(sj)); }

// A scene of instances' distinct shapes, each a Field in its own coordinates
// (made by `make` from the job with the shape in place of the scene).
struct ShapeFields {
  std::vector<std::unique_ptr<render::Field>> owned;
  std::vector<const render::Field*> fields;
};
template <class Make> ShapeFields shape_fields(const SceneJob& sj, Make make) {
  ShapeFields out;
  for (const ir::Function* shape : ir::scene_shapes(*sj.module, *sj.scene)) {
    SceneJob one = sj;
    one.scene = shape;
    out.owned.push_back(make(one));
    out.fields.push_back(out.owned.back().get());
  }
  return out;
}

std::unique_ptr<render::Field> interpreter_of(const SceneJob& sj) {
  return ir::interpreter_field(*sj.module, *sj.scene, sj.t, sj.params);
}

}  // namespace

render::ShaderProgram glsl_program(const ir::Module& module, const ir::Function& scene,
                                   const backend::glsl::GlslOptions& options) {
  const glsl::GlslProgram emitted = glsl::emit_glsl(module, scene, options);
  render::ShaderProgram p{emitted.vertex, render::gl::complete_fragment(emitted.fragment), {}};
  for (const glsl::UniformInfo& u : emitted.uniforms) p.uniforms.push_back({u.name, uniform_type(u.type), u.param_index});
  return p;
}

namespace {

bool reference_available(const RendererOptions&, std::string*) { return true; }

// For --stats: ", N instances of K shapes" where the renderer walks them.
std::string instance_note(const SceneJob& sj, bool walked) {
  if (!walked) return "";
  return ", " + std::to_string(sj.scene->instances.size()) + " instances of " +
         std::to_string(ir::scene_shapes(*sj.module, *sj.scene).size()) + " shapes";
}


std::optional<Frame> reference_frame(const SceneJob& sj, const RendererOptions& options, std::ostream&) {
  Frame f;
  render::RenderStats st;
  f.image = render_with_reference(sj, &st, options.threads);
  f.render_ms = st.seconds * 1000;
  f.capped_rays = st.capped_primary;
  char line[320];
  const std::string placed =
      instance_note(sj, render::walks_instances(ir::describe_scene(*sj.module, *sj.scene)));
  std::snprintf(line, sizeof line, "reference%s%s%s: %.3f s, %lld rays, %lld interval evaluations, %lld capped rays",
                placed.empty() ? "" : " (", placed.empty() ? "" : placed.c_str() + 2, placed.empty() ? "" : ")",
                st.seconds, static_cast<long long>(st.rays), static_cast<long long>(st.interval_evals),
                static_cast<long long>(st.capped_rays));
  f.summary = line;
  return f;
}

std::optional<Frame> cpu_frame(const SceneJob& sj, const RendererOptions& options, std::ostream& err) {
  render::CpuOptions cpu;
  cpu.threads = options.threads;
  cpu.region_cull = options.cpu_region_cull;
  cpu.float_boxes = options.cpu_float;
  cpu.refine = options.cpu_refine;
  std::unique_ptr<render::Field> field;
  ShapeFields shapes;
  CpuFieldInfo eval;
  const render::SceneDesc desc = ir::describe_scene(*sj.module, *sj.scene);
  const bool walk = render::walks_instances(desc);
  try {
    if (walk) {  // each shape's Field by the same choice (the first one's is reported)
      bool first = true;
      shapes = shape_fields(sj, [&](const SceneJob& one) {
        CpuFieldInfo info;
        auto f = cpu_field(one, options.cpu_eval, &info, options.cpu_specialize.value_or(false));
        if (first) eval = info;
        else eval.build_ms += info.build_ms;
        first = false;
        return f;
      });
    } else {
      field = cpu_field(sj, options.cpu_eval, &eval, options.cpu_specialize.value_or(false));
    }
  } catch (const std::runtime_error& e) {  // --eval vm where this CPU cannot run it; no C++ compiler for the kernel
    err << "csgc: error: " << e.what() << "\n";
    return std::nullopt;
  }
  // On with the VM (its pruning, on nodes of many rays, pays on deep unions
  // and long tapes), off with the interpreter and the kernel, whose specialize is a clone.
  cpu.specialize = options.cpu_specialize.value_or(eval.eval == CpuEval::Vm);
  // The interpreter evaluates box by box: lookahead's extra boxes would cost it their own time.
  cpu.lookahead = options.cpu_lookahead && eval.eval != CpuEval::Interp;
  Frame f;
  render::CpuStats st;
  f.image = walk ? render::render_cpu_instances(shapes.fields, desc, sj, cpu, &st) : render::render_cpu(*field, desc, sj, cpu, &st);
  f.render_ms = st.seconds * 1000;
  f.compile_ms = eval.build_ms;
  f.capped_rays = st.capped_primary;
  char line[400];
  std::snprintf(line, sizeof line,
                "cpu (%s, %s boxes): %.3f s, %lld rays, %lld interval evaluations, %lld region evaluations (%lld culled), "
                "%lld specializations, %lld capped rays, %lld refined hits%s",
                eval_name(eval.eval), cpu.float_boxes ? "float" : "double", st.seconds, static_cast<long long>(st.rays),
                static_cast<long long>(st.interval_evals), static_cast<long long>(st.region_evals), static_cast<long long>(st.regions_culled),
                static_cast<long long>(st.specializations), static_cast<long long>(st.capped_rays),
                static_cast<long long>(st.refined_primary), instance_note(sj, walk).c_str());
  f.summary = line + kernel_build_note(eval);
  return f;
}

std::optional<Frame> embree_frame(const SceneJob& sj, const RendererOptions& options, std::ostream& err) {
  render::EmbreeOptions eo;
  eo.threads = options.threads;
  eo.packets = options.embree_packets;
  Frame f;
  render::EmbreeStats st;
  try {
    f.image = render_with_embree(sj, eo, &st);
  } catch (const std::runtime_error& e) {  // Embree could not make a device or build the scene
    err << "csgc: error: " << e.what() << "\n";
    return std::nullopt;
  }
  f.render_ms = st.seconds * 1000;
  f.capped_rays = st.capped_primary;
  char line[256];
  const std::string placed = instance_note(sj, render::walks_instances(ir::describe_scene(*sj.module, *sj.scene)));
  std::snprintf(line, sizeof line, "embree (%s%s): %.3f s, %lld rays, %lld interval evaluations, %lld capped rays",
                eo.packets ? "8-ray packets" : "single rays", placed.c_str(), st.seconds, static_cast<long long>(st.rays),
                static_cast<long long>(st.interval_evals), static_cast<long long>(st.capped_rays));
  f.summary = line;
  return f;
}

bool glsl_available(const RendererOptions& options, std::string* why) {
  std::string reason;
  if (render::gl_available(gl_api(options.gl), &reason)) return true;
  if (why) *why = "the glsl backend needs a GL 4.5 context: " + reason + " (try --backend reference)";
  return false;
}

std::optional<Frame> glsl_frame(const SceneJob& sj, const RendererOptions& options, std::ostream& err) {
  Frame f;
  render::GlRenderStats st;
  render::GlRenderOptions gl_options;
  gl_options.api = gl_api(options.gl);
  gl_options.session = options.gl_session;
  try {
    f.image = render_with_glsl(sj, &st, gl_options);
  } catch (const render::gl::GlError& e) {
    err << "csgc: error: OpenGL (--gl " << options.gl << ") failed: " << e.what() << "\n";
    return std::nullopt;
  }
  f.render_ms = st.render_ms + st.readback_ms;
  f.compile_ms = st.compile_ms;
  f.capped_rays = st.capped_rays;
  char line[256];
  std::snprintf(line, sizeof line, "glsl (%s, %s): compile %.0f ms%s, render %.0f ms, readback %.0f ms, %lld capped rays",
                st.gl_route.c_str(), st.gl_renderer.c_str(), st.compile_ms,
                st.program_reused ? " (program reused)" : "", st.render_ms, st.readback_ms,
                static_cast<long long>(st.capped_rays));
  f.summary = line;
  return f;
}

}  // namespace

image::Image render_with_reference(const SceneJob& sj, render::RenderStats* stats, unsigned threads) {
  if (!sj.module || !sj.scene) {
    if (stats) *stats = render::RenderStats{};
    return {};
  }
  const render::SceneDesc desc = ir::describe_scene(*sj.module, *sj.scene);
  if (render::walks_instances(desc))  // each distinct shape's Field, placed by the walk
    return render::render_reference_instances(shape_fields(sj, interpreter_of).fields, desc, sj, stats, threads);
  const auto field = interpreter_of(sj);
  return render::render_reference(*field, desc, sj, stats, threads);
}

image::Image render_with_cpu(const SceneJob& sj, const render::CpuOptions& options, render::CpuStats* stats,
                             CpuEval eval) {
  if (!sj.module || !sj.scene) {
    if (stats) *stats = render::CpuStats{};
    return {};
  }
  const render::SceneDesc desc = ir::describe_scene(*sj.module, *sj.scene);
  if (render::walks_instances(desc)) {
    const ShapeFields shapes = shape_fields(sj, [&](const SceneJob& one) { return cpu_field(one, eval); });
    return render::render_cpu_instances(shapes.fields, desc, sj, options, stats);
  }
  const auto field = cpu_field(sj, eval);
  return render::render_cpu(*field, desc, sj, options, stats);
}

image::Image render_with_embree(const SceneJob& sj, const render::EmbreeOptions& options, render::EmbreeStats* stats) {
  if (!sj.module || !sj.scene) {
    if (stats) *stats = render::EmbreeStats{};
    return {};
  }
  const render::SceneDesc desc = ir::describe_scene(*sj.module, *sj.scene);
  // Each distinct shape's Field, placed by Embree's instances (a point colour
  // is the flattened union's alone: PlacedField has none).
  if (render::walks_instances(desc))
    return render::render_embree_instances(shape_fields(sj, interpreter_of).fields, desc, sj, options, stats);
  const auto field = interpreter_of(sj);
  return render::render_embree(*field, desc, sj, options, stats);
}

image::Image render_with_glsl(const SceneJob& sj, render::GlRenderStats* stats, const render::GlRenderOptions& options) {
  if (!sj.module || !sj.scene) throw std::invalid_argument("render job without a module or scene");
  const render::SceneDesc desc = ir::describe_scene(*sj.module, *sj.scene);
  // Checked before emitting, as the renderer would, so a bad job is never blamed on the backend.
  if (!sj.params.empty() && sj.params.size() != desc.params.size())
    throw std::invalid_argument("render job has " + std::to_string(sj.params.size()) + " param values for " +
                                std::to_string(desc.params.size()) + " params");
  const render::ShaderProgram program = shader_program(sj);
  render::GlRenderStats local;
  render::GlRenderStats& st = stats ? *stats : local;
  try {
    return render::render_glsl(program, desc, sj, &st, options);
  } catch (const render::gl::ShaderError& e) {
    internal_error("the GLSL backend's program fails to build on " + st.gl_renderer + ": " + e.what());
  } catch (const std::logic_error& e) {
    if (dynamic_cast<const std::invalid_argument*>(&e)) throw;
    internal_error(std::string("GLSL backend: ") + e.what());
  }
}

const std::vector<Renderer>& renderers() {
  static const std::vector<Renderer> all{
      {"glsl", "OpenGL, headless: see --gl", true, 0x1p-24, 0x1p-11, glsl_available, glsl_frame, false},
      {"reference", "CPU, double precision", false, 0x1p-53, 0, reference_available, reference_frame, true},
      // Float traits: --precision float evaluates float boxes (sound intervals,
      // no trig error); double, the default, is tighter, within the same tolerances.
      {"cpu", "CPU: threads, 8-ray packets, region culling, float or double boxes (--precision)", true, 0x1p-24, 0,
       reference_available, cpu_frame, true},
      {"embree", "CPU, double precision: Embree user geometry, 8-ray packets", false, 0x1p-53, 0, reference_available,
       embree_frame, true},
  };
  return all;
}

void shade_by_gradient(image::Image& img) {
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i) {
      if (!img.hit(i, j)) continue;
      const std::size_t k = img.index(i, j);
      for (std::size_t c = 0; c < 3; ++c) img.rgba[4 * k + c] = 0.5f + 0.5f * img.normal[3 * k + c];
    }
}

const Renderer* find_renderer(const std::string& name) {
  for (const Renderer& r : renderers())
    if (name == r.name) return &r;
  return nullptr;
}

std::vector<std::string> renderer_names() {
  std::vector<std::string> names;
  for (const Renderer& r : renderers()) names.emplace_back(r.name);
  return names;
}

}  // namespace csg::driver
