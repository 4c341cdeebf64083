// Random containment: for >= 10,000 random intervals per op and precision,
// the op evaluated on points inside the inputs, in higher precision (long
// double for double, double for float), lies inside the interval result.
// A NaN reference means the point is outside the op's domain and is skipped.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ia_test_support.hpp"

namespace {

using namespace ia_test;
namespace ia = csg::ia;

constexpr int kIntervals = 10000;

template <class T> void expect_valid(Interval<T> r, const std::string& what) {
  const bool canonical_empty = r.lo == Interval<T>::inf() && r.hi == -Interval<T>::inf();
  const bool ok = canonical_empty || (r.lo <= r.hi && r.lo != Interval<T>::inf() && r.hi != -Interval<T>::inf());
  ASSERT_TRUE(ok) << "invalid result " << str(r) << " for " << what;
}

template <class T> T canon(T p) { return p == T(0) ? T(0) : p; }  // one zero

template <class T, class F, class R>
void check_unary(std::uint64_t seed, F f, R ref) {
  using H = WiderT<T>;
  Gen<T> g(seed);
  long checked = 0, bad = 0;
  for (int i = 0; i < kIntervals; ++i) {
    const Interval<T> x = g.interval();
    const Interval<T> r = f(x);
    expect_valid(r, str(x));
    for (T p : g.points(x)) {
      const H v = ref(static_cast<H>(canon(p)));
      if (v != v) continue;
      ++checked;
      if (!(static_cast<H>(r.lo) <= v && v <= static_cast<H>(r.hi)) && bad++ < 5)
        ADD_FAILURE() << "x=" << str(x) << " p=" << static_cast<double>(p) << " f(p)=" << static_cast<double>(v)
                      << " result " << str(r);
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(checked, kIntervals);
}

template <class T, class F, class R>
void check_binary(std::uint64_t seed, F f, R ref) {
  using H = WiderT<T>;
  Gen<T> g(seed);
  long checked = 0, bad = 0;
  for (int i = 0; i < kIntervals; ++i) {
    const Interval<T> x = g.interval(), y = g.interval();
    const Interval<T> r = f(x, y);
    expect_valid(r, str(x) + " " + str(y));
    const auto px = g.points(x, 2), py = g.points(y, 2);
    for (std::size_t a = 0; a < px.size(); ++a) {
      for (std::size_t b = 0; b < py.size(); ++b) {
        if (a > 1 && b > 1 && ((a + b) % 3) != 0) continue;  // all bound pairs, some inner ones
        const H v = ref(static_cast<H>(canon(px[a])), static_cast<H>(canon(py[b])));
        if (v != v) continue;
        ++checked;
        if (!(static_cast<H>(r.lo) <= v && v <= static_cast<H>(r.hi)) && bad++ < 5)
          ADD_FAILURE() << "x=" << str(x) << " y=" << str(y) << " p=" << static_cast<double>(px[a]) << ","
                        << static_cast<double>(py[b]) << " f(p)=" << static_cast<double>(v) << " result " << str(r);
      }
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(checked, kIntervals);
}

constexpr auto kNaN = std::numeric_limits<long double>::quiet_NaN();
template <class H> H nan_of() { return static_cast<H>(kNaN); }

// References on points; NaN outside the domain.
struct Ref {
  template <class H> static H fract(H v) { return v - std::floor(v); }
  template <class H> static H mod(H x, H y) {
    if (y == 0) return nan_of<H>();
    H r = std::fmod(x, y);  // exact
    if (r != 0 && ((r < 0) != (y < 0))) r += y;
    return r;
  }
  template <class H> static H sign(H v) { return v > 0 ? H(1) : (v < 0 ? H(-1) : H(0)); }
  // libm's sinh and tanh are off by an ulp of H near 0, where the library's
  // bounds |sinh x| >= |x| >= |tanh x| are tight: the series there.
  template <class H> static H sinh(H v) {
    return std::fabs(v) < H(1e-3) ? v * (1 + v * v / 6 * (1 + v * v / 20)) : std::sinh(v);
  }
  template <class H> static H tanh(H v) {
    return std::fabs(v) < H(1e-3) ? v * (1 - v * v / 3 * (1 - v * v * 2 / 5)) : std::tanh(v);
  }
};

#define CSG_IA_RANDOM_TEST(name, seed, check, op, ref)                                  \
  TEST(RandomContainment, name##_f64) { check<double>(seed, op, ref); }                 \
  TEST(RandomContainment, name##_f32) { check<float>(seed + 1, op, ref); }

#define U(expr) [](auto x) { return expr; }
#define B(expr) [](auto x, auto y) { return expr; }

CSG_IA_RANDOM_TEST(add, 11, check_binary, B(x + y), B(x + y))
CSG_IA_RANDOM_TEST(sub, 13, check_binary, B(x - y), B(x - y))
CSG_IA_RANDOM_TEST(mul, 17, check_binary, B(x * y), B(x * y))
CSG_IA_RANDOM_TEST(div, 19, check_binary, B(x / y), B(y == 0 ? nan_of<decltype(x)>() : x / y))
CSG_IA_RANDOM_TEST(min, 23, check_binary, B(ia::min(x, y)), B(x < y ? x : y))
CSG_IA_RANDOM_TEST(max, 29, check_binary, B(ia::max(x, y)), B(x > y ? x : y))
CSG_IA_RANDOM_TEST(pow, 31, check_binary, B(ia::pow(x, y)),
                   B((x < 0 || (x == 0 && y <= 0)) ? nan_of<decltype(x)>() : std::pow(x, y)))
CSG_IA_RANDOM_TEST(atan2, 37, check_binary, B(ia::atan2(x, y)),
                   B((x == 0 && y == 0) ? nan_of<decltype(x)>() : std::atan2(x, y)))
CSG_IA_RANDOM_TEST(mod, 41, check_binary, B(ia::mod(x, y)), B(Ref::mod(x, y)))
CSG_IA_RANDOM_TEST(hull, 43, check_binary, B(ia::hull(x, y)), B(((void)y, x)))

CSG_IA_RANDOM_TEST(neg, 101, check_unary, U(-x), U(-x))
CSG_IA_RANDOM_TEST(recip, 103, check_unary, U(ia::recip(x)), U(x == 0 ? nan_of<decltype(x)>() : 1 / x))
CSG_IA_RANDOM_TEST(sqr, 107, check_unary, U(ia::sqr(x)), U(x * x))
CSG_IA_RANDOM_TEST(sqrt, 109, check_unary, U(ia::sqrt(x)), U(std::sqrt(x)))
CSG_IA_RANDOM_TEST(cbrt, 113, check_unary, U(ia::cbrt(x)), U(std::cbrt(x)))
CSG_IA_RANDOM_TEST(exp, 127, check_unary, U(ia::exp(x)), U(std::exp(x)))
CSG_IA_RANDOM_TEST(log, 131, check_unary, U(ia::log(x)), U(x <= 0 ? nan_of<decltype(x)>() : std::log(x)))
CSG_IA_RANDOM_TEST(sin, 137, check_unary, U(ia::sin(x)), U(std::sin(x)))
CSG_IA_RANDOM_TEST(cos, 139, check_unary, U(ia::cos(x)), U(std::cos(x)))
CSG_IA_RANDOM_TEST(tan, 149, check_unary, U(ia::tan(x)), U(std::tan(x)))
CSG_IA_RANDOM_TEST(abs, 151, check_unary, U(ia::abs(x)), U(std::fabs(x)))
CSG_IA_RANDOM_TEST(sign, 157, check_unary, U(ia::sign(x)), U(Ref::sign(x)))
CSG_IA_RANDOM_TEST(floor, 163, check_unary, U(ia::floor(x)), U(std::floor(x)))
CSG_IA_RANDOM_TEST(ceil, 167, check_unary, U(ia::ceil(x)), U(std::ceil(x)))
CSG_IA_RANDOM_TEST(fract, 173, check_unary, U(ia::fract(x)), U(Ref::fract(x)))
CSG_IA_RANDOM_TEST(asin, 179, check_unary, U(ia::asin(x)), U(std::asin(x)))
CSG_IA_RANDOM_TEST(acos, 181, check_unary, U(ia::acos(x)), U(std::acos(x)))
CSG_IA_RANDOM_TEST(atan, 191, check_unary, U(ia::atan(x)), U(std::atan(x)))
CSG_IA_RANDOM_TEST(sinh, 193, check_unary, U(ia::sinh(x)), U(Ref::sinh(x)))
CSG_IA_RANDOM_TEST(cosh, 197, check_unary, U(ia::cosh(x)), U(std::cosh(x)))
CSG_IA_RANDOM_TEST(tanh, 199, check_unary, U(ia::tanh(x)), U(Ref::tanh(x)))
CSG_IA_RANDOM_TEST(trunc, 211, check_unary, U(ia::trunc(x)), U(std::trunc(x)))
CSG_IA_RANDOM_TEST(log10, 223, check_unary, U(ia::log10(x)), U(x <= 0 ? nan_of<decltype(x)>() : std::log10(x)))

// pown over a spread of exponents, including 500 and negative ones.
template <class T> void check_pown(std::uint64_t seed) {
  const long ns[] = {0, 1, 2, 3, 4, 5, 7, 8, 13, 16, 31, 500, -1, -2, -3, -4, -7, -500};
  for (long n : ns) {
    SCOPED_TRACE(n);
    check_unary<T>(
        seed + static_cast<std::uint64_t>(n + 1000), [n](auto x) { return ia::pown(x, n); },
        [n](auto x) {
          using H = decltype(x);
          if (x == 0 && n < 0) return nan_of<H>();
          return n == 0 ? H(1) : std::pow(x, static_cast<H>(n));
        });
  }
}
TEST(RandomContainment, pown_f64) { check_pown<double>(200); }
TEST(RandomContainment, pown_f32) { check_pown<float>(300); }

// Three-valued comparisons: True/False must hold for every point pair.
template <class T> void check_compare(std::uint64_t seed) {
  Gen<T> g(seed);
  long bad = 0;
  for (int i = 0; i < kIntervals; ++i) {
    const Interval<T> x = g.interval(), y = g.interval();
    const ia::Tri r[6] = {ia::lt(x, y), ia::le(x, y), ia::gt(x, y), ia::ge(x, y), ia::eq(x, y), ia::ne(x, y)};
    for (T a : g.points(x, 2)) {
      for (T b : g.points(y, 2)) {
        if (std::isinf(a) || std::isinf(b)) continue;  // not members
        const bool truth[6] = {a < b, a <= b, a > b, a >= b, a == b, a != b};
        for (int k = 0; k < 6; ++k)
          if ((r[k] == ia::Tri::True && !truth[k]) || (r[k] == ia::Tri::False && truth[k])) ++bad;
      }
    }
  }
  EXPECT_EQ(bad, 0);
}
TEST(RandomContainment, compare_f64) { check_compare<double>(400); }
TEST(RandomContainment, compare_f32) { check_compare<float>(401); }

}  // namespace
