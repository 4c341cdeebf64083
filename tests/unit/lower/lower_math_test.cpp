// The math builtins of issue 13 (asin acos atan sinh cosh tanh ceil trunc
// log10) lower to their ops with libm's point values, NaN outside a domain,
// box enclosures that hold the point values; and `xor` of two comparisons,
// at points, over boxes (unknown only where a side is) and as a scene field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/unit/lower/lower_helpers.hpp"

namespace csg::test {
namespace {

struct MathCase {
  const char* name;
  ir::Op op;
  double (*ref)(double);
  double lo, hi;  // a box inside the domain
};

const MathCase kBuiltins[] = {
    {"asin", ir::Op::Asin, [](double v) { return std::asin(v); }, -0.9, 0.7},
    {"acos", ir::Op::Acos, [](double v) { return std::acos(v); }, -0.4, 1.0},
    {"atan", ir::Op::Atan, [](double v) { return std::atan(v); }, -3, 20},
    {"sinh", ir::Op::Sinh, [](double v) { return std::sinh(v); }, -2, 3},
    {"cosh", ir::Op::Cosh, [](double v) { return std::cosh(v); }, -2, 3},
    {"tanh", ir::Op::Tanh, [](double v) { return std::tanh(v); }, -0.5, 4},
    {"ceil", ir::Op::Ceil, [](double v) { return std::ceil(v); }, -2.5, 1.5},
    {"trunc", ir::Op::Trunc, [](double v) { return std::trunc(v); }, -2.5, 1.5},
    {"log10", ir::Op::Log10, [](double v) { return std::log10(v); }, 0.01, 1000},
};

TEST(MathBuiltins, LowerToTheirOps) {
  for (const MathCase& b : kBuiltins) {
    SCOPED_TRACE(b.name);
    const Lowered l = lower_text(std::string("scene main = ") + b.name + "(x) - y;\n");
    ASSERT_TRUE(l.ok()) << describe(*l.checked);
    int n = 0;
    for (const ir::Instr& in : l.scene().instrs) n += in.op == b.op;
    EXPECT_EQ(n, 1);
    const std::vector<double> none;
    ir::BoxEvaluator<double> box(l.scene());
    for (int i = 0; i <= 20; ++i) {
      const double v = b.lo + (b.hi - b.lo) * i / 20;
      EXPECT_EQ(eval_at(l, v, 0.5, 0).field, b.ref(v) - 0.5) << v;
      const ia::Intervald r = box.eval(ia::Intervald{b.lo, v}, ia::Intervald::point(0.5), ia::Intervald::point(0),
                                       ia::Intervald::point(0), none);
      for (int k = 0; k <= 4; ++k) {
        const double w = b.lo + (v - b.lo) * k / 4;
        EXPECT_TRUE(r.contains(b.ref(w) - 0.5)) << "[" << b.lo << ", " << v << "] at " << w;
      }
    }
  }
}

// Outside [-1, 1] (asin, acos) and x <= 0 (log10) a point is NaN and a box
// drops the part outside, as sqrt and log do.
TEST(MathBuiltins, DomainsAsSqrtAndLog) {
  const std::vector<double> none;
  for (const char* f : {"asin", "acos"}) {
    const Lowered l = lower_text(std::string("scene main = ") + f + "(x);\n");
    ASSERT_TRUE(l.ok());
    EXPECT_TRUE(std::isnan(eval_at(l, 1.5, 0, 0).field)) << f;
    const ia::Intervald r = ir::eval_box<double>(l.scene(), {0.5, 3}, {0, 0}, {0, 0}, 0.0, none);
    EXPECT_TRUE(r.contains(std::string(f) == "asin" ? std::asin(0.5) : std::acos(0.5))) << f;
    EXPECT_TRUE(ir::eval_box<double>(l.scene(), {2, 3}, {0, 0}, {0, 0}, 0.0, none).is_empty()) << f;
  }
  const Lowered l = lower_text("scene main = log10(x);\n");
  ASSERT_TRUE(l.ok());
  EXPECT_TRUE(std::isnan(eval_at(l, -1, 0, 0).field));
  const ia::Intervald r = ir::eval_box<double>(l.scene(), {-1, 100}, {0, 0}, {0, 0}, 0.0, none);
  EXPECT_EQ(r.lo, -ia::Intervald::inf());
  EXPECT_EQ(r.hi, 2.0);  // exact at a power of ten
}

TEST(MathBuiltins, ComponentwiseOnVectors) {
  const Lowered l = lower_text("scene main = dot(tanh(vec3(x, y, z)), vec3(1));\n");
  ASSERT_TRUE(l.ok()) << describe(*l.checked);
  EXPECT_DOUBLE_EQ(eval_at(l, 0.1, 0.2, 0.3).field, std::tanh(0.1) + std::tanh(0.2) + std::tanh(0.3));
}

TEST(Xor, ExactlyOneSideHolds) {
  const Lowered l = lower_text("scene main = if (x < 0) xor (y < 0) then -1 else 1;\n");
  ASSERT_TRUE(l.ok()) << describe(*l.checked);
  EXPECT_EQ(eval_at(l, -1, 1, 0).field, -1);
  EXPECT_EQ(eval_at(l, 1, -1, 0).field, -1);
  EXPECT_EQ(eval_at(l, 1, 1, 0).field, 1);
  EXPECT_EQ(eval_at(l, -1, -1, 0).field, 1);
  const std::vector<double> none;
  using I = ia::Intervald;
  const I decided = ir::eval_box<double>(l.scene(), {-1, -0.5}, {0.5, 1}, {0, 0}, 0.0, none);
  EXPECT_EQ(decided.lo, -1);
  EXPECT_EQ(decided.hi, -1);
  const I both_false = ir::eval_box<double>(l.scene(), {0.5, 1}, {0.5, 1}, {0, 0}, 0.0, none);
  EXPECT_EQ(both_false.lo, 1);
  const I unknown = ir::eval_box<double>(l.scene(), {-1, 1}, {0.5, 1}, {0, 0}, 0.0, none);
  EXPECT_EQ(unknown.lo, -1);
  EXPECT_EQ(unknown.hi, 1);
}

// As a condition scene: h = 0 exactly where one side holds, h > 0 elsewhere.
TEST(Xor, AsASceneField) {
  const Lowered l = lower_text("scene main = (x < 0) xor (y < 0);\n");
  ASSERT_TRUE(l.ok()) << describe(*l.checked);
  EXPECT_EQ(eval_at(l, -1, 1, 0).field, 0);
  EXPECT_EQ(eval_at(l, 1, -2, 0).field, 0);
  EXPECT_GT(eval_at(l, 1, 2, 0).field, 0);
  EXPECT_GT(eval_at(l, -1, -2, 0).field, 0);
}

TEST(Xor, OnlyOfComparisons) {
  for (const char* src : {"scene main = (0 in x) xor (y < 0);\n", "scene main = (x < 0) xor ((y < 0) and (z < 0));\n",
                          "scene main = if true xor (x < 0) then 1 else 2;\n"}) {
    const auto c = check_text(src);
    const std::vector<Located> d = located(*c);
    ASSERT_FALSE(d.empty()) << src;
    EXPECT_EQ(d[0].kind, "invalid-condition") << src;
    EXPECT_EQ(d[0].line, 1u);
  }
  EXPECT_TRUE(lower_text("scene main = (x > 0) xor not (y <= 0);\n").ok());
}

}  // namespace
}  // namespace csg::test
