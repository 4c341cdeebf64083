// The GL pipeline with hand-written programs, through OSMesa and through EGL:
// exact readback, row order, seam-free bands, uniforms, clean shader errors.
#include "runtime/render/gl/gl_draw.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <ostream>

#include "runtime/render/core/camera.hpp"
#include "tests/render_gl/test_shaders.hpp"

namespace csg::render::gl {

// Readable ctest names (gtest would print the enum's number).
void PrintTo(GlApi api, std::ostream* os) { *os << gl_api_name(api); }

namespace {

using testing::kFullScreenVertex;

ShaderSources program(const char* body) {
  return {kFullScreenVertex, std::string("#version 450 core\n") + testing::kOutputs + body};
}

class GlDraw : public ::testing::TestWithParam<GlApi> {
 protected:
  void SetUp() override {
    std::string why;
    ASSERT_TRUE(gl_available(GetParam(), &why)) << gl_api_name(GetParam()) << " GL 4.5 core unavailable: " << why;
    ctx = std::make_unique<GlContext>(GetParam());
  }
  FrameOutputs draw(const ShaderSources& src, int w, int h, int band_rows, std::vector<UniformValue> u = {},
                    DrawStats* stats = nullptr) {
    u.push_back(UniformValue::v2("u_resolution", static_cast<float>(w), static_cast<float>(h)));
    DrawOptions o;
    o.width = w;
    o.height = h;
    o.band_rows = band_rows;
    return draw_program(*ctx, src, u, o, stats);
  }
  std::unique_ptr<GlContext> ctx;
};

TEST_P(GlDraw, ContextIsCore45) {
  EXPECT_EQ(ctx->api(), GetParam());
  EXPECT_NE(ctx->version().find("4.5"), std::string::npos) << ctx->version();
  EXPECT_FALSE(ctx->renderer().empty());
  EXPECT_GE(ctx->max_image_size(), 4096);
  EXPECT_NE(gl_info(GetParam()).find("4.5"), std::string::npos) << gl_info(GetParam());
  EXPECT_EQ(gl_info(GetParam()).rfind(ctx->route() + ": ", 0), 0u) << gl_info(GetParam());
}

TEST_P(GlDraw, ReadsEveryOutputExactlyTopRowFirst) {
  const int w = 37, h = 53;
  const FrameOutputs out = draw(program(testing::kPatternBody), w, h, 128);
  ASSERT_EQ(out.width, w);
  ASSERT_EQ(out.height, h);
  const float inf = std::numeric_limits<float>::infinity();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const int id = j * w + i;
      const auto p = static_cast<std::size_t>(id);
      const bool miss = (i + j) % 3 == 0;
      SCOPED_TRACE("pixel " + std::to_string(i) + "," + std::to_string(j));
      ASSERT_EQ(out.color[4 * p + 0], static_cast<float>(i));
      ASSERT_EQ(out.color[4 * p + 1], static_cast<float>(j));
      ASSERT_EQ(out.color[4 * p + 2], static_cast<float>(id));
      ASSERT_EQ(out.color[4 * p + 3], 0.25f);
      ASSERT_EQ(std::bit_cast<std::uint32_t>(out.normal_depth[4 * p + 0]), 0x3f800001u + static_cast<unsigned>(id));
      ASSERT_EQ(out.normal_depth[4 * p + 1], -static_cast<float>(j));
      ASSERT_EQ(out.normal_depth[4 * p + 2], 0.375f);
      ASSERT_EQ(out.normal_depth[4 * p + 3], miss ? inf : static_cast<float>(id) * 0.5f + 0.125f);
      ASSERT_EQ(out.material[p], miss ? -1.0f : static_cast<float>(id % 7));
      ASSERT_EQ(out.steps[p], id % 5 == 0 ? -static_cast<float>(id) - 1.0f : static_cast<float>(id));
    }
}

TEST_P(GlDraw, BandsAreSeamFree) {
  const int w = 29, h = 61;
  DrawStats one_stats, banded_stats;
  const FrameOutputs one = draw(program(testing::kPatternBody), w, h, 0, {}, &one_stats);
  const FrameOutputs banded = draw(program(testing::kPatternBody), w, h, 7, {}, &banded_stats);
  EXPECT_EQ(one_stats.bands, 1);
  EXPECT_EQ(banded_stats.bands, 9);  // ceil(61 / 7)
  auto same_bits = [](const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (std::bit_cast<std::uint32_t>(a[k]) != std::bit_cast<std::uint32_t>(b[k])) return false;
    return true;
  };
  EXPECT_TRUE(same_bits(one.color, banded.color));
  EXPECT_TRUE(same_bits(one.normal_depth, banded.normal_depth));
  EXPECT_TRUE(same_bits(one.material, banded.material));
  EXPECT_TRUE(same_bits(one.steps, banded.steps));
}

TEST_P(GlDraw, ProgressReportsEveryBandTopDown) {
  std::vector<int> seen;
  DrawOptions o;
  o.width = 8;
  o.height = 20;
  o.band_rows = 6;
  o.progress = [&](int done, int total) {
    EXPECT_EQ(total, 20);
    seen.push_back(done);
  };
  draw_program(*ctx, program(testing::kPatternBody), {UniformValue::v2("u_resolution", 8, 20)}, o);
  EXPECT_EQ(seen, (std::vector<int>{6, 12, 18, 20}));
}

TEST_P(GlDraw, SetsUniformsAndSkipsInactiveOnes) {
  const char* body = R"(
uniform vec2 u_resolution;
uniform vec3 u_eye;
uniform float u_time;
uniform int u_max_steps;
uniform float u_param_r;
uniform float u_unused;
void main() {
  o_color = vec4(u_eye, u_time);
  o_normal_depth = vec4(u_resolution, float(u_max_steps), u_param_r);
  o_material = 1.0;
  o_steps = 0.0;
}
)";
  DrawStats stats;
  const FrameOutputs out =
      draw(program(body), 3, 2, 128,
           {UniformValue::v3("u_eye", 1.5f, -2.25f, 1e-7f), UniformValue::f1("u_time", 0.1f),
            UniformValue::i1("u_max_steps", 20000), UniformValue::f1("u_param_r", -3.0f),
            UniformValue::f1("u_unused", 9.0f), UniformValue::f1("u_not_declared", 1.0f)},
           &stats);
  for (std::size_t p = 0; p < 6; ++p) {
    EXPECT_EQ(out.color[4 * p + 0], 1.5f);
    EXPECT_EQ(out.color[4 * p + 1], -2.25f);
    EXPECT_EQ(out.color[4 * p + 2], 1e-7f);
    EXPECT_EQ(out.color[4 * p + 3], 0.1f);
    EXPECT_EQ(out.normal_depth[4 * p + 0], 3.0f);
    EXPECT_EQ(out.normal_depth[4 * p + 1], 2.0f);
    EXPECT_EQ(out.normal_depth[4 * p + 2], 20000.0f);
    EXPECT_EQ(out.normal_depth[4 * p + 3], -3.0f);
  }
  EXPECT_EQ(stats.skipped_uniforms, (std::vector<std::string>{"u_unused", "u_not_declared"}));
}

TEST_P(GlDraw, UniformTypeMismatchIsAnError) {
  const char* body = R"(
uniform vec2 u_resolution;
uniform int u_max_steps;
void main() { o_color = vec4(float(u_max_steps)); o_normal_depth = vec4(0.0); o_material = 0.0; o_steps = 0.0; }
)";
  try {
    draw(program(body), 2, 2, 128, {UniformValue::f1("u_max_steps", 1.0f)});
    FAIL() << "no error";
  } catch (const GlError& e) {
    EXPECT_NE(std::string(e.what()).find("u_max_steps"), std::string::npos) << e.what();
  }
}

TEST_P(GlDraw, SphereMatchesTheAnalyticHitMaskAndDepth) {
  Camera cam;
  cam.eye = {0.4, 1.1, 3.2};
  cam.fov_deg = 45;
  const CameraFrame f = camera_frame(cam);
  const int w = 64, h = 48;
  auto v3 = [](const char* n, Vec3 v) {
    return UniformValue::v3(n, static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
  };
  DrawStats stats;
  const FrameOutputs out =
      draw(program(testing::kSphereBody), w, h, 16,
           {v3("u_eye", f.eye), v3("u_right", f.right), v3("u_up", f.up), v3("u_forward", f.forward),
            UniformValue::f1("u_tan_half_fov", static_cast<float>(f.tan_half_fov))},
           &stats);
  int hits = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const Ray r = primary_ray(f, w, h, i, j);
      const double b = dot(r.origin, r.dir);
      const double disc = b * b - (dot(r.origin, r.origin) - 1);
      const auto p = static_cast<std::size_t>(j * w + i);
      SCOPED_TRACE("pixel " + std::to_string(i) + "," + std::to_string(j));
      if (std::fabs(disc) < 1e-3) continue;  // float and double may disagree on the silhouette
      const bool hit = disc > 0;
      hits += hit;
      ASSERT_EQ(out.material[p] >= 0, hit);
      if (!hit) {
        ASSERT_TRUE(std::isinf(out.normal_depth[4 * p + 3]));
        continue;
      }
      ASSERT_NEAR(out.normal_depth[4 * p + 3], -b - std::sqrt(disc), 1e-4);
    }
  EXPECT_GT(hits, 200);
  EXPECT_GT(stats.compile_ms, 0);
  EXPECT_GT(stats.first_draw_ms, 0);
}

TEST_P(GlDraw, CompileErrorQuotesTheLogAndLine) {
  const std::string fragment = std::string("#version 450 core\n") + testing::kOutputs +
                               "void main() {\n  o_color = vec4(undefined_thing);\n}\n";
  try {
    draw({kFullScreenVertex, fragment}, 4, 4, 128);
    FAIL() << "no error";
  } catch (const ShaderError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.stage(), "fragment");
    EXPECT_NE(e.log().find("undefined_thing"), std::string::npos) << e.log();
    EXPECT_NE(what.find("8 |   o_color = vec4(undefined_thing);"), std::string::npos) << what;
  }
  // The context stays usable.
  const FrameOutputs out = draw(program(testing::kPatternBody), 4, 4, 128);
  EXPECT_EQ(out.color[4 * 5 + 2], 5.0f);
}

TEST_P(GlDraw, LinkErrorIsAShaderError) {
  const std::string fragment = std::string("#version 450 core\n") + testing::kOutputs + "void helper() {}\n";
  try {
    draw({kFullScreenVertex, fragment}, 4, 4, 128);
    FAIL() << "no error";
  } catch (const ShaderError& e) {
    EXPECT_EQ(e.stage(), "link") << e.what();
  }
}

TEST_P(GlDraw, RejectsBadSizes) {
  EXPECT_THROW(draw(program(testing::kPatternBody), 0, 4, 128), GlError);
  EXPECT_THROW(draw(program(testing::kPatternBody), 4, 1 << 20, 128), GlError);
}

INSTANTIATE_TEST_SUITE_P(Api, GlDraw, ::testing::Values(GlApi::OSMesa, GlApi::Egl),
                         [](const ::testing::TestParamInfo<GlApi>& p) { return std::string(gl_api_name(p.param)); });

TEST(QuoteLogLines, PicksTheLinesMesaAndNvidiaLogsName) {
  const std::string src = "a\nb\nc\nd\n";
  EXPECT_EQ(quote_log_lines(src, "0:3(5): error: x\n0:3(7): error: y\n0:1(1): warning\n"),
            "  3 | c\n  1 | a\n");
  EXPECT_EQ(quote_log_lines(src, "0(2) : error C0000: z\n"), "  2 | b\n");
  EXPECT_EQ(quote_log_lines(src, "0:99(1): error\nno location\n"), "");
}

}  // namespace
}  // namespace csg::render::gl
