#include "runtime/render/gl/glsl_renderer.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "csg/interval/fp.hpp"
#include "runtime/render/gl/gl_draw.hpp"

namespace csg::render {
namespace {

using gl::UniformValue;

float f(double x) { return static_cast<float>(x); }

[[noreturn]] void bad_program(const std::string& what) {
  throw std::logic_error("GLSL program and renderer disagree: " + what);
}

double param_value(const SceneDesc& scene, const RenderJob& job, int index) {
  const auto& params = scene.params;
  if (index < 0 || static_cast<std::size_t>(index) >= params.size())
    bad_program("uniform for param index " + std::to_string(index) + " of " + std::to_string(params.size()));
  const auto i = static_cast<std::size_t>(index);
  return job.params.empty() ? params[i].default_value : job.params[i];
}

UniformValue uniform_value(const ShaderUniform& u, const SceneDesc& scene, const RenderJob& job,
                           const CameraFrame& fr) {
  const auto vec3 = [&](Vec3 v) { return UniformValue::v3(u.name, f(v.x), f(v.y), f(v.z)); };
  UniformValue v;
  const auto enclosure = [&](double d) {
    const ia::FloatBounds r = ia::flushed_float_enclosure(d, d);
    return UniformValue::v2(u.name, r.lo, r.hi);
  };
  if (u.param_index >= 0) v = enclosure(param_value(scene, job, u.param_index));
  else if (u.name == "u_resolution") v = UniformValue::v2(u.name, f(job.width), f(job.height));
  else if (u.name == "u_eye") v = vec3(fr.eye);
  else if (u.name == "u_right") v = vec3(fr.right);
  else if (u.name == "u_up") v = vec3(fr.up);
  else if (u.name == "u_forward") v = vec3(fr.forward);
  else if (u.name == "u_tan_half_fov") v = UniformValue::f1(u.name, f(fr.tan_half_fov));
  else if (u.name == "u_ortho_half_width") v = UniformValue::f1(u.name, f(fr.ortho_half_width));
  else if (u.name == "u_eps") v = UniformValue::f1(u.name, f(job.eps));
  else if (u.name == "u_shadow_eps") v = UniformValue::f1(u.name, f(job.shadow_eps));
  else if (u.name == "u_max_steps") v = UniformValue::i1(u.name, job.max_steps);
  else if (u.name == "u_open_bounds") v = UniformValue::i1(u.name, job.open_bounds ? 1 : 0);
  else if (u.name == "u_time") v = enclosure(job.t);
  else if (u.name == "u_reflections") v = UniformValue::i1(u.name, job.effects.reflections);
  else if (u.name == "u_transparency") v = UniformValue::f1(u.name, f(job.effects.transparency));
  else bad_program("declared uniform " + u.name + ", which the renderer does not know");

  const gl::UniformKind want = u.type == ShaderUniformType::Float  ? gl::UniformKind::Float
                               : u.type == ShaderUniformType::Int  ? gl::UniformKind::Int
                               : u.type == ShaderUniformType::Vec2 ? gl::UniformKind::Vec2
                                                                   : gl::UniformKind::Vec3;
  if (want != v.kind) bad_program("declared uniform " + u.name + " with an unexpected type");
  return v;
}

void check_job(const SceneDesc& scene, const RenderJob& job) {
  if (job.width < 1 || job.height < 1) throw std::invalid_argument("render job with an empty image");
  if (!job.params.empty() && job.params.size() != scene.params.size())
    throw std::invalid_argument("render job has " + std::to_string(job.params.size()) + " param values for " +
                                std::to_string(scene.params.size()) + " params");
  if (job.max_steps < 1) throw std::invalid_argument("render job with max_steps < 1");
}
image::Image to_image(const gl::FrameOutputs& o, GlRenderStats& st) {
  image::Image img(o.width, o.height);
  img.rgba = o.color;
  const std::size_t n = static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.height);
  for (std::size_t p = 0; p < n; ++p) {
    const float m = o.material[p];
    const bool hit = m >= 0;  // -1 (or NaN, never expected) is a miss
    img.material[p] = hit ? static_cast<std::uint32_t>(m) : image::kNoMaterial;
    img.depth[p] = o.normal_depth[4 * p + 3];
    for (std::size_t c = 0; c < 3; ++c) img.normal[3 * p + c] = hit ? o.normal_depth[4 * p + c] : 0.0f;
    const float s = o.steps[p];
    if (s < 0) ++st.capped_rays;
    st.total_steps += std::fabs(static_cast<double>(s));
  }
  return img;
}

}  // namespace

image::Image render_glsl(const ShaderProgram& program, const SceneDesc& scene, const RenderJob& job,
                         GlRenderStats* stats, const GlRenderOptions& options) {
  check_job(scene, job);
  GlRenderStats local;
  GlRenderStats& st = stats ? *stats : local;
  st = GlRenderStats{};

  const CameraFrame frame = camera_frame(job.camera);
  std::vector<UniformValue> uniforms;
  for (const ShaderUniform& u : program.uniforms) uniforms.push_back(uniform_value(u, scene, job, frame));

  const auto t0 = std::chrono::steady_clock::now();
  std::optional<gl::GlContext> own;
  gl::GlContext& ctx = options.session ? options.session->context() : own.emplace(options.api);
  st.context_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  st.gl_renderer = ctx.renderer();
  st.gl_version = ctx.version();
  st.gl_api = gl::gl_api_name(ctx.api());
  st.gl_route = ctx.route();

  gl::DrawOptions draw;
  draw.width = job.width;
  draw.height = job.height;
  draw.band_rows = options.band_rows;
  draw.progress = options.progress;
  gl::DrawStats ds;
  const gl::ShaderSources src{program.vertex, program.fragment};
  gl::FrameOutputs out;
  if (options.session) {
    const auto t1 = std::chrono::steady_clock::now();
    bool built = false;
    const gl::GlProgram& linked = options.session->program(src, &built);
    const double link_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    out = gl::draw_program(ctx, linked, uniforms, draw, &ds);
    ds.compile_ms = built ? link_ms : 0;
    st.program_reused = !built;
  } else {
    out = gl::draw_program(ctx, src, uniforms, draw, &ds);
  }
  st.compile_ms = ds.compile_ms + ds.first_draw_ms;
  st.first_draw_ms = ds.first_draw_ms;
  st.render_ms = ds.render_ms;
  st.readback_ms = ds.readback_ms;
  return to_image(out, st);
}

}  // namespace csg::render
