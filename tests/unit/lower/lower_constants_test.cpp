// Numbers in a .csg file denote real numbers: literals and folded constant
// subexpressions are enclosures, comparisons fold only when decided, and
// the double and float box evaluators enclose the real value (issue 7).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "tests/unit/lower/lower_helpers.hpp"

namespace csg::test {
namespace {

template <class T> ia::Interval<T> box_of(const Lowered& l, double x, double y, double z) {
  const auto pt = [](double v) { return ia::Interval<T>::point(static_cast<T>(v)); };
  return ir::eval_box<T>(l.scene(), pt(x), pt(y), pt(z), pt(0), ir::default_params(*l.module));
}

Lowered lowered(const std::string& text) {
  Lowered l = lower_text(text);
  EXPECT_TRUE(l.ok()) << text;
  return l;
}

TEST(LowerConstants, DecimalLiteralIsAnEnclosure) {
  Lowered l = lowered("scene main = x - 0.7;");
  const auto b = box_of<double>(l, 0, 0, 0);
  EXPECT_LT(b.lo, -0.7L);
  EXPECT_GT(b.hi, -0.7L);
  int inexact = 0;
  for (const ir::Instr& in : l.scene().instrs) inexact += in.inexact();
  EXPECT_EQ(inexact, 1);
  Lowered exact = lowered("scene main = x - 0.5 - 1e3;");
  for (const ir::Instr& in : exact.scene().instrs) EXPECT_FALSE(in.inexact());
}

TEST(LowerConstants, UndecidedComparisonKeepsBothBranches) {
  // 1 + 1e-20 > 1 is true; double rounding made it false (field const 1).
  Lowered l = lowered("scene main = if 1 + 1e-20 > 1 then x^2 + y^2 + z^2 - 1 else 1;");
  EXPECT_TRUE(box_of<double>(l, 0, 0, 0).contains(-1));
  EXPECT_TRUE(box_of<double>(l, 1, 0, 0).contains(0));
}

TEST(LowerConstants, FloorJustBelowAnIntegerKeepsTheRadius) {
  // 1 - floor(1 - 1e-17) = 1; rounding made the radius 0.
  Lowered l = lowered("scene main = x^2 + y^2 + z^2 - (1 - floor(1 - 1e-17));");
  EXPECT_TRUE(box_of<double>(l, 1, 0, 0).contains(0));
  EXPECT_TRUE(box_of<double>(l, 0, 0, 0).contains(-1));
}

TEST(LowerConstants, TinySumIsNotRoundedAway) {
  Lowered l = lowered("scene main = x - (1 + 1e-20);");
  const auto b = box_of<double>(l, 1, 0, 0);
  EXPECT_LE(b.lo, -1e-20L);
  EXPECT_GE(b.hi, -1e-20L);
}

TEST(LowerConstants, InexactExponentIsARealPower) {
  Lowered l = lowered("scene main = x^(1 + 1e-20) - 1;");
  bool pown = false, pow = false;
  for (const ir::Instr& in : l.scene().instrs) {
    pown |= in.op == ir::Op::Pown;
    pow |= in.op == ir::Op::Pow;
  }
  EXPECT_FALSE(pown);
  EXPECT_TRUE(pow);
  Lowered two = lowered("scene main = x^(1 + 1) - 1;");
  bool pown2 = false;
  for (const ir::Instr& in : two.scene().instrs) pown2 |= in.op == ir::Op::Pown && in.iimm == 2;
  EXPECT_TRUE(pown2);
}

TEST(LowerConstants, FloatBoxesEncloseConstants) {
  const double x07 = 0.699999988079071;  // the float nearest 0.7, below it
  const auto m = box_of<float>(lowered("scene main = max(x, 0.7);"), x07, 0, 0);
  EXPECT_LE(m.lo, 0.7L);
  EXPECT_GE(m.hi, 0.7L);
  EXPECT_TRUE(box_of<float>(lowered("scene main = if x*0 < 1e-50 then -1 else 1;"), 0.5, 0, 0).contains(-1));
  const auto s = box_of<float>(lowered("scene main = sqrt(x^2 + y^2) - 1e-160;"), 0, 0, 0);
  EXPECT_LE(s.lo, -1e-160L);
}

TEST(LowerConstants, FloatBoxesEncloseParams) {
  Lowered l = lowered("param k = 0.7 in [0, 1];\nscene main = x - k;");
  const auto b = box_of<float>(l, 0, 0, 0);
  EXPECT_LE(b.lo, -0.7L);
  EXPECT_GE(b.hi, -0.7L);
}

// Random constant subexpressions near rounding boundaries: an integer k and
// a tiny decimal b (never a double), checked against long double, which
// resolves b and the doubles' ulps around k by wide margins.
TEST(LowerConstants, RandomNearBoundaryConstantsAreEnclosed) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> kd(-6, 6), md(1, 9), ed(17, 40), form(0, 5), sd(0, 1);
  for (int iter = 0; iter < 300; ++iter) {
    const int k = kd(rng), m = md(rng), e = ed(rng);
    const bool neg = sd(rng) == 1;
    const std::string b = std::to_string(m) + "e-" + std::to_string(e);
    const long double bv = (neg ? -1 : 1) * std::strtold(b.c_str(), nullptr);
    const std::string sb = (neg ? "(-" : "(") + b + ")";
    const std::string ks = "(" + std::to_string(k) + ")";
    std::string expr;
    long double want = 0;
    switch (form(rng)) {
      case 0: expr = ks + " + " + sb + " - " + ks; want = bv; break;
      case 1: expr = "floor(" + ks + " + " + sb + ")"; want = bv > 0 ? k : k - 1; break;
      case 2: expr = "if " + ks + " + " + sb + " > " + ks + " then 1 else -1"; want = bv > 0 ? 1 : -1; break;
      case 3: expr = "if " + ks + " + " + sb + " <= " + ks + " then 1 else -1"; want = bv <= 0 ? 1 : -1; break;
      case 4: expr = "(" + ks + " + " + sb + ") * 3 - 3 * " + ks; want = 3 * bv; break;
      default: expr = "fract(" + ks + " + " + sb + ")"; want = bv > 0 ? bv : 1 + bv; break;
    }
    Lowered l = lowered("scene main = " + expr + ";");
    if (!l.ok()) continue;
    const auto d = box_of<double>(l, 0, 0, 0);
    EXPECT_TRUE(d.lo <= want && want <= d.hi) << expr << " = " << static_cast<double>(want) << " not in [" << d.lo
                                               << ", " << d.hi << "]";
    const auto f = box_of<float>(l, 0, 0, 0);
    EXPECT_TRUE(f.lo <= want && want <= f.hi) << "float " << expr;
  }
}

}  // namespace
}  // namespace csg::test
