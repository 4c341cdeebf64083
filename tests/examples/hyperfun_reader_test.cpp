// The HyperFun reader (.hf, docs/hyperfun.md) against the stdlib: each model
// of examples/hyperfun/FILE.hf equals the scene of the same name in FILE.csg
// (written in csgc) at random points; programs in HyperFun's language that
// exercise loops, ifs on the point, sub-model calls and hfp's own built-in
// semantics evaluate to what hfp computes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "compiler/ir/interpreter.hpp"
#include "tests/support/compile_example.hpp"

namespace csg::test {
namespace {

bool close(double got, double want) {
  if (std::isnan(want) || std::isnan(got)) return std::isnan(want) && std::isnan(got);
  return std::abs(got - want) <= 1e-9 * (1 + std::abs(want));
}

double field(const CompiledScene& s, double x, double y, double z) {
  ir::PointEvaluator<double> ev(*s.fn);
  return ev.eval(x, y, z, 0, ir::default_params(s.module())).field;
}

struct Twin {
  const char* file;  // under examples/hyperfun/, without the extension
  const char* scene;
};
const Twin kTwins[] = {
    {"primitives", "sphere"},         {"primitives", "ellipsoid"},     {"primitives", "cylinder_y"},
    {"primitives", "ellcylinder_z"},  {"primitives", "cone_x"},        {"primitives", "ellcone_y"},
    {"primitives", "torus_z"},        {"primitives", "block"},         {"primitives", "superellipsoid"},
    {"operators", "r_union"},         {"operators", "r_intersection"}, {"operators", "r_difference"},
    {"space_maps", "twist_z"},        {"space_maps", "taper_x"},       {"space_maps", "stretch"},
    {"soft", "blobby"},               {"soft", "metaball"},            {"soft", "soft"},
    {"convolution", "conv_point"},    {"convolution", "conv_line"},    {"convolution", "conv_triangle"},
    {"arrays", "blobby50"},           {"arrays", "curve200"},          {"arrays", "mesh"},
    {"operators", "sardef_union"},    {"operators", "sardef_intersection"}, {"operators", "sardef_difference"},
    {"convolution", "conv_arc"},      {"convolution", "conv_arc_wide"},
    {"convolution", "conv_line_r"},   {"convolution", "conv_lines_r"}, {"noise", "sawtooth"},
    {"space_maps", "space_map_exp"},  {"space_maps", "space_map_cubic"}, {"space_maps", "space_map_exp2"},
};
void PrintTo(const Twin& t, std::ostream* os) { *os << t.file << "/" << t.scene; }

class HyperFunTwin : public ::testing::TestWithParam<Twin> {};

TEST_P(HyperFunTwin, EqualsItsCsgTwinAtRandomPoints) {
  const Twin& t = GetParam();
  const std::string base = std::string("examples/hyperfun/") + t.file;
  CompiledScene hf = compile_scene(base + ".hf", t.scene);
  CompiledScene csg = compile_scene(base + ".csg", t.scene);
  if (!hf.fn || !csg.fn) return;
  std::mt19937_64 rng(11);
  int failures = 0;
  for (int i = 0; i < 300 && failures < 5; ++i) {
    double q[3];
    for (int a = 0; a < 3; ++a) q[a] = std::uniform_real_distribution<double>(csg.fn->bounds_lo[a], csg.fn->bounds_hi[a])(rng);
    double got = field(hf, q[0], q[1], q[2]), want = field(csg, q[0], q[1], q[2]);
    if (!close(got, want)) {
      ++failures;
      ADD_FAILURE() << t.scene << " at (" << q[0] << ", " << q[1] << ", " << q[2] << "): .hf " << got << ", .csg " << want;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, HyperFunTwin, ::testing::ValuesIn(kTwins), [](const auto& param_info) {
  return std::string(param_info.param.file) + "_" + param_info.param.scene;
});

// A one-model program's field at a point (minus the HyperFun value).
double hf_value(const std::string& program, double x, double y, double z) {
  auto c = driver::compile_text("test.hf", program, {});
  for (const auto& d : c->diags.diagnostics()) ADD_FAILURE() << d.message;
  if (!c->ok()) return NAN;
  const ir::Function* fn = driver::select_scene(*c, "");
  if (!fn) return NAN;
  ir::PointEvaluator<double> ev(*fn);
  return -ev.eval(x, y, z, 0, ir::default_params(*c->module)).field;
}

std::string model(const std::string& body, const std::string& result) {
  return "m(x[3], a[1]) {\n" + body + "\nm = " + result + ";\n}\n";
}

TEST(HyperFunReader, BuiltinsHaveHfpsSemantics) {
  // mod rounds both to integers (halves up) and keeps the dividend's sign.
  EXPECT_EQ(hf_value(model("", "mod(7.4, 3)"), 0, 0, 0), 1);
  EXPECT_EQ(hf_value(model("", "mod(-7, 3)"), 0, 0, 0), -1);
  EXPECT_EQ(hf_value(model("", "mod(2.5, 2)"), 0, 0, 0), 1);
  // frac is modf's fraction (x - trunc(x)); int truncates.
  EXPECT_NEAR(hf_value(model("", "frac(x[1])"), -1.25, 0, 0), -0.25, 1e-12);
  EXPECT_EQ(hf_value(model("", "int(x[1])"), -1.75, 0, 0), -1);
  // sign is -1 below 0 and 1 elsewhere, 0 included.
  EXPECT_EQ(hf_value(model("", "sign(x[1])"), 0, 0, 0), 1);
  EXPECT_EQ(hf_value(model("", "sign(x[1])"), -0.5, 0, 0), -1);
  // `^` binds looser than unary minus, and runs left to right.
  EXPECT_EQ(hf_value(model("", "-x[1]^2"), 3, 0, 0), 9);
  EXPECT_EQ(hf_value(model("", "2^3^2"), 0, 0, 0), 64);
  EXPECT_EQ(hf_value(model("", "x[1]^-2"), 2, 0, 0), 0.25);
  // + - | & \ share one level, left to right: (1 + 2) | 3 is 3 + 3 + sqrt(18).
  EXPECT_NEAR(hf_value(model("", "1 + 2 | 3"), 0, 0, 0), 6 + std::sqrt(18.0), 1e-12);
  EXPECT_NEAR(hf_value(model("", "~x[1] @ 2"), 1, 0, 0), 1 - std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(hf_value(model("", "logd(100) + atan(1)"), 0, 0, 0), 2 + std::atan(1.0), 1e-12);
}

TEST(HyperFunReader, SawtoothIsItsFourierSum) {
  // 2/(a pi) (1/2 - sin(2 pi f t) - sin(4 pi f t)/2) at t = 0.25, f = 1, a = 2: -1/(2 pi).
  EXPECT_NEAR(hf_value(model("", "hfSawtooth(0.25, 3.9, 2, 1)"), 0, 0, 0), -0.5 / 3.141592653589793, 1e-12);
  // n <= 1 (after the int cast) gives 0, whatever the point.
  EXPECT_EQ(hf_value(model("", "hfSawtooth(x[1], 1.7, 1, 1)"), 0.3, 0, 0), 0);
}

TEST(HyperFunReader, LoopsIfsAndCalls) {
  // A while loop summing 1..10 with a counter; an if on a constant picks one branch.
  EXPECT_EQ(hf_value(model("s1 = 0; i = 1; while (i <= 10) loop s1 = s1 + i; i = i + 1; endloop;", "s1"), 0, 0, 0), 55);
  EXPECT_EQ(hf_value(model("if (2 = 2.0000001) then v = 1; else v = 2; endif;", "v"), 0, 0, 0), 1);
  // An if on the point selects per point; `not` and `or` push into the comparisons.
  const std::string p = model("if (not (x[1] < 0 or x[2] > 1)) then v = x[1]; else v = -1; endif;", "v");
  EXPECT_EQ(hf_value(p, 0.5, 0, 0), 0.5);
  EXPECT_EQ(hf_value(p, -0.5, 0, 0), -1);
  EXPECT_EQ(hf_value(p, 0.5, 2, 0), -1);
  // A sub-model sees the array the caller passes as its point.
  const std::string calls =
      "inner(x[3], a[1]) { inner = x[1] * 10 + x[2]; }\n"
      "outer(x[3], a[1]) { array xt[3]; xt = [x[2], x[1], 0]; outer = inner(xt, a); }\n";
  auto c = driver::compile_text("calls.hf", calls, {});
  ASSERT_TRUE(c->ok());
  // Two models and none named main: `main` is the first.
  EXPECT_NE(c->module->find_scene("main"), nullptr);
  const ir::Function* outer = c->module->find_scene("outer");
  ASSERT_NE(outer, nullptr);
  ir::PointEvaluator<double> ev(*outer);
  EXPECT_EQ(-ev.eval(1, 2, 0, 0, ir::default_params(*c->module)).field, 21);
}

TEST(HyperFunReader, TransformationsChangeThePointArray) {
  // (1, 2, 3) shifted by (0.5, 0, 0), turned by pi/2 about z as hfRotate3DZ
  // turns (x' = x cos + y sin, y' = -x sin + y cos), halved in x: (1, -0.5, 3).
  const std::string p = model(
      "array xt[3]; xt = [x[1], x[2], x[3]];\n"
      "d = hfShift3D(xt, 0.5, 0, 0); d = hfRotate3DZ(xt, 1.5707963267948966); d = hfScale3D(xt, 2, 1, 1);",
      "xt[1] * 100 + xt[2] * 10 + xt[3] + d - 1");
  EXPECT_NEAR(hf_value(p, 1, 2, 3), 98, 1e-12);
}

TEST(HyperFunReader, ParametersAreParams) {
  auto c = driver::compile_text("p.hf", "m(x[3], a[2]) { m = a[1] + 2 * a[2] - x[1]; }", {});
  ASSERT_TRUE(c->ok());
  const ir::Function* fn = driver::select_scene(*c, "");
  ASSERT_NE(fn, nullptr);
  ir::PointEvaluator<double> ev(*fn);
  std::vector<double> params = ir::default_params(*c->module);
  ASSERT_EQ(params.size(), 2u);
  params = {1, 3};
  EXPECT_EQ(-ev.eval(0.5, 0, 0, 0, params).field, 6.5);
  // A `--csgc:` comment gives a parameter its default and range.
  auto d = driver::compile_text("d.hf", "--csgc: a[1] = 0.25 in [0, 1]\nm(x[3], a[1]) { m = a[1]; }", {});
  ASSERT_TRUE(d->ok());
  ASSERT_EQ(d->module->params.size(), 1u);
  EXPECT_EQ(ir::default_params(*d->module), std::vector<double>{0.25});
  EXPECT_EQ(d->module->params[0].hi, 1);
}

}  // namespace
}  // namespace csg::test
