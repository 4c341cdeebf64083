// Every emitted shader compiles: all scenes of every example, each effect
// combination, every op, and the vertex shader (glslangValidator -S).
#include "tests/support/compile_example.hpp"
#include "tests/unit/backend/glsl_test_util.hpp"

namespace csg::backend::glsl::testing {
namespace {

TEST(GlslValidate, EveryExampleSceneValidates) {
  int scenes = 0;
  for (const std::string& file : test::example_files()) {
    auto c = test::compile_or_fail(file);
    ASSERT_TRUE(c->ok()) << file;
    for (const auto& scene : c->module->scenes) {
      const GlslProgram p = emit_glsl(*c->module, scene, GlslOptions{});
      const Validation v = validate(complete(p), "frag");
      EXPECT_TRUE(v.ok) << file << " scene " << scene.name << "\n" << v.log;
      ++scenes;
    }
  }
  EXPECT_GE(scenes, 30);
}

TEST(GlslValidate, EveryEffectCombinationValidates) {
  auto c = test::compile_or_fail("examples/paper/fig6c_bretzel_torus_shadows.csg");
  ASSERT_TRUE(c->ok());
  const ir::Function* f = driver::select_scene(*c, "");
  ASSERT_NE(f, nullptr);
  for (int bits = 0; bits < 16; ++bits) {
    GlslOptions o;
    o.shadows = (bits & 1) != 0;
    o.reflections = (bits & 2) != 0;
    o.transparency = (bits & 4) != 0;
    o.outward_rounding = (bits & 8) == 0;
    const Validation v = validate(complete(emit_glsl(*c->module, *f, o)), "frag");
    EXPECT_TRUE(v.ok) << "effects " << bits << "\n" << v.log;
  }
}

TEST(GlslValidate, VertexShaderValidates) {
  const GlslProgram p = emit_text("scene main = x*x + y*y + z*z - 1;");
  const Validation v = validate(p.vertex, "vert");
  EXPECT_TRUE(v.ok) << v.log;
}

// Every op of Ops.def in one scene (IR text, so nothing folds away).
constexpr const char* kEveryOp = R"(csgir 1
param k = 1 in [0, 2]
material 0 "default" color(0.8, 0.8, 0.8) specular 0.5 shininess 32 reflect 0 transparency 0
material 1 "b" color(1, 0, 0) specular 0.5 shininess 32 reflect 0.5 transparency 0.5
scene main {
  %0 = x
  %1 = y
  %2 = z
  %3 = t
  %4 = param 0
  %5 = const 1.1
  %6 = add %0, %1
  %7 = sub %6, %2
  %8 = mul %7, %3
  %9 = div %8, %4
  %10 = neg %9
  %11 = recip %10
  %12 = sqr %11
  %13 = pown %11, 7
  %14 = pown %10, -3
  %15 = pow %12, %13
  %16 = sqrt %15
  %17 = cbrt %16
  %18 = exp %17
  %19 = log %18
  %20 = sin %19
  %21 = cos %20
  %22 = tan %21
  %23 = atan2 %22, %0
  %24 = abs %23
  %25 = sign %24
  %26 = min %25, %14
  %27 = max %26, %2
  %28 = floor %27
  %29 = fract %28
  %30 = mod %29, %0
  %31 = lt %30, %1
  %32 = le %30, %2
  %33 = gt %30, %0
  %34 = ge %30, %5
  %35 = eq %30, %1
  %36 = ne %30, %2
  %37 = bconst 1
  %38 = and %31, %32
  %39 = or %33, %34
  %40 = not %35
  %41 = and %38, %39
  %42 = or %40, %36
  %43 = and %41, %42
  %44 = and %43, %37
  %45 = select %44, %30, %7
  %46 = const 0
  %47 = const 1
  %48 = select %31, %46, %47
  %49 = asin %29
  %50 = acos %49
  %51 = atan %50
  %52 = sinh %51
  %53 = cosh %52
  %54 = tanh %53
  %55 = ceil %54
  %56 = trunc %55
  %57 = log10 %56
  %58 = add %45, %57
  field %58
  material %48
}
)";

TEST(GlslValidate, EveryOpValidatesInEveryEffectCombination) {
  auto c = driver::compile_text("every_op.csgir", kEveryOp, driver::CompileOptions{});
  ASSERT_TRUE(c->ok());
  const ir::Function& f = c->module->scenes.at(0);
  for (int bits = 0; bits < 16; ++bits) {
    GlslOptions o;
    o.shadows = (bits & 1) != 0;
    o.reflections = (bits & 2) != 0;
    o.transparency = (bits & 4) != 0;
    o.outward_rounding = (bits & 8) == 0;
    const GlslProgram p = emit_glsl(*c->module, f, o);
    const Validation v = validate(complete(p), "frag");
    EXPECT_TRUE(v.ok) << "effects " << bits << "\n" << v.log;
    for (const char* fn : {"iadd(", "isub(", "imul(", "idiv(", "ineg(", "irecip(", "isqr(", "ipown_", "ipow(",
                           "isqrt(", "icbrt(", "iexp(", "ilog(", "isin(", "icos(", "itan(", "iatan2(", "iabs(",
                           "isign(", "imin(", "imax(", "ifloor(", "ifract(", "imod(", "ilt(", "ile(", "igt(",
                           "ige(", "ieq(", "ine(", "tand(", "tor(", "tnot(", "iselect(", "iasin(", "iacos(",
                           "iatan(", "isinh(", "icosh(", "itanh(", "iceil(", "itrunc(", "ilog10("})
      EXPECT_TRUE(contains(p.fragment, fn)) << fn;
  }
}

}  // namespace
}  // namespace csg::backend::glsl::testing
