// Only what the scene requires: functions, effects, uniforms; determinism.
#include <regex>
#include <sstream>

#include "tests/support/example_files.hpp"
#include "tests/unit/backend/glsl_test_util.hpp"

namespace csg::backend::glsl::testing {
namespace {

const char* kSphere = "scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;";

std::vector<std::string> declared_uniforms(const std::string& text) {
  std::vector<std::string> out;
  const std::regex re(R"(^uniform\s+\w+\s+(\w+)\s*;)");
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, re)) out.push_back(m[1]);
  }
  return out;
}

std::vector<std::string> listed_uniforms(const GlslProgram& p) {
  std::vector<std::string> out;
  for (const auto& u : p.uniforms) out.push_back(u.name);
  return out;
}

TEST(GlslSelection, SphereHasOnlyArithmetic) {
  const std::string f = emit_text(kSphere).fragment;
  for (const char* absent : {"isin(", "icos(", "sin(", "cos(", "ipown", "idiv", "iexp", "ilog", "iatan2", "ia_sincos",
                             "imin", "iselect", "ppown", "u_time", "u_param_"})
    EXPECT_FALSE(contains(f, absent)) << absent;
  for (const char* present : {"iadd(", "isub(", "isqr(", "vec2 F_interval(vec2 X, vec2 Y, vec2 Z)",
                              "float surface_point(vec3 p)", "float material_point(vec3 p)"})
    EXPECT_TRUE(contains(f, present)) << present;
}

TEST(GlslSelection, EffectsOnlyWhenRequested) {
  const std::string plain = emit_text(kSphere).fragment;
  for (const char* absent : {"u_shadow_eps", "u_reflections", "u_transparency", "MAT_TRANSPARENCY", "u_shadow_eps)"})
    EXPECT_FALSE(contains(plain, absent)) << absent;
  EXPECT_TRUE(contains(plain, "#define CSG_SHADOWS 0\n#define CSG_REFLECTIONS 0\n#define CSG_TRANSPARENCY 0\n"));
  const std::string whole = complete(emit_text(kSphere));
  EXPECT_EQ(whole.find("cast_ray("), whole.find("Hit cast_ray(") + 4) << "no cast_ray call before its definition";

  GlslOptions s;
  s.shadows = true;
  const std::string shadows = emit_text(kSphere, s).fragment;
  EXPECT_TRUE(contains(shadows, "uniform float u_shadow_eps;"));
  EXPECT_TRUE(contains(shadows, "#define CSG_SHADOWS 1\n"));
  EXPECT_FALSE(contains(shadows, "u_reflections"));

  GlslOptions r;
  r.reflections = true;
  const std::string refl = emit_text(kSphere, r).fragment;
  EXPECT_TRUE(contains(refl, "uniform int u_reflections;"));
  EXPECT_FALSE(contains(refl, "u_shadow_eps"));

  GlslOptions t;
  t.transparency = true;
  const std::string transp = emit_text(kSphere, t).fragment;
  EXPECT_TRUE(contains(transp, "uniform float u_transparency;"));
  EXPECT_TRUE(contains(transp, "MAT_TRANSPARENCY"));
  EXPECT_FALSE(contains(transp, "u_reflections"));
}

TEST(GlslSelection, TimeOnlyWhenRead) {
  EXPECT_FALSE(contains(emit_text(kSphere).fragment, "u_time"));
  const GlslProgram p = emit_text("scene main = x*x + y*y + z*z - (1 + 0.1*sin(t));");
  EXPECT_TRUE(contains(p.fragment, "uniform vec2 u_time;"));
  EXPECT_TRUE(contains(p.fragment, "isin("));
}

TEST(GlslSelection, OnlyReadParamsAreUniforms) {
  const GlslProgram p = emit_text("param used = 1 in [0.5, 2];\nparam unused = 3 in [0, 4];\n"
                                  "scene main = x*x + y*y + z*z - used;");
  EXPECT_TRUE(contains(p.fragment, "uniform vec2 u_param_used;"));
  EXPECT_FALSE(contains(p.fragment, "unused"));
  int params = 0;
  for (const auto& u : p.uniforms) {
    if (u.param_index < 0) continue;
    ++params;
    EXPECT_EQ(u.name, "u_param_used");
    EXPECT_EQ(u.param_index, 0);
    EXPECT_EQ(u.lo, 0.5);
    EXPECT_EQ(u.hi, 2);
  }
  EXPECT_EQ(params, 1);
}

TEST(GlslSelection, UniformListMatchesDeclarations) {
  const char* scene = "param a = 1 in [0, 2];\nscene main = x*x + y*y + z*z - a - 0.1*sin(t);";
  for (int bits = 0; bits < 8; ++bits) {
    GlslOptions o;
    o.shadows = (bits & 1) != 0;
    o.reflections = (bits & 2) != 0;
    o.transparency = (bits & 4) != 0;
    const GlslProgram p = emit_text(scene, o);
    EXPECT_EQ(declared_uniforms(p.fragment), listed_uniforms(p)) << "effects " << bits;
    for (const auto& u : p.uniforms) EXPECT_TRUE(contains(p.fragment, "//   ")) << u.name;
  }
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

// llvmpipe inlines a function at each call site: the field (in cast_ray), the
// normal and the material are each called from one place, whatever the
// effects, so the scene's code is compiled once per evaluation kind.
TEST(GlslSelection, EachEvaluationHasOneCallSite) {
  for (int bits = 0; bits < 8; ++bits) {
    GlslOptions o;
    o.shadows = (bits & 1) != 0;
    o.reflections = (bits & 2) != 0;
    o.transparency = (bits & 4) != 0;
    const std::string f = complete(emit_text("scene main = x^4 + y*y + z*z - 1;", o));
    EXPECT_EQ(count(f, "cast_ray("), 2u) << "the definition and one call; effects " << bits;
    EXPECT_EQ(count(f, "F_interval("), 2u) << "effects " << bits;
    EXPECT_EQ(count(f, "hit_normal("), 2u) << "effects " << bits;
    EXPECT_EQ(count(f, "material_at("), 2u) << "effects " << bits;
    EXPECT_EQ(count(f, "shade_local("), 2u) << "effects " << bits;
    EXPECT_EQ(count(f, "surface_point("), 3u) << "the definition and hit_normal's two; effects " << bits;
  }
}

TEST(GlslSelection, NegativePowersUseRecip) {
  const std::string pos = emit_text("scene main = x^4 + y^4 + z^4 - 1;").fragment;
  EXPECT_TRUE(contains(pos, "ipown_4(v0)"));
  EXPECT_FALSE(contains(pos, "irecip"));
  const std::string neg = emit_text("scene main = x^-3 + y*y + z*z - 1;").fragment;
  EXPECT_TRUE(contains(neg, "irecip(ipown_3("));
}

// One straight-line ipown_N per exponent the scene uses, none for the others,
// and no loop in them (a loop would count against llvmpipe's loop budget).
TEST(GlslSelection, PowersAreEmittedPerExponentWithoutLoops) {
  const std::string f = emit_text("scene main = x^4 + y^4 + z^500 - 1;").fragment;
  EXPECT_TRUE(contains(f, "vec2 ipown_4(vec2 x)"));
  EXPECT_TRUE(contains(f, "vec2 ipown_500(vec2 x)"));
  EXPECT_EQ(f.find("vec2 ipown_4("), f.rfind("vec2 ipown_4(")) << "one definition per exponent";
  EXPECT_FALSE(contains(f, "ipown_2(")) << "no exponent the scene does not use";
  EXPECT_FALSE(contains(f, "vec2 ipown(")) << "no generic power";
  const std::size_t from = f.find("float ia_pow_chain_4("), to = f.find("vec2 ipown_500(");
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  const std::string powers = f.substr(from, to - from);
  EXPECT_FALSE(contains(powers, "for (") || contains(powers, "while (")) << powers;
  // x^500 = x^256 x^128 x^64 x^32 x^16 x^4: 8 squarings, 5 products.
  std::size_t products = 0;
  for (std::size_t i = f.find("float ia_pow_chain_500("); (i = f.find("precise float", i)) != std::string::npos &&
                                                            i < f.find("vec2 ipown_500(");
       ++i)
    ++products;
  EXPECT_EQ(products, 13u);
}

TEST(GlslSelection, EmissionIsDeterministic) {
  const std::string path = test::source_path("examples/paper/fig5_sesc.csg");
  auto c1 = driver::compile_file(path, driver::CompileOptions{});
  auto c2 = driver::compile_file(path, driver::CompileOptions{});
  ASSERT_TRUE(c1->ok() && c2->ok());
  GlslOptions o;
  o.shadows = o.reflections = true;
  const GlslProgram a = emit_glsl(*c1->module, c1->module->scenes.at(0), o);
  const GlslProgram b = emit_glsl(*c2->module, c2->module->scenes.at(0), o);
  const GlslProgram a2 = emit_glsl(*c1->module, c1->module->scenes.at(0), o);
  EXPECT_EQ(a.fragment, b.fragment);
  EXPECT_EQ(a.fragment, a2.fragment);
  EXPECT_EQ(a.vertex, b.vertex);
}

TEST(GlslSelection, NoOutwardRoundingIsOneSwitch) {
  GlslOptions o;
  o.outward_rounding = false;
  const std::string off = emit_text(kSphere, o).fragment;
  const std::string on = emit_text(kSphere).fragment;
  EXPECT_TRUE(contains(off, "const bool IA_OUTWARD = false;"));
  EXPECT_TRUE(contains(on, "const bool IA_OUTWARD = true;"));
}

}  // namespace
}  // namespace csg::backend::glsl::testing
