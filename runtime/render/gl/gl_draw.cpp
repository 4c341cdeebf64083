#include "runtime/render/gl/gl_draw.hpp"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <limits>
#include <utility>

namespace csg::render::gl {

UniformValue UniformValue::f1(std::string name, float x) {
  UniformValue u{std::move(name), UniformKind::Float, {x, 0, 0}, 0};
  return u;
}
UniformValue UniformValue::i1(std::string name, int x) {
  UniformValue u{std::move(name), UniformKind::Int, {0, 0, 0}, x};
  return u;
}
UniformValue UniformValue::v2(std::string name, float x, float y) {
  UniformValue u{std::move(name), UniformKind::Vec2, {x, y, 0}, 0};
  return u;
}
UniformValue UniformValue::v3(std::string name, float x, float y, float z) {
  UniformValue u{std::move(name), UniformKind::Vec3, {x, y, z}, 0};
  return u;
}

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

constexpr int kOutputs = 4;
constexpr GLenum kFormats[kOutputs] = {GL_RGBA32F, GL_RGBA32F, GL_R32F, GL_R32F};
constexpr int kChannels[kOutputs] = {4, 4, 1, 1};

// The framebuffer and the empty VAO, released however draw_program leaves.
class Target {
 public:
  Target(const GlContext& ctx, int w, int h) : gl_(ctx.gl()) {
    gl_.GenFramebuffers(1, &fbo_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.GenRenderbuffers(kOutputs, rb_);
    GLenum draw[kOutputs];
    for (int k = 0; k < kOutputs; ++k) {
      gl_.BindRenderbuffer(GL_RENDERBUFFER, rb_[k]);
      gl_.RenderbufferStorage(GL_RENDERBUFFER, kFormats[k], w, h);
      const GLenum att = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(k);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, att, GL_RENDERBUFFER, rb_[k]);
      draw[k] = att;
    }
    gl_.DrawBuffers(kOutputs, draw);
    gl_.GenVertexArrays(1, &vao_);
    gl_.BindVertexArray(vao_);
    ctx.check("creating the framebuffer");
    const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw GlError("framebuffer incomplete: status " + std::to_string(status));
  }
  ~Target() {
    gl_.BindVertexArray(0);
    gl_.DeleteVertexArrays(1, &vao_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.DeleteRenderbuffers(kOutputs, rb_);
    gl_.DeleteFramebuffers(1, &fbo_);
  }
  Target(const Target&) = delete;
  Target& operator=(const Target&) = delete;

 private:
  const GlFunctions& gl_;
  GLuint fbo_ = 0, vao_ = 0;
  GLuint rb_[kOutputs] = {0, 0, 0, 0};
};

void set_uniforms(const GlContext& ctx, GLuint program, const std::vector<UniformValue>& uniforms,
                  std::vector<std::string>* skipped) {
  const GlFunctions& gl = ctx.gl();
  for (const UniformValue& u : uniforms) {
    const GLint loc = gl.GetUniformLocation(program, u.name.c_str());
    if (loc < 0) {  // declared but optimized away, or not declared at all
      if (skipped) skipped->push_back(u.name);
      continue;
    }
    switch (u.kind) {
      case UniformKind::Float: gl.Uniform1f(loc, u.v[0]); break;
      case UniformKind::Int: gl.Uniform1i(loc, u.i); break;
      case UniformKind::Vec2: gl.Uniform2f(loc, u.v[0], u.v[1]); break;
      case UniformKind::Vec3: gl.Uniform3f(loc, u.v[0], u.v[1], u.v[2]); break;
    }
    if (gl.GetError() != GL_NO_ERROR)
      throw GlError("uniform " + u.name + ": the value's type does not match the shader's declaration");
  }
}

// Clears to the miss values so a pixel the shader never writes reads as a miss.
void clear_outputs(const GlFunctions& gl) {
  const float inf = std::numeric_limits<float>::infinity();
  const float color[4] = {0, 0, 0, 0}, nd[4] = {0, 0, 0, inf}, mat[4] = {-1, 0, 0, 0}, steps[4] = {0, 0, 0, 0};
  gl.ClearBufferfv(GL_COLOR, 0, color);
  gl.ClearBufferfv(GL_COLOR, 1, nd);
  gl.ClearBufferfv(GL_COLOR, 2, mat);
  gl.ClearBufferfv(GL_COLOR, 3, steps);
}

void read_flipped(const GlFunctions& gl, int k, int w, int h, std::vector<float>& out) {
  const std::size_t row = static_cast<std::size_t>(w) * static_cast<std::size_t>(kChannels[k]);
  const auto rows = static_cast<std::size_t>(h);
  out.resize(row * rows);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(k));
  gl.ReadPixels(0, 0, w, h, kChannels[k] == 4 ? GL_RGBA : GL_RED, GL_FLOAT, out.data());
  // glReadPixels starts at the bottom row; images start at the top.
  for (std::size_t r = 0; r < rows / 2; ++r)
    std::swap_ranges(out.begin() + static_cast<std::ptrdiff_t>(r * row),
                     out.begin() + static_cast<std::ptrdiff_t>((r + 1) * row),
                     out.begin() + static_cast<std::ptrdiff_t>((rows - 1 - r) * row));
}

}  // namespace

FrameOutputs draw_program(GlContext& ctx, const ShaderSources& src, const std::vector<UniformValue>& uniforms,
                          const DrawOptions& options, DrawStats* stats) {
  if (options.width < 1 || options.height < 1) throw GlError("image size must be positive");
  ctx.make_current();
  const auto t0 = Clock::now();
  GlProgram program(ctx, src);
  const double compile_ms = ms_since(t0);
  DrawStats local;
  DrawStats& st = stats ? *stats : local;
  FrameOutputs out = draw_program(ctx, program, uniforms, options, &st);
  st.compile_ms = compile_ms;
  return out;
}

FrameOutputs draw_program(GlContext& ctx, const GlProgram& program, const std::vector<UniformValue>& uniforms,
                          const DrawOptions& options, DrawStats* stats) {
  const int w = options.width, h = options.height;
  if (w < 1 || h < 1) throw GlError("image size must be positive");
  ctx.make_current();
  const int limit = ctx.max_image_size();
  if (w > limit || h > limit)
    throw GlError("image " + std::to_string(w) + "x" + std::to_string(h) + " exceeds the GL limit of " +
                  std::to_string(limit) + " pixels a side");
  const GlFunctions& gl = ctx.gl();
  DrawStats local;
  DrawStats& st = stats ? *stats : local;
  st = DrawStats{};

  Target target(ctx, w, h);
  gl.UseProgram(program.id());
  set_uniforms(ctx, program.id(), uniforms, &st.skipped_uniforms);
  gl.Viewport(0, 0, w, h);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  clear_outputs(gl);
  gl.Enable(GL_SCISSOR_TEST);
  ctx.check("setting up the draw");

  // One pixel first: it pays llvmpipe's JIT, so render_ms is the rays alone.
  auto t0 = Clock::now();
  gl.Scissor(0, h - 1, 1, 1);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.Finish();
  st.first_draw_ms = ms_since(t0);

  // Bands top down, all in one viewport, so gl_FragCoord and the seams match
  // a single draw exactly.
  const int band = options.band_rows > 0 ? options.band_rows : h;
  t0 = Clock::now();
  for (int done = 0; done < h;) {
    const int rows = std::min(band, h - done);
    gl.Scissor(0, h - done - rows, w, rows);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.Finish();
    done += rows;
    ++st.bands;
    if (options.progress) options.progress(done, h);
  }
  st.render_ms = ms_since(t0);
  gl.Disable(GL_SCISSOR_TEST);
  ctx.check("drawing");

  t0 = Clock::now();
  FrameOutputs out;
  out.width = w;
  out.height = h;
  read_flipped(gl, 0, w, h, out.color);
  read_flipped(gl, 1, w, h, out.normal_depth);
  read_flipped(gl, 2, w, h, out.material);
  read_flipped(gl, 3, w, h, out.steps);
  ctx.check("reading back");
  st.readback_ms = ms_since(t0);
  gl.UseProgram(0);
  return out;
}

}  // namespace csg::render::gl
