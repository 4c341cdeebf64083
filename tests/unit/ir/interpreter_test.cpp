#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "compiler/ir/builder.hpp"
#include "compiler/ir/interpreter.hpp"
#include "tests/unit/ir/ir_test_util.hpp"

namespace csg::ir {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// fn.field = op applied to x, y, z (as many as its arity; booleans come from x < y etc.).
Function single_op(Op op) {
  Function fn;
  fn.name = "op";
  Builder b(fn);
  const ValueId x = b.coord(Op::X), y = b.coord(Op::Y), z = b.coord(Op::Z);
  const ValueId one = b.constant(1), zero = b.constant(0);
  const ValueId p = b.op(Op::Lt, x, y), q = b.op(Op::Lt, y, z);
  ValueId r = 0;
  const OpInfo& info = op_info(op);
  if (info.result == ValueType::B) {
    ValueId v;
    if (op == Op::BConst) v = b.bconst(true);
    else if (op == Op::And || op == Op::Or) v = b.op(op, p, q);
    else if (op == Op::Not) v = b.op(op, p);
    else v = b.op(op, x, y);
    r = b.op(Op::Select, v, one, zero);
  } else if (op == Op::Const) {
    r = b.constant(2.5);
  } else if (op == Op::X || op == Op::Y || op == Op::Z || op == Op::T) {
    r = b.coord(op);
  } else if (op == Op::Param) {
    r = b.param(1);
  } else if (op == Op::Pown) {
    r = b.pown(x, -3);
  } else if (op == Op::Select) {
    r = b.op(op, p, y, z);
  } else if (info.arity == 3) {
    r = b.op(op, x, y, z);
  } else if (info.arity == 1) {
    r = b.op(op, x);
  } else {
    r = b.op(op, x, y);
  }
  fn.field = r;
  fn.material = zero;
  return fn;
}

// What each op must give at (x, y, z, t), from the std:: functions.
double expected(Op op, double x, double y, double z, double t, const std::vector<double>& params) {
  const auto truth = [](bool v) { return v ? 1.0 : 0.0; };
  switch (op) {
    case Op::Const: return 2.5;
    case Op::X: return x;
    case Op::Y: return y;
    case Op::Z: return z;
    case Op::T: return t;
    case Op::Param: return params[1];
    case Op::Add: return x + y;
    case Op::Sub: return x - y;
    case Op::Mul: return x * y;
    case Op::Div: return x / y;
    case Op::Neg: return -x;
    case Op::Recip: return 1 / x;
    case Op::Sqr: return x * x;
    case Op::Pown: return 1 / (x * x * x);
    case Op::Pow: return x < 0 || (x == 0 && !(y > 0)) ? kNaN : std::pow(x, y);
    case Op::Sqrt: return std::sqrt(x);
    case Op::Cbrt: return std::cbrt(x);
    case Op::Exp: return std::exp(x);
    case Op::Log: return std::log(x);
    case Op::Sin: return std::sin(x);
    case Op::Cos: return std::cos(x);
    case Op::Tan: return std::tan(x);
    case Op::Atan2: return x == 0 && y == 0 ? kNaN : std::atan2(x, y);
    case Op::Abs: return std::fabs(x);
    case Op::Sign: return x > 0 ? 1 : x < 0 ? -1 : x;
    case Op::Min: return std::isnan(x) || std::isnan(y) ? kNaN : std::fmin(x, y);
    case Op::Max: return std::isnan(x) || std::isnan(y) ? kNaN : std::fmax(x, y);
    case Op::Floor: return std::floor(x);
    case Op::Fract: return x - std::floor(x);
    case Op::Mod: return x - y * std::floor(x / y);
    case Op::Lt: return truth(x < y);
    case Op::Le: return truth(x <= y);
    case Op::Gt: return truth(x > y);
    case Op::Ge: return truth(x >= y);
    case Op::Eq: return truth(x == y);
    case Op::Ne: return truth(x != y);
    case Op::BConst: return 1;
    case Op::And: return truth(x < y && y < z);
    case Op::Or: return truth(x < y || y < z);
    case Op::Not: return truth(!(x < y));
    case Op::Select: return x < y ? y : z;
    case Op::RUnion: {
      const double d = x - z * y;
      return (x + y - std::sqrt(std::fabs(d * d + (1 - z * z) * (y * y)))) / (1 + z);
    }
    case Op::SmoothUnion: {
      const double q = 0.5 + 0.5 * (y - x) / z;
      const double h = std::isnan(q) ? q : std::fmin(std::fmax(q, 0.0), 1.0);
      return y * (1 - h) + x * h - z * h * (1 - h);
    }
    case Op::Asin: return std::asin(x);
    case Op::Acos: return std::acos(x);
    case Op::Atan: return std::atan(x);
    case Op::Sinh: return std::sinh(x);
    case Op::Cosh: return std::cosh(x);
    case Op::Tanh: return std::tanh(x);
    case Op::Ceil: return std::ceil(x);
    case Op::Trunc: return std::trunc(x);
    case Op::Log10: return std::log10(x);
    case Op::PaskoUnion: {
      const double d = x - 0 * y;
      return (x + y - std::sqrt(std::fabs(d * d + (1 - 0 * 0) * (y * y)))) / (1 + 0) - z / (1 + x * x + y * y);
    }
  }
  return kNaN;
}

bool same(double a, double b, double rel) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (a == b) return true;
  return std::fabs(a - b) <= rel * std::fmax(std::fabs(a), std::fabs(b));
}

TEST(PointEval, EveryOpMatchesStd) {
  const std::vector<double> params = {0.25, -1.75};
  const double pts[][4] = {{0.3, 1.7, -2.0, 0.5}, {-1.25, 0.5, 0.75, 2.0}, {2.0, 2.0, 3.0, -1.0},
                           {0.0, -0.5, 0.5, 0.0}, {5.5, -3.0, 1.0, 1.0}, {kNaN, 1.0, 2.0, 0.0},
                           {kInf, 2.0, -kInf, 1.0}, {-0.0, 0.0, 1e300, 0.0}};
  for (int i = 0; i < kOpCount; ++i) {
    const Op op = static_cast<Op>(i);
    PointEvaluator<double> ev(single_op(op));
    PointEvaluator<float> evf(single_op(op));
    for (const auto& p : pts) {
      const double want = expected(op, p[0], p[1], p[2], p[3], params);
      const double got = ev.eval(p[0], p[1], p[2], p[3], params).field;
      EXPECT_TRUE(same(got, want, 1e-15)) << op_info(op).name << " at " << p[0] << "," << p[1]
                                          << ": got " << got << " want " << want;
      const auto f = [](double v) { return static_cast<float>(v); };
      const double gotf = static_cast<double>(evf.eval(f(p[0]), f(p[1]), f(p[2]), f(p[3]), params).field);
      const double wantf = expected(op, static_cast<double>(f(p[0])), static_cast<double>(f(p[1])),
                                    static_cast<double>(f(p[2])), static_cast<double>(f(p[3])),
                                    {static_cast<double>(f(params[0])), static_cast<double>(f(params[1]))});
      if (!std::isinf(wantf) && std::fabs(wantf) < 1e30) {
        EXPECT_TRUE(same(gotf, wantf, 1e-5)) << "float " << op_info(op).name << " at " << p[0] << ","
                                             << p[1] << ": got " << gotf << " want " << wantf;
      }
    }
  }
}

TEST(PointEval, NaNAndSignedZeroRules) {
  const std::vector<double> none;
  auto at = [&](Op op, double x, double y) {
    return PointEvaluator<double>(single_op(op)).eval(x, y, 0, 0, {{0.0, 0.0}}).field;
  };
  EXPECT_TRUE(std::isnan(at(Op::Min, kNaN, 1)));  // not std::fmin
  EXPECT_TRUE(std::isnan(at(Op::Min, 1, kNaN)));
  EXPECT_TRUE(std::isnan(at(Op::Max, kNaN, 1)));
  EXPECT_TRUE(std::signbit(at(Op::Min, -0.0, 0.0)));  // a tie keeps the first operand
  EXPECT_FALSE(std::signbit(at(Op::Min, 0.0, -0.0)));
  EXPECT_TRUE(std::isnan(at(Op::Pow, -2, 2)));        // real power: pown is the integer one
  EXPECT_TRUE(std::isnan(at(Op::Pow, 0, 0)));
  EXPECT_EQ(at(Op::Pow, 0, 2), 0.0);
  EXPECT_TRUE(std::isnan(at(Op::Sign, kNaN, 0)));
  EXPECT_TRUE(std::signbit(at(Op::Sign, -0.0, 0)));
  EXPECT_EQ(at(Op::Lt, kNaN, 1), 0.0);
  EXPECT_EQ(at(Op::Ne, kNaN, kNaN), 1.0);
  EXPECT_TRUE(std::isnan(at(Op::Atan2, 0.0, -0.0)));  // no angle at the origin
  EXPECT_EQ(at(Op::Pown, -0.0, 0), -kInf);  // pown(-0, -3)
  (void)none;
}

TEST(PointEval, ParamsMustBeGiven) {
  PointEvaluator<double> ev(single_op(Op::Param));
  EXPECT_THROW(ev.eval(0, 0, 0, 0, {}), std::invalid_argument);
}

TEST(PointEval, TapeKeepsOnlyLiveInstructions) {
  const Function fn = single_op(Op::Neg);  // x, y, z, 1, 0, lt, lt, neg: y, z, lt, lt, 1 are dead
  const Tape tape = compile_tape(fn);
  EXPECT_EQ(tape.steps.size(), 3u);  // x, 0, neg x
}

// ---- gradients ----

TEST(Gradient, OneSidedRulesAtKinks) {
  auto grad = [](Op op, double x, double y) {
    return GradientEvaluator<double>(single_op(op)).eval(x, y, 0, 0, {{0.0, 0.0}});
  };
  EXPECT_EQ(grad(Op::Abs, 0, 0).dfdx, 0.0);
  EXPECT_EQ(grad(Op::Abs, -2, 0).dfdx, -1.0);
  EXPECT_EQ(grad(Op::Min, 1, 1).dfdx, 1.0);  // tie: the first operand
  EXPECT_EQ(grad(Op::Min, 1, 1).dfdy, 0.0);
  EXPECT_EQ(grad(Op::Max, 1, 1).dfdx, 1.0);
  EXPECT_EQ(grad(Op::Min, 2, 1).dfdy, 1.0);
  EXPECT_EQ(grad(Op::Floor, 1.5, 0).dfdx, 0.0);
  EXPECT_EQ(grad(Op::Fract, 1.5, 0).dfdx, 1.0);
  EXPECT_EQ(grad(Op::Sign, 1.5, 0).dfdx, 0.0);
  EXPECT_EQ(grad(Op::Mul, 3, 4).dfdx, 4.0);
  EXPECT_EQ(grad(Op::Mul, 3, 4).dfdy, 3.0);
  EXPECT_EQ(grad(Op::Select, 1, 2).dfdy, 1.0);  // x < y: takes y
  EXPECT_EQ(grad(Op::Sqrt, 4, 0).dfdx, 0.25);
  EXPECT_DOUBLE_EQ(grad(Op::Asin, 0.6, 0).dfdx, 1.25);   // 1 / sqrt(1 - 0.36)
  EXPECT_DOUBLE_EQ(grad(Op::Acos, 0.6, 0).dfdx, -1.25);
  EXPECT_DOUBLE_EQ(grad(Op::Atan, 2, 0).dfdx, 0.2);      // 1 / (1 + 4)
  EXPECT_DOUBLE_EQ(grad(Op::Sinh, 1, 0).dfdx, std::cosh(1.0));
  EXPECT_DOUBLE_EQ(grad(Op::Cosh, 1, 0).dfdx, std::sinh(1.0));
  EXPECT_DOUBLE_EQ(grad(Op::Tanh, 0, 0).dfdx, 1.0);
  EXPECT_EQ(grad(Op::Ceil, 1.5, 0).dfdx, 0.0);
  EXPECT_EQ(grad(Op::Trunc, -1.5, 0).dfdx, 0.0);
  EXPECT_DOUBLE_EQ(grad(Op::Log10, 10, 0).dfdx, 1 / (10 * std::log(10.0)));
}

template <class T> class Evaluators : public ::testing::Test {};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Evaluators, Precisions);

// Central differences in double; the float evaluator is compared loosely.
TYPED_TEST(Evaluators, GradientMatchesCentralDifferences) {
  using T = TypeParam;
  const double tol = std::is_same_v<T, float> ? 2e-2 : 1e-5;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  int checked = 0, agreed = 0;
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const Module m = test::random_module(seed, {.size = 16, .booleans = false, .smooth_only = true});
    const Function& fn = m.scenes[0];
    const auto params = default_params(m);
    GradientEvaluator<T> g(fn);
    PointEvaluator<double> f(fn);
    for (int k = 0; k < 10; ++k) {
      const double p[3] = {u(rng), u(rng), u(rng)};
      const auto gr = g.eval(static_cast<T>(p[0]), static_cast<T>(p[1]), static_cast<T>(p[2]), T(0.5), params);
      const double got[3] = {static_cast<double>(gr.dfdx), static_cast<double>(gr.dfdy), static_cast<double>(gr.dfdz)};
      for (int a = 0; a < 3; ++a) {
        const double h = 1e-6;
        double lo[3] = {p[0], p[1], p[2]}, hi[3] = {p[0], p[1], p[2]};
        lo[a] -= h;
        hi[a] += h;
        const double fd = (f.eval(hi[0], hi[1], hi[2], 0.5, params).field -
                           f.eval(lo[0], lo[1], lo[2], 0.5, params).field) / (2 * h);
        if (!std::isfinite(fd) || !std::isfinite(got[a]) || std::fabs(fd) > 1e4) continue;
        ++checked;
        agreed += std::fabs(fd - got[a]) <= tol * std::fmax(1.0, std::fabs(fd));
      }
    }
  }
  EXPECT_GT(checked, 1000);
  // A few samples straddle a kink of abs/min/max within h.
  EXPECT_GE(agreed, checked * 97 / 100) << agreed << " of " << checked;
}

// ---- boxes: the interval result encloses every point value in the box ----

// Points are evaluated wider than the box (long double for double boxes,
// double for float boxes), nearer the real value than T itself.
template <class T> struct Wider;
template <> struct Wider<double> { using type = long double; };
template <> struct Wider<float> { using type = double; };

TYPED_TEST(Evaluators, BoxEnclosesSampledPoints) {
  using T = TypeParam;
  using W = typename Wider<T>::type;
  using I = ia::Interval<T>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3), w(0, 1.5), s(0, 1);
  int checked = 0;
  for (std::uint32_t seed = 1; seed <= 150; ++seed) {
    const Module m = test::random_module(seed, {.size = 20});
    const Function& fn = m.scenes[0];
    const auto params = default_params(m);
    BoxEvaluator<T> box(fn);
    PointEvaluator<W> pt(fn);
    for (int b = 0; b < 8; ++b) {
      T lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        const double c = u(rng), r = b == 0 ? 0 : w(rng);
        lo[a] = static_cast<T>(c - r);
        hi[a] = static_cast<T>(c + r);
      }
      const T t = static_cast<T>(s(rng));
      const I out = box.eval(I::of(lo[0], hi[0]), I::of(lo[1], hi[1]), I::of(lo[2], hi[2]), t, params);
      for (int k = 0; k < 16; ++k) {
        T p[3];
        for (int a = 0; a < 3; ++a)
          p[a] = k == 0 ? lo[a] : k == 1 ? hi[a] : static_cast<T>(lo[a] + static_cast<T>(s(rng)) * (hi[a] - lo[a]));
        for (int a = 0; a < 3; ++a) p[a] = std::fmin(std::fmax(p[a], lo[a]), hi[a]);
        const W v = pt.eval(static_cast<W>(p[0]), static_cast<W>(p[1]), static_cast<W>(p[2]), static_cast<W>(t),
                            params).field;
        // The claim is about real arithmetic: no claim where some step left the
        // reals (NaN outside a domain; inf from x/0, log(0) or overflow).
        if (!test::stayed_real(pt)) continue;
        ++checked;
        const bool ok = !out.is_empty() && static_cast<W>(out.lo) <= v && v <= static_cast<W>(out.hi);
        ASSERT_TRUE(ok) << "seed " << seed << ": value " << static_cast<double>(v) << " at (" << p[0] << ", " << p[1] << ", "
                        << p[2] << ") outside [" << out.lo << ", " << out.hi << "]\n"
                        << print_module(m);
      }
    }
  }
  EXPECT_GT(checked, 5000);
}

TYPED_TEST(Evaluators, PointBoxAgreesWithPointValue) {
  using T = TypeParam;
  using I = ia::Interval<T>;
  const Function fn = single_op(Op::Add);
  BoxEvaluator<T> box(fn);
  const I out = box.eval(I::point(T(1)), I::point(T(2)), I::point(T(0)), T(0), {});
  EXPECT_TRUE(out.contains(T(3)));
  EXPECT_LT(out.hi - out.lo, T(1e-5));
  const I wide = box.eval(I::of(T(0), T(1)), I::of(T(-1), T(1)), I::point(T(0)), I::point(T(0)), {});
  EXPECT_LE(wide.lo, T(-1));
  EXPECT_GE(wide.hi, T(2));
  EXPECT_GT(wide.lo, T(-1.001));
}

}  // namespace
}  // namespace csg::ir
