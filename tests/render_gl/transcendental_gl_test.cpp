// The prelude's isin, icos, iexp and ilog (ia_transcendental.glsl) run in a
// real shader through OSMesa on point intervals: every enclosure must hold the
// long double value, and be a few ulps wide (docs/glsl-backend.md). Inputs
// are made in the shader (runs of consecutive floats around the reduction
// boundaries, sweeps over every binade) and read back with the results.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <set>
#include <string>

#include "compiler/backend/glsl/prelude.hpp"
#include "runtime/render/gl/gl_draw.hpp"
#include "tests/render_gl/test_shaders.hpp"

namespace csg::render::gl {
namespace {

std::string fragment_shader() {
  std::set<std::string> emitted;
  std::vector<const backend::glsl::PreludeSection*> sections;
  backend::glsl::collect_sections({"isin", "icos", "iexp", "ilog"}, emitted, sections);
  std::string fs = std::string("#version 450 core\n") + testing::kOutputs + "const bool IA_OUTWARD = true;\n";
  for (const auto* s : sections) fs += s->text + "\n";
  // Row j, column i: mode 0 is the float nearest j * u_step (a reduction
  // boundary) moved by i - w/2 floats; mode 1 is the float with bits
  // u_base + id * u_stride. X = [x, x + u_width] comes back in o_material
  // and o_steps.
  fs += R"(
uniform vec2 u_resolution;
uniform int u_mode, u_base, u_stride;
uniform float u_step, u_sign, u_width;
void main() {
  int w = int(u_resolution.x);
  int i = int(gl_FragCoord.x);
  int j = int(u_resolution.y) - 1 - int(gl_FragCoord.y);
  float x = u_mode == 0 ? intBitsToFloat(floatBitsToInt(float(j) * u_step) + i - w / 2)
                        : intBitsToFloat(u_base + (j * w + i) * u_stride);
  vec2 X = vec2(u_sign * x, u_sign * x + u_width);
  o_color = vec4(isin(X), icos(X));
  o_normal_depth = vec4(iexp(X), ilog(X));
  o_material = X.x;
  o_steps = X.y;
}
)";
  return fs;
}

// The range of sin (phase 0) or cos (phase 1) over [a, b]: the endpoints and
// every extremum j pi/2 inside.
std::pair<long double, long double> trig_range(long double a, long double b, int phase) {
  auto f = [&](long double v) { return phase == 0 ? std::sin(v) : std::cos(v); };
  long double lo = std::min(f(a), f(b)), hi = std::max(f(a), f(b));
  if (b - a >= 7) return {-1, 1};
  if (a == b) return {lo, hi};
  const long double half_pi = 1.570796326794896619231321691639751442L;
  for (long double j = std::ceil(a / half_pi); j * half_pi <= b; ++j) {
    lo = std::min(lo, f(j * half_pi));
    hi = std::max(hi, f(j * half_pi));
  }
  return {lo, hi};
}

// Float ulps at |v| (FLT_MIN's below the normals).
long double ulp_at(long double v) {
  const long double a = std::max(std::fabs(v), static_cast<long double>(std::numeric_limits<float>::min()));
  int e = 0;
  std::frexp(a, &e);  // a = m 2^e, m in [0.5, 1)
  return std::ldexp(1.0L, e - 24);
}

struct Tightness {
  const char* name;
  long double max_ulps = 0;  // widest enclosure in ulps of the value, where |value| >= 2^-4
  long double max_abs = 0;   // widest enclosure, absolutely, where the value is at most 2^4
  long long points = 0;
};

class Transcendental : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string why;
    if (!gl_available(GlApi::OSMesa, &why)) GTEST_FAIL() << "OSMesa GL 4.5 core unavailable: " << why;
    ctx = new GlContext(GlApi::OSMesa);
  }
  static void TearDownTestSuite() {
    delete ctx;
    ctx = nullptr;
  }

  // Checks one function's enclosure [lo, hi] of its range [f0, f1] over
  // [a, b]; measures the width of point enclosures where a is in the range
  // of the own reduction.
  static void check(Tightness& t, float a, float b, float lo, float hi, long double f0, long double f1,
                    bool in_range) {
    ++t.points;
    ASSERT_TRUE(lo <= f0 && f1 <= hi) << t.name << "([" << a << ", " << b << "]) = [" << static_cast<double>(f0)
                                      << ", " << static_cast<double>(f1) << "] outside [" << lo << ", " << hi
                                      << "] (bits of a " << std::hex << std::bit_cast<std::uint32_t>(a) << ")";
    if (!in_range || a != b) return;
    const long double exact = f0;
    const long double width = static_cast<long double>(hi) - lo;
    if (std::fabs(exact) >= 0.0625L && std::isfinite(width)) t.max_ulps = std::max(t.max_ulps, width / ulp_at(exact));
    if (std::fabs(exact) <= 16) t.max_abs = std::max(t.max_abs, width);
  }

  void run(int mode, int base, int stride, float step, float sign, int w, int h, float width = 0) {
    DrawOptions o;
    o.width = w;
    o.height = h;
    const FrameOutputs out = draw_program(*ctx, {testing::kFullScreenVertex, fragment_shader()},
                                          {UniformValue::v2("u_resolution", static_cast<float>(w), static_cast<float>(h)),
                                           UniformValue::i1("u_mode", mode), UniformValue::i1("u_base", base),
                                           UniformValue::i1("u_stride", stride), UniformValue::f1("u_step", step),
                                           UniformValue::f1("u_sign", sign), UniformValue::f1("u_width", width)},
                                          o);
    for (std::size_t p = 0; p < out.material.size(); ++p) {
      const float a = out.material[p], b = out.steps[p];
      if (!std::isfinite(a) || !std::isfinite(b) || !(a <= b)) continue;
      const long double la = a, lb = b;
      const float* c = &out.color[4 * p];
      const float* nd = &out.normal_depth[4 * p];
      const auto [s0, s1] = trig_range(la, lb, 0);
      const auto [c0, c1] = trig_range(la, lb, 1);
      check(sin_t, a, b, c[0], c[1], s0, s1, std::fabs(a) <= 12800);
      check(cos_t, a, b, c[2], c[3], c0, c1, std::fabs(a) <= 12800);
      check(exp_t, a, b, nd[0], nd[1], std::exp(la), std::exp(lb), a >= -87 && a <= 88);
      // Denormals count as 0 (flushed): log's domain starts at FLT_MIN.
      if (a >= std::numeric_limits<float>::min())
        check(log_t, a, b, nd[2], nd[3], std::log(la), std::log(lb), true);
      if (HasFatalFailure()) return;
    }
  }

  static GlContext* ctx;
  static Tightness sin_t, cos_t, exp_t, log_t;
};

GlContext* Transcendental::ctx = nullptr;
Tightness Transcendental::sin_t{"sin"}, Transcendental::cos_t{"cos"}, Transcendental::exp_t{"exp"},
    Transcendental::log_t{"log"};

TEST_F(Transcendental, EnclosuresHoldAndAreAFewUlpsWide) {
  ASSERT_NE(ctx, nullptr);
  for (float sign : {1.0f, -1.0f}) {
    // Around j pi/4 (sin/cos reduction boundaries and zeros), up to the 12800 limit.
    run(0, 0, 0, 0.785398163f, sign, 128, 64);
    run(0, 0, 0, 0.785398163f * 250, sign, 128, 66);
    run(0, 0, 0, 0.785398163f * 16297, sign, 128, 2);  // 12799.9 and beyond
    // Around j ln2/2 (exp's boundaries) up to 88 and past it.
    run(0, 0, 0, 0.346573591f, sign, 128, 258);
    // Around sqrt 2 2^j and 2^j (log's boundaries).
    run(0, 0, 0, 1.41421354f, sign, 128, 2);
    // Every binade: bits 0 .. 0x7f800000 in 65536 steps.
    run(1, 0, 0x7f80, 1, sign, 256, 256);
    // Intervals across the extrema j pi/2, narrow (a few ulps) and wide.
    run(0, 0, 0, 0.785398163f * 250, sign, 128, 66, 0x1p-10f);
    run(0, 0, 0, 0.785398163f, sign, 128, 64, 0x1p-22f);
    run(0, 0, 0, 0.785398163f, sign, 128, 64, 0.01f);
    run(0, 0, 0, 0.785398163f, sign, 128, 64, 2.0f);
  }
  for (const Tightness* t : {&sin_t, &cos_t, &exp_t, &log_t})
    std::cout << t->name << ": " << t->points << " points, widest " << static_cast<double>(t->max_ulps)
              << " ulps (|f| >= 1/16), " << static_cast<double>(t->max_abs) << " absolute (|f| <= 16)\n";
  // The proof's bound e is at most 2.7u |p| (sin), 3.5u (cos), 2.5u (exp),
  // 7u (log) for u = 2^-23: up to 2 e / u ulps of the value's binade each
  // side, plus the 2 outward steps and the rounding of p -+ e. The built-ins
  // gave 2^-10 wide for sin/cos, (3 + 2|x|) ulp for exp, 2^-20 for log.
  EXPECT_LE(sin_t.max_ulps, 2 * (2 * 2.7 + 3));
  EXPECT_LE(cos_t.max_ulps, 2 * (2 * 3.5 + 3));
  EXPECT_LE(exp_t.max_ulps, 2 * (2 * 2.5 + 3));
  EXPECT_LE(log_t.max_ulps, 2 * (2 * 7 + 3));
  EXPECT_LE(sin_t.max_abs, 0x1p-19);
  EXPECT_LE(cos_t.max_abs, 0x1p-19);
}

}  // namespace
}  // namespace csg::render::gl
