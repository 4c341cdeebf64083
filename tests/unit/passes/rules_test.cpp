// One row per rewrite of simplify and const_fold, each sign of each identity
// and the near misses that must stay: the rewritten IR (the instruction that
// defines the field) and its values, before against after, on points that
// include -0, +-inf and NaN, and on boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "compiler/ir/interpreter.hpp"
#include "compiler/ir/printer.hpp"
#include "compiler/ir/verifier.hpp"
#include "compiler/passes/passes.hpp"
#include "tests/unit/passes/pass_test_util.hpp"

namespace csg::passes {
namespace {

using test::field_def;
using test::same_value;

enum class Values {
  Exact,    // bit-equal after, zero sign and NaN-ness included
  Refines,  // as Exact, except that NaN before may become a number
  Close,    // numbers within 1e-12 relative (pown merging rounds once instead of twice)
};

struct Row {
  bool (*pass)(ir::Function&);
  const char* body;       // instruction lines and the field; x is %0, y is %1 where used
  const char* want;       // the field's defining instruction after the pass
  Values values = Values::Exact;
  const char* want_text = nullptr;  // also somewhere in the printed scene
};

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kPoints[] = {2.0, -2.0, 0.5, -3.0, 0.0, -0.0, 1e300, -1e-310, kInf, -kInf, std::nan("")};

bool values_agree(Values mode, double before, double after) {
  if (same_value(before, after)) return true;
  switch (mode) {
    case Values::Exact: return false;
    case Values::Refines: return std::isnan(before);
    case Values::Close:
      if (std::isnan(before) || std::isnan(after) || std::isinf(before) || std::isinf(after)) return false;
      return std::fabs(before - after) <= 1e-12 * std::fmax(std::fabs(before), std::fabs(after));
  }
  return false;
}

// The rewritten function's enclosure over boxes holds the original's point
// values (and its own), wherever the original is defined.
void check_boxes(const ir::Function& before, const ir::Function& after, const std::vector<double>& params,
                 const std::string& what) {
  using I = ia::Interval<double>;
  const I boxes[] = {I::of(-2, 3), I::of(1, 2), I::of(-3, -1), I::of(0, 0), I::of(-0.5, 0.25), I::of(1e300, kInf)};
  ir::PointEvaluator<double> f(before), g(after);
  ir::BoxEvaluator<double> gb(after);
  for (const I& bx : boxes) {
    for (const I& by : boxes) {
      const I r = gb.eval(bx, by, I::point(0), I::point(0), params);
      for (double x : {bx.lo, bx.hi, 0.5 * (bx.lo + bx.hi)}) {
        for (double y : {by.lo, by.hi}) {
          if (!std::isfinite(x) || !std::isfinite(y)) continue;  // not members of the reals
          const double a = f.eval(x, y, 0, 0, params).field, b = g.eval(x, y, 0, 0, params).field;
          for (double v : {a, b}) {
            if (std::isnan(a) || !std::isfinite(v)) continue;  // undefined, or 1/0: no real value
            EXPECT_TRUE(!r.is_empty() && r.lo <= v && v <= r.hi)
                << what << "value " << v << " at " << x << "," << y << " outside [" << r.lo << ", " << r.hi << "]";
          }
        }
      }
    }
  }
}

void check_row(const Row& row) {
  const std::string body = std::string(row.body) + "  material %0\n";
  const ir::Module before = test::scene(body);
  ir::Module after = before;
  row.pass(after.scenes[0]);
  const std::string what = std::string(row.body) + "after:\n" + ir::print_module(after);
  ASSERT_TRUE(ir::verify_module(after).empty()) << what;
  EXPECT_EQ(field_def(after), row.want) << what;
  if (row.want_text) {
    EXPECT_NE(ir::print_module(after).find(row.want_text), std::string::npos) << what;
  }
  const std::vector<double> params = ir::default_params(before);
  ir::PointEvaluator<double> f(before.scenes[0]), g(after.scenes[0]);
  int bad = 0;
  for (double x : kPoints) {
    for (double y : kPoints) {
      const double a = f.eval(x, y, 0, 0, params).field, b = g.eval(x, y, 0, 0, params).field;
      if (!values_agree(row.values, a, b) && bad++ < 3)
        ADD_FAILURE() << what << "at x=" << x << " y=" << y << ": " << a << " became " << b;
    }
  }
  check_boxes(before.scenes[0], after.scenes[0], params, what);
}

// Rows are named by their index in the table (the failure prints the row).
std::string row_name(const ::testing::TestParamInfo<Row>& info) { return "row" + std::to_string(info.index); }

class SimplifyRule : public ::testing::TestWithParam<Row> {};
TEST_P(SimplifyRule, RewritesAndKeepsValues) { check_row(GetParam()); }

// Lines shared by the rows: x, y and one constant.
#define XK(k) "  %0 = x\n  %1 = const " k "\n"
#define XY "  %0 = x\n  %1 = y\n"

const Row kSimplifyRows[] = {
    // multiplication by +-1, either side; by 0 and -0 kept (-0 for x < 0, NaN for infinite x)
    {simplify, XK("1") "  %2 = mul %0, %1\n  field %2\n", "x"},
    {simplify, XK("1") "  %2 = mul %1, %0\n  field %2\n", "x"},
    {simplify, XK("-1") "  %2 = mul %0, %1\n  field %2\n", "neg %0"},
    {simplify, XK("-1") "  %2 = mul %1, %0\n  field %2\n", "neg %0"},
    {simplify, XK("0") "  %2 = mul %0, %1\n  field %2\n", "mul %0, %1"},
    {simplify, XK("-0") "  %2 = mul %1, %0\n  field %2\n", "mul %1, %0"},
    {simplify, XK("2") "  %2 = mul %0, %1\n  field %2\n", "mul %0, %1"},
    {simplify, "  %0 = x\n  %1 = mul %0, %0\n  field %1\n", "sqr %0"},
    // division: x/1, x/-1, 1/x; -1/x, x/0 and x/-0 kept
    {simplify, XK("1") "  %2 = div %0, %1\n  field %2\n", "x"},
    {simplify, XK("-1") "  %2 = div %0, %1\n  field %2\n", "neg %0"},
    {simplify, XK("1") "  %2 = div %1, %0\n  field %2\n", "recip %0"},
    {simplify, XK("-1") "  %2 = div %1, %0\n  field %2\n", "div %1, %0"},
    {simplify, XK("0") "  %2 = div %0, %1\n  field %2\n", "div %0, %1"},
    {simplify, XK("-0") "  %2 = div %0, %1\n  field %2\n", "div %0, %1"},
    // addition of -0 always, of +0 only where the other side cannot be -0 (-0 + 0 = +0)
    {simplify, XK("-0") "  %2 = add %0, %1\n  field %2\n", "x"},
    {simplify, XK("-0") "  %2 = add %1, %0\n  field %2\n", "x"},
    {simplify, XK("0") "  %2 = add %0, %1\n  field %2\n", "add %0, %1"},
    {simplify, XK("0") "  %2 = add %1, %0\n  field %2\n", "add %1, %0"},
    {simplify, XK("0") "  %2 = abs %0\n  %3 = add %2, %1\n  field %3\n", "abs %0"},
    {simplify, XK("0") "  %2 = abs %0\n  %3 = add %1, %2\n  field %3\n", "abs %0"},
    {simplify, XK("0") "  %2 = sqr %0\n  %3 = add %2, %0\n  %4 = add %3, %1\n  field %4\n", "add %1, %0"},
    {simplify, XK("0") "  %2 = neg %0\n  %3 = add %2, %1\n  field %3\n", "sub %1, %0"},
    {simplify, XY "  %2 = neg %1\n  %3 = add %0, %2\n  field %3\n", "sub %0, %1"},
    {simplify, XY "  %2 = neg %1\n  %3 = add %2, %0\n  field %3\n", "sub %0, %1"},
    // subtraction: x - 0 only; x - -0 = x + 0 and 0 - x are not x or -x at zero
    {simplify, XK("0") "  %2 = sub %0, %1\n  field %2\n", "x"},
    {simplify, XK("-0") "  %2 = sub %0, %1\n  field %2\n", "sub %0, %1"},
    {simplify, XK("0") "  %2 = sub %1, %0\n  field %2\n", "sub %1, %0"},
    {simplify, XK("-0") "  %2 = sub %1, %0\n  field %2\n", "sub %1, %0"},
    {simplify, XY "  %2 = neg %1\n  %3 = sub %0, %2\n  field %3\n", "add %0, %1"},
    {simplify, "  %0 = x\n  %1 = sub %0, %0\n  field %1\n", "const 0", Values::Refines},
    // neg, sqr, abs
    {simplify, "  %0 = x\n  %1 = neg %0\n  %2 = neg %1\n  field %2\n", "x"},
    {simplify, "  %0 = x\n  %1 = neg %0\n  %2 = sqr %1\n  field %2\n", "sqr %0"},
    {simplify, "  %0 = x\n  %1 = abs %0\n  %2 = sqr %1\n  field %2\n", "sqr %0"},
    {simplify, "  %0 = x\n  %1 = neg %0\n  %2 = abs %1\n  field %2\n", "abs %0"},
    {simplify, "  %0 = x\n  %1 = abs %0\n  %2 = abs %1\n  field %2\n", "abs %0"},
    {simplify, "  %0 = x\n  %1 = sqr %0\n  %2 = abs %1\n  field %2\n", "sqr %0"},
    {simplify, "  %0 = x\n  %1 = exp %0\n  %2 = abs %1\n  field %2\n", "exp %0"},
    {simplify, "  %0 = x\n  %1 = sin %0\n  %2 = abs %1\n  field %2\n", "abs %1"},
    // pown
    {simplify, "  %0 = x\n  %1 = pown %0, 1\n  field %1\n", "x"},
    {simplify, "  %0 = x\n  %1 = pown %0, 0\n  field %1\n", "const 1"},
    {simplify, "  %0 = x\n  %1 = pown %0, 2\n  field %1\n", "sqr %0"},
    {simplify, "  %0 = x\n  %1 = pown %0, -1\n  field %1\n", "recip %0"},
    {simplify, "  %0 = x\n  %1 = pown %0, -2\n  field %1\n", "pown %0, -2"},
    {simplify, "  %0 = x\n  %1 = sqr %0\n  %2 = pown %1, 3\n  field %2\n", "pown %0, 6", Values::Close},
    {simplify, "  %0 = x\n  %1 = sqr %0\n  %2 = pown %1, -3\n  field %2\n", "pown %0, -6", Values::Close},
    {simplify, "  %0 = x\n  %1 = neg %0\n  %2 = pown %1, 4\n  field %2\n", "pown %0, 4"},
    {simplify, "  %0 = x\n  %1 = neg %0\n  %2 = pown %1, -4\n  field %2\n", "pown %0, -4"},
    {simplify, "  %0 = x\n  %1 = abs %0\n  %2 = pown %1, 6\n  field %2\n", "pown %0, 6"},
    {simplify, "  %0 = x\n  %1 = neg %0\n  %2 = pown %1, 3\n  field %2\n", "pown %1, 3"},
    {simplify, "  %0 = x\n  %1 = abs %0\n  %2 = pown %1, -3\n  field %2\n", "pown %1, -3"},
    {simplify, "  %0 = x\n  %1 = pown %0, 3\n  %2 = pown %1, -5\n  field %2\n", "pown %0, -15", Values::Close},
    {simplify, "  %0 = x\n  %1 = pown %0, -3\n  %2 = pown %1, -3\n  field %2\n", "pown %0, 9", Values::Close},
    // pow with an integer constant: pown (refines pow's NaN for x < 0); odd only off -0
    {simplify, XK("2") "  %2 = pow %0, %1\n  field %2\n", "pown %0, 2", Values::Refines},
    {simplify, XK("-2") "  %2 = pow %0, %1\n  field %2\n", "pown %0, -2", Values::Refines},
    {simplify, XK("0") "  %2 = pow %0, %1\n  field %2\n", "pown %0, 0", Values::Refines},
    {simplify, XK("3") "  %2 = pow %0, %1\n  field %2\n", "pow %0, %1"},
    {simplify, XK("-1") "  %2 = pow %0, %1\n  field %2\n", "pow %0, %1"},
    {simplify, XK("3") "  %2 = abs %0\n  %3 = pow %2, %1\n  field %3\n", "pown %1, 3"},
    {simplify, XK("-1") "  %2 = exp %0\n  %3 = pow %2, %1\n  field %3\n", "pown %1, -1", Values::Refines},
    {simplify, XK("0.5") "  %2 = pow %0, %1\n  field %2\n", "pow %0, %1"},
    {simplify, XK("-0.5") "  %2 = abs %0\n  %3 = pow %2, %1\n  field %3\n", "pow %2, %1"},
    // min, max, comparisons, logic, select
    {simplify, "  %0 = x\n  %1 = min %0, %0\n  field %1\n", "x"},
    {simplify, "  %0 = x\n  %1 = max %0, %0\n  field %1\n", "x"},
    {simplify, XY "  %2 = lt %0, %0\n  %3 = select %2, %0, %1\n  field %3\n", "select %2, %0, %1", Values::Exact,
     "%2 = bconst 0"},
    {simplify, XY "  %2 = gt %1, %1\n  %3 = select %2, %0, %1\n  field %3\n", "select %2, %0, %1", Values::Exact,
     "%2 = bconst 0"},
    {simplify, XY "  %2 = le %0, %0\n  %3 = select %2, %0, %1\n  field %3\n", "select %2, %0, %1", Values::Exact,
     "%2 = le %0, %0"},
    {simplify, XY "  %2 = eq %0, %0\n  %3 = select %2, %0, %1\n  field %3\n", "select %2, %0, %1", Values::Exact,
     "%2 = eq %0, %0"},
    {simplify, XY "  %2 = lt %0, %1\n  %3 = and %2, %2\n  %4 = select %3, %0, %1\n  field %4\n", "select %2, %0, %1"},
    {simplify, XY "  %2 = lt %0, %1\n  %3 = or %2, %2\n  %4 = select %3, %0, %1\n  field %4\n", "select %2, %0, %1"},
    {simplify, XY "  %2 = lt %0, %1\n  %3 = not %2\n  %4 = not %3\n  %5 = select %4, %0, %1\n  field %5\n",
     "select %2, %0, %1"},
    {simplify, XY "  %2 = lt %0, %1\n  %3 = select %2, %0, %0\n  field %3\n", "x"},
    {simplify, XY "  %2 = lt %0, %1\n  %3 = not %2\n  %4 = select %3, %0, %1\n  field %4\n", "select %2, %1, %0"},
};

INSTANTIATE_TEST_SUITE_P(Rows, SimplifyRule, ::testing::ValuesIn(kSimplifyRows), row_name);

class ConstFoldRule : public ::testing::TestWithParam<Row> {};
TEST_P(ConstFoldRule, FoldsAndKeepsValues) { check_row(GetParam()); }

#define KK(a, b) "  %0 = x\n  %1 = const " a "\n  %2 = const " b "\n"

const Row kConstFoldRows[] = {
    {const_fold, KK("2", "3") "  %3 = mul %1, %2\n  field %3\n", "const 6"},
    {const_fold, KK("0", "-0") "  %3 = add %1, %2\n  field %3\n", "const 0"},
    {const_fold, KK("-0", "-0") "  %3 = add %1, %2\n  field %3\n", "const -0"},
    {const_fold, KK("-0", "0") "  %3 = sub %1, %2\n  field %3\n", "const -0"},
    {const_fold, KK("0", "0") "  %3 = sub %1, %2\n  field %3\n", "const 0"},
    {const_fold, KK("0", "-1") "  %3 = mul %1, %2\n  field %3\n", "const -0"},
    {const_fold, KK("-1", "0") "  %3 = mul %1, %2\n  field %3\n", "const -0"},
    {const_fold, KK("1", "0") "  %3 = div %1, %2\n  field %3\n", "const inf"},
    {const_fold, KK("1", "-0") "  %3 = div %1, %2\n  field %3\n", "const -inf"},
    {const_fold, KK("0", "0") "  %3 = div %1, %2\n  field %3\n", "div %1, %2"},         // NaN: kept
    {const_fold, KK("inf", "0") "  %3 = mul %1, %2\n  field %3\n", "mul %1, %2"},       // NaN: kept
    {const_fold, KK("inf", "inf") "  %3 = sub %1, %2\n  field %3\n", "sub %1, %2"},     // NaN: kept
    {const_fold, KK("-1", "0") "  %3 = sqrt %1\n  field %3\n", "sqrt %1"},               // NaN: kept
    {const_fold, KK("-0", "0") "  %3 = neg %1\n  field %3\n", "const 0"},
    {const_fold, KK("-0", "0") "  %3 = recip %1\n  field %3\n", "const -inf"},
    {const_fold, KK("-0", "0") "  %3 = pown %1, -1\n  field %3\n", "const -inf"},
    {const_fold, KK("-0", "0") "  %3 = pown %1, -2\n  field %3\n", "const inf"},
    {const_fold, KK("-2", "0") "  %3 = pown %1, 3\n  field %3\n", "const -8"},
    {const_fold, KK("-8", "0.5") "  %3 = pow %1, %2\n  field %3\n", "pow %1, %2"},      // NaN: kept
    {const_fold, KK("4", "0.5") "  %3 = pow %1, %2\n  field %3\n", "const 2"},
    {const_fold, KK("-0", "0") "  %3 = sqrt %1\n  field %3\n", "const -0"},
    {const_fold, KK("-0", "0") "  %3 = abs %1\n  field %3\n", "const 0"},
    {const_fold, KK("-0", "0") "  %3 = sign %1\n  field %3\n", "const -0"},
    {const_fold, KK("-0", "0") "  %3 = min %1, %2\n  field %3\n", "const -0"},
    {const_fold, KK("-0.5", "0") "  %3 = floor %1\n  field %3\n", "const -1"},
    {const_fold, KK("-0.25", "0") "  %3 = fract %1\n  field %3\n", "const 0.75"},
    {const_fold, KK("-5", "3") "  %3 = mod %1, %2\n  field %3\n", "const 1"},
    {const_fold, KK("1", "0") "  %3 = mod %1, %2\n  field %3\n", "mod %1, %2"},          // NaN: kept
    {const_fold, KK("-0", "-1") "  %3 = atan2 %1, %2\n  field %3\n", "const 3.141592653589793"},  // one zero
    // conditions on constants, and/or with one constant side, select on a constant
    {const_fold, KK("-0", "0") "  %3 = lt %1, %2\n  %4 = select %3, %0, %1\n  field %4\n", "const -0"},
    {const_fold, KK("-0", "0") "  %3 = eq %1, %2\n  %4 = select %3, %0, %1\n  field %4\n", "x"},
    {const_fold, KK("1", "2") "  %3 = lt %0, %1\n  %4 = bconst 1\n  %5 = and %4, %3\n  %6 = select %5, %0, %2\n"
                 "  field %6\n", "select %3, %0, %2"},
    {const_fold, KK("1", "2") "  %3 = lt %0, %1\n  %4 = bconst 0\n  %5 = and %3, %4\n  %6 = select %5, %0, %2\n"
                 "  field %6\n", "const 2"},
    {const_fold, KK("1", "2") "  %3 = lt %0, %1\n  %4 = bconst 1\n  %5 = or %3, %4\n  %6 = select %5, %0, %2\n"
                 "  field %6\n", "x"},
    {const_fold, KK("1", "2") "  %3 = lt %0, %1\n  %4 = bconst 0\n  %5 = or %4, %3\n  %6 = select %5, %0, %2\n"
                 "  field %6\n", "select %3, %0, %2"},
    {const_fold, KK("1", "2") "  %3 = bconst 0\n  %4 = not %3\n  %5 = select %4, %0, %2\n  field %5\n", "x"},
};

INSTANTIATE_TEST_SUITE_P(Rows, ConstFoldRule, ::testing::ValuesIn(kConstFoldRows), row_name);

// The rows above cover every op simplify rewrites; a rule added for a new op
// needs a row (ir/Ops.def lists them).
TEST(RuleRows, EverySimplifiedOpHasARow) {
  const char* ops[] = {" = mul ", " = div ", " = add ", " = sub ", " = neg ", " = sqr ", " = abs ", " = pown ",
                       " = pow ", " = min ", " = max ", " = lt ", " = gt ", " = and ", " = or ", " = not ",
                       " = select "};
  for (const char* op : ops) {
    int rows = 0;
    for (const Row& r : kSimplifyRows) rows += std::string(r.body).find(op) != std::string::npos;
    EXPECT_GE(rows, 1) << op;
  }
}

}  // namespace
}  // namespace csg::passes
