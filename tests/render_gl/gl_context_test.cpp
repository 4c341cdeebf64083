// Choosing the GL API at run time: what each route gives here, what auto
// picks, that OSMesa and EGL contexts coexist, and clean errors.
#include "runtime/render/gl/gl_context.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>


#include "runtime/render/gl/egl_library.hpp"
#include "runtime/render/gl/gl_binding.hpp"
#include "runtime/render/gl/gl_draw.hpp"
#include "runtime/render/gl/osmesa_library.hpp"
#include "tests/render_gl/test_shaders.hpp"

namespace csg::render::gl {
namespace {

// Whether EGL offers a hardware device here (never on the CI machine).
bool egl_gpu(std::string* why = nullptr) {
  try {
    GlContext probe(GlApi::Auto);
    if (why) *why = "auto took " + probe.route();
    return probe.api() == GlApi::Egl;
  } catch (const GlError& e) {
    if (why) *why = e.what();
    return false;
  }
}

FrameOutputs pattern(GlContext& ctx, int w, int h) {
  DrawOptions o;
  o.width = w;
  o.height = h;
  o.band_rows = 5;
  const ShaderSources src{testing::kFullScreenVertex,
                          std::string("#version 450 core\n") + testing::kOutputs + testing::kPatternBody};
  return draw_program(ctx, src, {UniformValue::v2("u_resolution", static_cast<float>(w), static_cast<float>(h))}, o);
}

TEST(GlApiNames, RoundTrip) {
  for (GlApi a : {GlApi::Auto, GlApi::OSMesa, GlApi::Egl}) EXPECT_EQ(parse_gl_api(gl_api_name(a)), a);
  EXPECT_EQ(parse_gl_api("glx"), std::nullopt);
  EXPECT_EQ(parse_gl_api("EGL"), std::nullopt);
  EXPECT_EQ(parse_gl_api("window"), std::nullopt);  // adopted only, never asked for by name
}

// The viewer's route: a context someone else made current (here OSMesa's),
// adopted through its GetProcAddress, draws like the one that made it.
GlProc osmesa_proc(const char* name) { return reinterpret_cast<GlProc>(osmesa_library().GetProcAddress(name)); }
GlProc no_proc(const char*) { return nullptr; }

TEST(GlContexts, AdoptsTheCurrentContext) {
  GlContext made(GlApi::OSMesa);
  GlContext adopted(&osmesa_proc, "adopted for the test");
  EXPECT_EQ(adopted.api(), GlApi::Window);
  EXPECT_EQ(adopted.route(), "adopted for the test");
  EXPECT_EQ(adopted.renderer(), made.renderer());
  const FrameOutputs a = pattern(adopted, 7, 5), b = pattern(made, 7, 5);
  EXPECT_EQ(a.color, b.color);
  EXPECT_THROW(GlContext(&no_proc, "nothing"), GlError);
}

TEST(GlContexts, OsmesaRoute) {
  GlContext ctx(GlApi::OSMesa);
  EXPECT_EQ(ctx.api(), GlApi::OSMesa);
  EXPECT_EQ(ctx.route(), "OSMesa");
  EXPECT_NE(ctx.version().find("4.5"), std::string::npos) << ctx.version();
}

TEST(GlContexts, EglRouteIsCore45) {
  std::string why;
  ASSERT_TRUE(egl_available(&why)) << why;
  GlContext ctx(GlApi::Egl);
  EXPECT_EQ(ctx.api(), GlApi::Egl);
  EXPECT_EQ(ctx.route().rfind("EGL ", 0), 0u) << ctx.route();
  EXPECT_NE(ctx.version().find("4.5"), std::string::npos) << ctx.version();
  EXPECT_NE(ctx.version().find("Core"), std::string::npos) << ctx.version();
  if (!egl_gpu()) {
    EXPECT_EQ(ctx.route().rfind("EGL surfaceless", 0), 0u) << ctx.route();
  }
  EXPECT_EQ(gl_info(GlApi::Egl).rfind(ctx.route() + ": ", 0), 0u) << gl_info(GlApi::Egl);
}

// Without a GPU, auto must not settle for EGL's software device: OSMesa is
// the software route. With one, auto must take it.
TEST(GlContexts, AutoPicksOsmesaWithoutAGpu) {
  std::string why;
  const bool gpu = egl_gpu(&why);
  GlContext ctx(GlApi::Auto);
  if (gpu) {
    EXPECT_EQ(ctx.api(), GlApi::Egl) << why;
    EXPECT_EQ(ctx.route().rfind("EGL device", 0), 0u) << ctx.route();
  } else {
    EXPECT_EQ(ctx.api(), GlApi::OSMesa) << why;
    EXPECT_EQ(gl_info(), gl_info(GlApi::OSMesa));
  }
}

TEST(GlContexts, NoGpuDeviceIsACleanGlError) {
  if (egl_gpu()) GTEST_SKIP() << "this machine has an EGL GPU device";
  try {
    make_egl_device_binding(true);
    FAIL() << "a GPU device without a GPU";
  } catch (const GlError& e) {
    EXPECT_NE(std::string(e.what()).find("EGL device"), std::string::npos) << e.what();
  }
}

TEST(GlContexts, MissingLibEglIsACleanError) {
  EglLibrary lib;
  std::string why;
  EXPECT_FALSE(load_egl_library(lib, "libcsg-no-such-egl.so.1", &why));
  EXPECT_NE(why.find("libcsg-no-such-egl.so.1"), std::string::npos) << why;
  EXPECT_EQ(lib.eglGetProcAddress, nullptr);
}

TEST(GlContexts, ExtensionListsMatchWholeNames) {
  EXPECT_TRUE(has_extension("EGL_A EGL_B_c EGL_B", "EGL_B"));
  EXPECT_TRUE(has_extension("EGL_A", "EGL_A"));
  EXPECT_FALSE(has_extension("EGL_B_c EGL_AB", "EGL_B"));
  EXPECT_FALSE(has_extension("", "EGL_B"));
  EXPECT_FALSE(has_extension(nullptr, "EGL_B"));
}

// One thread, both APIs, draws interleaved: each context rebinds itself and
// the results are exact and equal.
TEST(GlContexts, OsmesaAndEglInterleaveInOneThread) {
  std::string why;
  ASSERT_TRUE(egl_available(&why)) << why;
  GlContext egl(GlApi::Egl);
  GlContext osmesa(GlApi::OSMesa);
  const FrameOutputs a = pattern(egl, 13, 11);
  const FrameOutputs b = pattern(osmesa, 13, 11);
  const FrameOutputs c = pattern(egl, 13, 11);
  ASSERT_EQ(a.color.size(), 13u * 11u * 4u);
  for (std::size_t p = 0; p < 13 * 11; ++p) {
    EXPECT_EQ(a.color[4 * p + 2], static_cast<float>(p));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(a.normal_depth[4 * p]), 0x3f800001u + p);
  }
  EXPECT_EQ(a.color, b.color);
  EXPECT_EQ(a.color, c.color);
  EXPECT_EQ(a.steps, b.steps);
}

// make_current really rebinds: a program name made in the EGL context is
// valid there again after OSMesa was current (and unknown to OSMesa).
TEST(GlContexts, MakeCurrentRebindsAfterTheOtherApi) {
  std::string why;
  ASSERT_TRUE(egl_available(&why)) << why;
  GlContext egl(GlApi::Egl);
  const ShaderSources src{testing::kFullScreenVertex,
                          std::string("#version 450 core\n") + testing::kOutputs + testing::kPatternBody};
  GlProgram program(egl, src);
  {
    GlContext osmesa(GlApi::OSMesa);
    pattern(osmesa, 4, 4);
    osmesa.gl().UseProgram(program.id());
    EXPECT_THROW(osmesa.check("using the EGL context's program"), GlError);
    egl.make_current();
    egl.gl().UseProgram(program.id());
    EXPECT_NO_THROW(egl.check("using its own program"));
    egl.gl().UseProgram(0);
  }
  egl.make_current();  // the program is deleted in its own context
}

}  // namespace
}  // namespace csg::render::gl
