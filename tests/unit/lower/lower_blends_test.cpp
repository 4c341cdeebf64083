// The stdlib's R-functions and smooth blends lower to the monotone ops
// (runion, smoothunion, paskounion): the same point values as the expanded formulas, bit
// for bit, the same gradients, and box enclosures that contain the point
// values and are as tight as the field's range allows (issue 7, item 5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "tests/unit/lower/lower_helpers.hpp"

namespace csg::test {
namespace {

const std::string kImports = "import primitives;\nimport operators;\n";
// Two fields with a zero set each, so blends see both signs.
const std::string kFields =
    "fn fa() -> shape = shape { x^2 + y^2 + z^2 - 1 };\n"
    "fn fb() -> shape = shape { (x - 0.7)^2 + (y / 2)^2 + z^2 - 0.5 };\n";

// The stdlib formulas before the ops, written out in user code.
const std::string kExpanded =
    "fn old_rad(a: num, b: num, alpha: num) -> num = abs((a - alpha * b)^2 + (1 - alpha^2) * b^2);\n"
    "fn old_ru(a: shape, b: shape, alpha: num) -> shape = shape {\n"
    "  let u: num = a; let v: num = b; (u + v - sqrt(old_rad(u, v, alpha))) / (1 + alpha) };\n"
    "fn old_ri(a: shape, b: shape, alpha: num) -> shape = shape {\n"
    "  let u: num = a; let v: num = b; (u + v + sqrt(old_rad(u, v, alpha))) / (1 + alpha) };\n"
    "fn old_su(a: shape, b: shape, k: num) -> shape = shape {\n"
    "  let u: num = a; let v: num = b; let h = clamp(0.5 + 0.5 * (v - u) / k, 0, 1);\n"
    "  v * (1 - h) + u * h - k * h * (1 - h) };\n"
    "fn old_bu(a: shape, b: shape) -> shape = shape {\n"
    "  let u: num = a; let v: num = b; u + v - sqrt(u^2 + v^2) - 0.5 / (1 + (u / 1)^2 + (v / 1)^2) };\n"
    "fn old_bi(a: shape, b: shape) -> shape = shape {\n"
    "  let u: num = a; let v: num = b; u + v + sqrt(u^2 + v^2) - 0.5 / (1 + (u / 1)^2 + (v / 1)^2) };\n";

struct Pair {
  const char* name;
  std::string op_form, expanded;
};

const Pair kPairs[] = {
    {"r_union", "r_union(fa(), fb())", "old_ru(fa(), fb(), 0)"},
    {"r_union_alpha", "r_union(fa(), fb(), 0.3)", "old_ru(fa(), fb(), 0.3)"},
    {"r_union_min", "r_union(fa(), fb(), 1)", "old_ru(fa(), fb(), 1)"},
    {"r_intersection", "r_intersection(fa(), fb(), 0.5)", "old_ri(fa(), fb(), 0.5)"},
    {"r_difference", "r_difference(fa(), fb())", "old_ri(fa(), -fb(), 0)"},
    {"smooth_union", "smooth_union(fa(), fb(), 0.25)", "old_su(fa(), fb(), 0.25)"},
    {"smooth_intersection", "smooth_intersection(fa(), fb(), 0.4)", "-old_su(-fa(), -fb(), 0.4)"},
    {"smooth_difference", "smooth_difference(fa(), fb(), 0.3)", "-old_su(-fa(), fb(), 0.3)"},
    {"smooth_union_narrow", "smooth_union(fa(), fb(), 1e-3)", "old_su(fa(), fb(), 1e-3)"},
    {"blend_union", "blend_union(fa(), fb())", "old_bu(fa(), fb())"},
    {"blend_intersection", "blend_intersection(fa(), fb())", "old_bi(fa(), fb())"},
};

Lowered pair_program(const Pair& p) {
  Lowered l = lower_text(kImports + kFields + kExpanded + "scene op = " + p.op_form + ";\nscene ex = " + p.expanded +
                         ";\n");
  EXPECT_TRUE(l.ok()) << p.name;
  return l;
}

int count_ops(const ir::Function& fn) {
  int n = 0;
  for (const ir::Instr& in : fn.instrs)
    n += in.op == ir::Op::RUnion || in.op == ir::Op::SmoothUnion || in.op == ir::Op::PaskoUnion;
  return n;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (a != a && b != b); }

class Blends : public ::testing::TestWithParam<Pair> {};

TEST_P(Blends, LowerToTheOpWithTheExpandedValues) {
  const Lowered l = pair_program(GetParam());
  ASSERT_TRUE(l.ok());
  EXPECT_EQ(count_ops(l.scene("op")), 1);
  EXPECT_EQ(count_ops(l.scene("ex")), 0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  const std::vector<double> ps = ir::default_params(*l.module);
  ir::PointEvaluator<double> op(l.scene("op")), ex(l.scene("ex"));
  ir::GradientEvaluator<double> gop(l.scene("op")), gex(l.scene("ex"));
  ir::BoxEvaluator<double> bop(l.scene("op"));
  for (int i = 0; i < 2000; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng) / 4;
    const double vo = op.eval(x, y, z, 0, ps).field, ve = ex.eval(x, y, z, 0, ps).field;
    ASSERT_TRUE(same_bits(vo, ve)) << GetParam().name << " at " << x << "," << y << "," << z << ": " << vo << " vs "
                                   << ve;
    const auto go = gop.eval(x, y, z, 0, ps), ge = gex.eval(x, y, z, 0, ps);
    const double tol = 1e-9 * (1 + std::fabs(ge.dfdx) + std::fabs(ge.dfdy) + std::fabs(ge.dfdz));
    EXPECT_NEAR(go.dfdx, ge.dfdx, tol) << GetParam().name;
    EXPECT_NEAR(go.dfdy, ge.dfdy, tol) << GetParam().name;
    EXPECT_NEAR(go.dfdz, ge.dfdz, tol) << GetParam().name;
    // A box around the point holds the values at its corners and centre.
    const double h = std::ldexp(1.0, -static_cast<int>(rng() % 12));
    const ia::Intervald r = bop.eval({x - h, x + h}, {y - h, y + h}, {z - h, z + h}, ia::Intervald::point(0), ps);
    for (int c = 0; c < 9; ++c) {
      const double px = c == 8 ? x : x + ((c & 1) ? h : -h), py = c == 8 ? y : y + ((c & 2) ? h : -h),
                   pz = c == 8 ? z : z + ((c & 4) ? h : -h);
      const double v = op.eval(px, py, pz, 0, ps).field;
      EXPECT_TRUE(r.lo <= v && v <= r.hi) << GetParam().name << " box half " << h << " misses " << v;
    }
    if (HasFailure()) break;
  }
}

INSTANTIATE_TEST_SUITE_P(Stdlib, Blends, ::testing::ValuesIn(kPairs),
                         [](const ::testing::TestParamInfo<Pair>& p) { return std::string(p.param.name); });

// The R0 union of issue 7's torus and piriform: over small boxes around the
// surface the op's enclosure is within a few times min's (the expanded form's
// was about 50 times wider), and never wider than the expanded form's.
TEST(BlendsTight, RUnionEnclosureNearMin) {
  const std::string scene =
      "import transforms;\n"
      "fn piriform() -> shape = shape { (y / 5)^4 + (y / 5)^3 + (z / 7)^2 + (x / 7)^2 };\n"
      "scene ru = r_union(translate(torus_z(2, 0.5), vec3(0, 2, 0)), piriform());\n"
      "scene mn = translate(torus_z(2, 0.5), vec3(0, 2, 0)) | piriform();\n"
      "scene ex = old_ru(translate(torus_z(2, 0.5), vec3(0, 2, 0)), piriform(), 0);\n";
  Lowered l = lower_text(kImports + kExpanded + scene);
  ASSERT_TRUE(l.ok());
  const std::vector<double> ps = ir::default_params(*l.module);
  ir::BoxEvaluator<double> ru(l.scene("ru")), mn(l.scene("mn")), ex(l.scene("ex"));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double sum_ru = 0, sum_mn = 0, sum_ex = 0;
  for (int i = 0; i < 500; ++i) {
    // Points near the piriform's outline (x = 0 plane, y in [-5, 0]).
    const double y = -5 * (0.5 + 0.5 * u(rng)), t = -y / 5;
    const double r = 7 * std::sqrt(std::fmax(t * t * t * (1 - t), 0));
    const double x = r * std::cos(3 * u(rng)), z = r * std::sin(3 * u(rng)) * 0 + 0.01 * u(rng);
    const double h = 1.0 / 64;
    const auto box = [&](ir::BoxEvaluator<double>& e) {
      const ia::Intervald b = e.eval({x - h, x + h}, {y - h, y + h}, {z - h, z + h}, ia::Intervald::point(0), ps);
      return b.hi - b.lo;
    };
    const double wr = box(ru), wm = box(mn), we = box(ex);
    EXPECT_LE(wr, we * (1 + 1e-12));
    sum_ru += wr;
    sum_mn += wm;
    sum_ex += we;
  }
  std::printf("BLEND_WIDTH mean over 500 boxes: r_union op %.4g, expanded %.4g, min %.4g\n", sum_ru / 500,
              sum_ex / 500, sum_mn / 500);
  EXPECT_LT(sum_ru, 4 * sum_mn);
  EXPECT_GT(sum_ex, 10 * sum_ru);
}

// Pasko's blend as one op: over boxes around the joint its enclosure is never
// wider than the written-out formula's, and narrower in sum; with two
// different scales it is the written-out formula (no op).
TEST(BlendsTight, PaskoUnionNoWiderThanExpanded) {
  const std::string scene =
      "scene op = blend_union(fa(), fb(), 1.2);\n"
      "scene ex = shape { let u: num = fa(); let v: num = fb(); u + v - sqrt(u^2 + v^2) - 1.2 / (1 + u^2 + v^2) };\n"
      "scene scaled = blend_union(fa(), fb(), 1.2, 2, 2);\n"
      "scene two = blend_union(fa(), fb(), 1.2, 2, 3);\n";
  Lowered l = lower_text(kImports + kFields + scene);
  ASSERT_TRUE(l.ok());
  EXPECT_EQ(count_ops(l.scene("op")), 1);
  EXPECT_EQ(count_ops(l.scene("scaled")), 1);
  EXPECT_EQ(count_ops(l.scene("two")), 1);  // the runion of the written-out form
  int paskos = 0;
  for (const ir::Instr& in : l.scene("two").instrs) paskos += in.op == ir::Op::PaskoUnion;
  EXPECT_EQ(paskos, 0);
  const std::vector<double> ps = ir::default_params(*l.module);
  ir::BoxEvaluator<double> op(l.scene("op")), ex(l.scene("ex"));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  double sum_op = 0, sum_ex = 0;
  for (int i = 0; i < 500; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng) / 4, h = 1.0 / 16;
    const auto width = [&](ir::BoxEvaluator<double>& e) {
      const ia::Intervald b = e.eval({x - h, x + h}, {y - h, y + h}, {z - h, z + h}, ia::Intervald::point(0), ps);
      return b.hi - b.lo;
    };
    const double wo = width(op), we = width(ex);
    EXPECT_LE(wo, we * (1 + 1e-12));
    sum_op += wo;
    sum_ex += we;
  }
  std::printf("PASKO_WIDTH mean over 500 boxes: op %.4g, expanded %.4g\n", sum_op / 500, sum_ex / 500);
  EXPECT_LT(sum_op, sum_ex);
}

TEST(BlendsFold, ConstantOperandsFoldToAnEnclosure) {
  Lowered l = lower_text("scene main = x + rfunction_union(1, 2, 0) + smooth_min(0.5, 0.6, 0.25);");
  ASSERT_TRUE(l.ok());
  EXPECT_EQ(count_ops(l.scene()), 0);
  // 1 + 2 - sqrt(5) and the smooth min of 0.5, 0.6 with k = 0.25 (h = 0.7).
  const long double want = 3.0L - std::sqrt(5.0L) + (0.6L * 0.3L + 0.5L * 0.7L - 0.25L * 0.7L * 0.3L);
  const ia::Intervald b = ir::eval_box<double>(l.scene(), ia::Intervald::point(0), ia::Intervald::point(0),
                                               ia::Intervald::point(0), ia::Intervald::point(0), {});
  EXPECT_LE(b.lo, want);
  EXPECT_GE(b.hi, want);
  EXPECT_LT(b.hi - b.lo, 1e-14);
}

}  // namespace
}  // namespace csg::test
