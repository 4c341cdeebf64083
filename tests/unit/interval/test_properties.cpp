// Properties: inclusion monotonicity (X in Y => F(X) in F(Y)) and agreement
// of float with double results up to rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "ia_test_support.hpp"

namespace {

using namespace ia_test;
namespace ia = csg::ia;

template <class T> using I = ia::Interval<T>;
template <class T> using Un = std::function<I<T>(I<T>)>;
template <class T> using Bin = std::function<I<T>(I<T>, I<T>)>;

template <class T> std::vector<std::pair<std::string, Bin<T>>> all_ops() {
  std::vector<std::pair<std::string, Bin<T>>> v;
  auto u = [&v](const char* n, Un<T> f) { v.emplace_back(n, [f](I<T> x, I<T>) { return f(x); }); };
  auto b = [&v](const char* n, Bin<T> f) { v.emplace_back(n, f); };
  b("add", [](I<T> x, I<T> y) { return x + y; });
  b("sub", [](I<T> x, I<T> y) { return x - y; });
  b("mul", [](I<T> x, I<T> y) { return x * y; });
  b("div", [](I<T> x, I<T> y) { return x / y; });
  b("min", [](I<T> x, I<T> y) { return ia::min(x, y); });
  b("max", [](I<T> x, I<T> y) { return ia::max(x, y); });
  b("pow", [](I<T> x, I<T> y) { return ia::pow(x, y); });
  b("atan2", [](I<T> x, I<T> y) { return ia::atan2(x, y); });
  b("mod", [](I<T> x, I<T> y) { return ia::mod(x, y); });
  b("hull", [](I<T> x, I<T> y) { return ia::hull(x, y); });
  b("intersect", [](I<T> x, I<T> y) { return ia::intersect(x, y); });
  u("neg", [](I<T> x) { return -x; });
  u("recip", [](I<T> x) { return ia::recip(x); });
  u("sqr", [](I<T> x) { return ia::sqr(x); });
  u("sqrt", [](I<T> x) { return ia::sqrt(x); });
  u("cbrt", [](I<T> x) { return ia::cbrt(x); });
  u("exp", [](I<T> x) { return ia::exp(x); });
  u("log", [](I<T> x) { return ia::log(x); });
  u("sin", [](I<T> x) { return ia::sin(x); });
  u("cos", [](I<T> x) { return ia::cos(x); });
  u("tan", [](I<T> x) { return ia::tan(x); });
  u("abs", [](I<T> x) { return ia::abs(x); });
  u("sign", [](I<T> x) { return ia::sign(x); });
  u("floor", [](I<T> x) { return ia::floor(x); });
  u("ceil", [](I<T> x) { return ia::ceil(x); });
  u("fract", [](I<T> x) { return ia::fract(x); });
  u("pown3", [](I<T> x) { return ia::pown(x, 3); });
  u("pown-4", [](I<T> x) { return ia::pown(x, -4); });
  u("pown500", [](I<T> x) { return ia::pown(x, 500); });
  u("asin", [](I<T> x) { return ia::asin(x); });
  u("acos", [](I<T> x) { return ia::acos(x); });
  u("atan", [](I<T> x) { return ia::atan(x); });
  u("sinh", [](I<T> x) { return ia::sinh(x); });
  u("cosh", [](I<T> x) { return ia::cosh(x); });
  u("tanh", [](I<T> x) { return ia::tanh(x); });
  u("trunc", [](I<T> x) { return ia::trunc(x); });
  u("log10", [](I<T> x) { return ia::log10(x); });
  return v;
}

// A random sub-interval of y (sometimes y itself, sometimes a point).
template <class T> I<T> sub_interval(Gen<T>& g, I<T> y) {
  if (g.pick(8) == 0) return y;
  const auto p = g.points(y, 2);
  const T a = p[static_cast<std::size_t>(g.pick(static_cast<int>(p.size())))];
  const T b = p[static_cast<std::size_t>(g.pick(static_cast<int>(p.size())))];
  return a <= b ? I<T>::of(a, b) : I<T>::of(b, a);
}

// Exact for everything built on IEEE operations. libm is not monotone (glibc
// cbrt(max - ulp) > cbrt(max)), so libm-based ops are monotone up to their
// widening: a bound may poke out by 2 * CSG_IA_CBRT_ULPS double steps
// (float: by one step after narrowing).
template <class T> bool libm_based(const std::string& n) {
  for (const char* m : {"pow", "atan2", "cbrt", "exp", "log", "sin", "cos", "tan", "asin", "acos", "atan",
                        "sinh", "cosh", "tanh", "log10"})
    if (n == m) return true;
  return false;
}
template <class T> I<T> widen(I<T> x, int steps) {
  return x.is_empty() ? x : I<T>{ia::step(x.lo, -steps), ia::step(x.hi, steps)};
}

template <class T> void check_monotone(std::uint64_t seed) {
  const int tol = std::is_same_v<T, double> ? 2 * CSG_IA_CBRT_ULPS : 1;
  for (const auto& [name, f] : all_ops<T>()) {
    Gen<T> g(seed);
    int bad = 0;
    for (int i = 0; i < 3000; ++i) {
      const I<T> y1 = g.interval(), y2 = g.interval();
      const I<T> x1 = sub_interval(g, y1), x2 = sub_interval(g, y2);
      const I<T> fx = f(x1, x2), fy0 = f(y1, y2);
      const I<T> fy = libm_based<T>(name) ? widen(fy0, tol) : fy0;
      if (!ia::subset(fx, fy) && bad++ < 3)
        ADD_FAILURE() << name << ": F(" << str(x1) << ", " << str(x2) << ") = " << str(fx) << " not in F(" << str(y1)
                      << ", " << str(y2) << ") = " << str(fy);
    }
    EXPECT_EQ(bad, 0) << name;
  }
}
TEST(Properties, InclusionMonotoneF64) { check_monotone<double>(7001); }
TEST(Properties, InclusionMonotoneF32) { check_monotone<float>(7002); }

// Float vs double on float-exact inputs. Let N = outward float rounding of
// the double result. Functions computed through the double core give exactly
// N; exp, log, sin, cos (float: poly_elementary.hpp, double: libm) give N
// within one float step per bound; single-rounding ops (+ - * / recip sqr sqrt) give N widened by at most
// one float step per bound; exact ops give the double result itself; mod
// (several roundings, a floor) only shares the true set with it.
TEST(Properties, FloatAgreesWithDouble) {
  const auto fs = all_ops<float>();
  const auto ds = all_ops<double>();
  ASSERT_EQ(fs.size(), ds.size());
  const std::vector<std::string> one_step = {"add", "sub", "mul", "div", "recip", "sqr", "sqrt", "fract", "mod"};
  const std::vector<std::string> poly_ops = {"exp", "log", "sin", "cos"};  // poly_elementary.hpp in float
  for (std::size_t k = 0; k < fs.size(); ++k) {
    const std::string& name = fs[k].first;
    const bool loose = std::find(one_step.begin(), one_step.end(), name) != one_step.end();
    const bool poly = std::find(poly_ops.begin(), poly_ops.end(), name) != poly_ops.end();
    Gen<float> g(9000 + k);
    int bad = 0;
    for (int i = 0; i < 5000; ++i) {
      const I<float> x = g.interval(), y = g.interval();
      const I<float> rf = fs[k].second(x, y);
      const I<double> rd = ds[k].second({x.lo, x.hi}, {y.lo, y.hi});
      const I<float> n = rd.is_empty() ? I<float>::empty() : I<float>{ia::float_down(rd.lo), ia::float_up(rd.hi)};
      bool ok;
      if (poly) {  // own polynomials in float, widened libm in double: one float step apart at most
        ok = n.is_empty() ? rf.is_empty()
                          : (!rf.is_empty() && rf.lo >= ia::next_down(n.lo) && rf.lo <= ia::next_up(n.lo) &&
                             rf.hi >= ia::next_down(n.hi) && rf.hi <= ia::next_up(n.hi));
      } else if (!loose) {
        ok = n.is_empty() ? rf.is_empty() : (rf.lo == n.lo && rf.hi == n.hi);
      } else if (name == "mod") {  // several roundings: only "both enclose one set" holds
        ok = (rf.is_empty() && n.is_empty()) || !ia::intersect(rf, n).is_empty();
      } else {
        ok = ia::subset(n, rf) && (n.is_empty() || (rf.lo >= ia::next_down(n.lo) && rf.hi <= ia::next_up(n.hi)));
      }
      if (!ok && bad++ < 3)
        ADD_FAILURE() << name << " x=" << str(x) << " y=" << str(y) << " float " << str(rf) << " double "
                      << str(rd) << " narrowed " << str(n);
    }
    EXPECT_EQ(bad, 0) << name;
  }
}

}  // namespace
