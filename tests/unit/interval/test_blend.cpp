// The monotone blends (csg/interval/blend.hpp): random containment of the
// point values (in higher precision) at points of the operand boxes, the
// parameter at the ends of its domain and outside it (the naive fallback),
// zeros and infinities; and tightness: over finite boxes in the domain the
// enclosure is the range [f(lo, lo), f(hi, hi)] to rounding, where the naive
// formula loses the dependency between a, b and the radical.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "ia_test_support.hpp"

namespace {

using namespace ia_test;
namespace ia = csg::ia;

constexpr int kBoxes = 20000;

template <class H> H ref_r_union(H a, H b, H al) {
  const H d = a - al * b;
  return (a + b - std::sqrt(std::fabs(d * d + (H(1) - al * al) * (b * b)))) / (H(1) + al);
}
template <class H> H ref_smooth_union(H a, H b, H k) {
  if (k == 0) return std::numeric_limits<H>::quiet_NaN();  // (b - a) / 0: outside the reals
  H h = H(0.5) + H(0.5) * (b - a) / k;
  if (h != h) return h;
  h = h < H(0) ? H(0) : (h > H(1) ? H(1) : h);
  return b * (H(1) - h) + a * h - k * h * (H(1) - h);
}

// alpha: 0, 1, [0, 1], points and intervals inside, the enclosure of 0.3,
// and values outside [0, 1] (the fallback).
template <class T> Interval<T> alpha(Gen<T>& g) {
  switch (g.pick(8)) {
    case 0: return Interval<T>::point(T(0));
    case 1: return Interval<T>::point(T(1));
    case 2: return Interval<T>::of(T(0), T(1));
    case 3: return Interval<T>::point(static_cast<T>(g.uni()));
    case 4: {
      const T p = static_cast<T>(g.uni()), q = static_cast<T>(g.uni());
      return Interval<T>::of(std::fmin(p, q), std::fmax(p, q));
    }
    case 5: {
      const T p = static_cast<T>(0.3);
      return Interval<T>::of(ia::next_down(p), ia::next_up(p));
    }
    case 6: return Interval<T>::point(g.pick(2) != 0 ? T(-0.5) : T(2));
    default: return Interval<T>::of(T(-0.75), T(1.5));
  }
}

// k: widths from tiny to huge, an interval, and any value (0, negative,
// infinite: the fallback).
template <class T> Interval<T> width(Gen<T>& g) {
  switch (g.pick(6)) {
    case 0: return Interval<T>::point(T(0.25));
    case 1: return Interval<T>::point(static_cast<T>(std::ldexp(0.5 + g.uni(), g.pick(40) - 30)));
    case 2: return Interval<T>::of(T(0.125), T(0.5));
    case 3: return Interval<T>::point(T(1e30));
    default: return g.interval();
  }
}

template <class T, class F, class P, class R>
void check_blend(std::uint64_t seed, F f, P param, R ref) {
  using H = WiderT<T>;
  Gen<T> g(seed);
  long checked = 0, bad = 0;
  for (int i = 0; i < kBoxes; ++i) {
    const Interval<T> a = g.interval(), b = g.interval(), p = param(g);
    const Interval<T> r = f(a, b, p);
    ASSERT_TRUE(r.is_empty() ? (r.lo == Interval<T>::inf()) : r.lo <= r.hi) << str(r);
    const auto pa = g.points(a, 2), pb = g.points(b, 2), pp = g.points(p, 1);
    for (T x : pa)
      for (T y : pb)
        for (T z : pp) {
          const H v = ref(static_cast<H>(x), static_cast<H>(y), static_cast<H>(z));
          if (!std::isfinite(v)) continue;  // outside the reals (an infinite operand, a pole)
          ++checked;
          // The reference's own rounding (with cancellation), far below T's.
          const int e = std::is_same_v<T, float> ? -46 : -58;
          const H slack = std::ldexp(std::fabs(static_cast<H>(x)) + std::fabs(static_cast<H>(y)) + std::fabs(v), e);
          if (!(static_cast<H>(r.lo) - slack <= v && v <= static_cast<H>(r.hi) + slack) && bad++ < 5)
            ADD_FAILURE() << "a=" << str(a) << " b=" << str(b) << " p=" << str(p) << " at (" << double(x) << ", "
                          << double(y) << ", " << double(z) << ") value " << double(v) << " result " << str(r);
        }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(checked, kBoxes);
}

TEST(Blend, RUnionEnclosesDouble) {
  check_blend<double>(11, [](auto a, auto b, auto p) { return ia::r_union(a, b, p); }, alpha<double>,
                      ref_r_union<long double>);
}
TEST(Blend, RUnionEnclosesFloat) {
  check_blend<float>(12, [](auto a, auto b, auto p) { return ia::r_union(a, b, p); }, alpha<float>,
                     ref_r_union<double>);
}
TEST(Blend, SmoothUnionEnclosesDouble) {
  check_blend<double>(13, [](auto a, auto b, auto p) { return ia::smooth_union(a, b, p); }, width<double>,
                      ref_smooth_union<long double>);
}
TEST(Blend, SmoothUnionEnclosesFloat) {
  check_blend<float>(14, [](auto a, auto b, auto p) { return ia::smooth_union(a, b, p); }, width<float>,
                     ref_smooth_union<double>);
}

TEST(Blend, LimitsAtInfiniteEnds) {
  using I = ia::Intervald;
  const double inf = I::inf();
  // a = [1, inf): the upper end is b's (f -> b as a -> inf); -inf below.
  EXPECT_EQ(ia::r_union(I{1, inf}, I{-2, 3}, I::point(0)).hi, 3.0);
  EXPECT_EQ(ia::r_union(I{-inf, 1}, I{-2, 3}, I::point(0.5)).lo, -inf);
  EXPECT_EQ(ia::r_union(I{2, inf}, I{5, inf}, I::point(1)).hi, inf);
  EXPECT_EQ(ia::smooth_union(I{1, inf}, I{-2, 3}, I::point(0.25)).hi, 3.0);
  EXPECT_TRUE(ia::r_union(I::empty(), I{0, 1}, I::point(0)).is_empty());
  EXPECT_TRUE(ia::smooth_union(I{0, 1}, I{0, 1}, I::empty()).is_empty());
  // Zeros: f(0, 0) = 0, within the square root's outward step.
  const I z = ia::r_union(I{0, 0}, I{-0.0, 0}, I::point(0));
  EXPECT_TRUE(z.contains(0));
  EXPECT_LT(z.hi - z.lo, 1e-150);
}

// The R0 union's naive enclosure over a = [-1, 1], b = [-1, 1] is
// [-2 - sqrt 2, 2]; its range is [f(-1, -1), f(1, 1)] = [-2 - sqrt 2, 2 - sqrt 2].
TEST(Blend, TightWhereMonotone) {
  Gen<double> g(21);
  for (int i = 0; i < kBoxes; ++i) {
    const double a0 = static_cast<double>(g.pick(2001) - 1000) / 100, b0 = static_cast<double>(g.pick(2001) - 1000) / 100;
    const ia::Intervald a{a0, a0 + g.uni()}, b{b0, b0 + g.uni()};
    const double al = g.pick(3) == 0 ? 0.0 : g.uni(), k = 0.01 + g.uni();
    const long double slack = 1e-13L * (std::fabs(a0) + std::fabs(b0) + 2);
    const ia::Intervald r = ia::r_union(a, b, ia::Intervald::point(al));
    const ia::Intervald s = ia::smooth_union(a, b, ia::Intervald::point(k));
    using L = long double;
    EXPECT_GE(r.lo, ref_r_union<L>(a.lo, b.lo, al) - slack);
    EXPECT_LE(r.hi, ref_r_union<L>(a.hi, b.hi, al) + slack);
    EXPECT_GE(s.lo, ref_smooth_union<L>(a.lo, b.lo, k) - slack);
    EXPECT_LE(s.hi, ref_smooth_union<L>(a.hi, b.hi, k) + slack);
    if (HasFailure()) break;
  }
  const ia::Intervald u{-1, 1};
  EXPECT_LT(ia::r_union(u, u, ia::Intervald::point(0)).hi, 0.5858);
  EXPECT_GE(ia::r_union_formula(u, u, ia::Intervald::point(0)).hi, 2.0);
}

// Pasko's blend union B = R0(a, b) - a0 / (1 + (a/a1)^2 + (b/a2)^2).
template <class H> H ref_pasko(H a, H b, H a0, H a1, H a2) {
  const H u = a / a1, v = b / a2;
  return ref_r_union<H>(a, b, H(0)) - a0 / (H(1) + u * u + v * v);
}

// Blend parameters: (a0, a1, a2) inside the monotone domain (up to its edge,
// 8 / (3 sqrt 3) min(|a1|, |a2|)), past it, negative, and as intervals.
template <class T> struct PaskoParams {
  Interval<T> a0, a1, a2;
};
template <class T> PaskoParams<T> pasko_params(Gen<T>& g) {
  const T s1 = static_cast<T>(std::ldexp(0.5 + g.uni(), g.pick(7) - 3)), s2 = static_cast<T>(0.25 + 2 * g.uni());
  const T m = std::fmin(s1, s2);
  const T edge = static_cast<T>(1.5396 * static_cast<double>(m));  // just inside 8 / (3 sqrt 3) = 1.53960071...
  Interval<T> a1 = Interval<T>::point(g.pick(2) != 0 ? s1 : -s1), a2 = Interval<T>::point(s2);
  Interval<T> a0;
  switch (g.pick(7)) {
    case 0: a0 = Interval<T>::point(edge); break;
    case 1: a0 = Interval<T>::point(static_cast<T>(g.uni()) * edge); break;
    case 2: a0 = Interval<T>::of(T(0), edge); break;
    case 3: a0 = Interval<T>::point(static_cast<T>(3 * m)); break;  // past the edge: general
    case 4: a0 = Interval<T>::point(static_cast<T>(-0.5)); break;   // negative: never monotone
    case 5:
      a0 = Interval<T>::point(static_cast<T>(0.5 * static_cast<double>(m)));
      a1 = Interval<T>::of(s1, 2 * s1);  // interval parameters
      break;
    default: a0 = Interval<T>::point(T(0.5)), a1 = Interval<T>::of(T(-1), T(1)); break;  // a1 holds 0
  }
  return {a0, a1, a2};
}

template <class T, class F, class R> void check_pasko(std::uint64_t seed, F f, R ref) {
  using H = WiderT<T>;
  Gen<T> g(seed);
  long checked = 0, bad = 0;
  for (int i = 0; i < kBoxes; ++i) {
    const Interval<T> a = g.interval(), b = g.interval();
    const PaskoParams<T> q = pasko_params(g);
    const Interval<T> r = f(a, b, q.a0, q.a1, q.a2);
    ASSERT_TRUE(r.is_empty() ? (r.lo == Interval<T>::inf()) : r.lo <= r.hi) << str(r);
    for (T x : g.points(a, 2))
      for (T y : g.points(b, 2))
        for (T p1 : g.points(q.a1, 1)) {
          const H v = ref(static_cast<H>(x), static_cast<H>(y), static_cast<H>(q.a0.lo), static_cast<H>(p1),
                          static_cast<H>(q.a2.lo));
          if (!std::isfinite(v)) continue;
          ++checked;
          const int e = std::is_same_v<T, float> ? -46 : -58;
          const H slack = std::ldexp(std::fabs(static_cast<H>(x)) + std::fabs(static_cast<H>(y)) + std::fabs(v) + 1, e);
          if (!(static_cast<H>(r.lo) - slack <= v && v <= static_cast<H>(r.hi) + slack) && bad++ < 5)
            ADD_FAILURE() << "a=" << str(a) << " b=" << str(b) << " a0=" << str(q.a0) << " a1=" << str(q.a1)
                          << " a2=" << str(q.a2) << " at (" << double(x) << ", " << double(y) << ") value "
                          << double(v) << " result " << str(r);
        }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(checked, kBoxes);
}

TEST(Blend, PaskoUnionEnclosesDouble) {
  check_pasko<double>(31, [](auto... v) { return ia::pasko_union(v...); }, ref_pasko<long double>);
}
TEST(Blend, PaskoUnionEnclosesFloat) {
  check_pasko<float>(32, [](auto... v) { return ia::pasko_union(v...); }, ref_pasko<double>);
}
TEST(Blend, PaskoIntersectionEnclosesDouble) {
  check_pasko<double>(33, [](auto... v) { return ia::pasko_intersection(v...); },
                      [](long double a, long double b, long double a0, long double a1, long double a2) {
                        return -ref_pasko<long double>(-a, -b, -a0, a1, a2);
                      });
}

// Where it is monotone the enclosure is [B(lo, lo), B(hi, hi)] to rounding,
// at or inside the naive one (R0's tight op minus the displacement's naive
// enclosure: how blend_union lowers without the op); the mean width ratio is
// printed (docs/interval.md quotes it).
TEST(Blend, PaskoTightWhereMonotone) {
  Gen<double> g(41);
  double sum_ratio = 0;
  int n = 0;
  for (int i = 0; i < kBoxes; ++i) {
    const double a0v = static_cast<double>(g.pick(601) - 300) / 100, b0v = static_cast<double>(g.pick(601) - 300) / 100;
    const ia::Intervald a{a0v, a0v + 0.5 * g.uni()}, b{b0v, b0v + 0.5 * g.uni()};
    const double a1 = 0.5 + g.uni(), a2 = 0.5 + g.uni(), a0 = 1.5 * std::fmin(a1, a2) * g.uni();
    using I = ia::Intervald;
    const I r = ia::pasko_union(a, b, I::point(a0), I::point(a1), I::point(a2));
    const I naive = ia::r_union(a, b, I::point(0)) - I::point(a0) / (I::point(1) + ia::sqr(a / I::point(a1)) +
                                                                      ia::sqr(b / I::point(a2)));
    using L = long double;
    const L slack = 1e-13L * (std::fabs(a0v) + std::fabs(b0v) + 2);
    EXPECT_GE(r.lo, ref_pasko<L>(a.lo, b.lo, a0, a1, a2) - slack);
    EXPECT_LE(r.hi, ref_pasko<L>(a.hi, b.hi, a0, a1, a2) + slack);
    EXPECT_GE(r.lo, naive.lo - slack);
    EXPECT_LE(r.hi, naive.hi + slack);
    if (HasFailure()) break;
    if (naive.hi - naive.lo > 0) {
      sum_ratio += (r.hi - r.lo) / (naive.hi - naive.lo);
      ++n;
    }
  }
  std::printf("pasko_union: mean width / naive width %.3f over %d boxes\n", sum_ratio / n, n);
  // a = b = [-0.6, 0.6], a0 = 1.5, a1 = a2 = 1: the range is [B(-0.6, -0.6),
  // B(0.6, 0.6)] = [-2.920621, -0.520621] (width 2.4); the naive enclosure
  // subtracts the displacement's [0.872, 1.5] from R0's: [-3.548528, -0.520621].
  using I = ia::Intervald;
  const I u{-0.6, 0.6};
  const I r = ia::pasko_union(u, u, I::point(1.5), I::point(1), I::point(1));
  EXPECT_NEAR(r.lo, -2.9206207, 1e-6);
  EXPECT_NEAR(r.hi, -0.5206207, 1e-6);
}

}  // namespace
