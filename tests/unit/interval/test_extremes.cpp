// Hand-picked extremes: overflow, inf - inf, 0 * inf, huge and subnormal
// bounds, zero width, empty, huge trig arguments, partial domains.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ia_test_support.hpp"

namespace {

namespace ia = csg::ia;
using ia::Intervald;
using ia::Intervalf;
using ia::Tri;
using ia_test::str;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kDen = std::numeric_limits<double>::denorm_min();

template <class T> bool valid(ia::Interval<T> r) {
  return !(r.lo != r.lo) && !(r.hi != r.hi) && (r.is_empty() ? (r.lo == ia::Interval<T>::inf()) : r.lo <= r.hi);
}

TEST(Extremes, Pown500FloatOverflowIsValid) {
  const Intervalf r = ia::pown(Intervalf::of(-1.2f, 1.2f), 500);
  EXPECT_EQ(r.lo, 0.0f);
  EXPECT_EQ(r.hi, kInfF);
  // Odd power over the same range: both halves overflow.
  const Intervalf o = ia::pown(Intervalf::of(-1.2f, 1.2f), 501);
  EXPECT_EQ(o.lo, -kInfF);
  EXPECT_EQ(o.hi, kInfF);
  // Below overflow: tight-ish (relative error about n ulps, not dependency blow-up).
  const Intervalf t = ia::pown(Intervalf::of(-1.1f, 1.05f), 500);
  EXPECT_EQ(t.lo, 0.0f);
  const double want = std::pow(static_cast<double>(1.1f), 500.0);
  EXPECT_GE(static_cast<double>(t.hi), want);
  EXPECT_LE(static_cast<double>(t.hi), want * (1 + 1e-6));
}

TEST(Extremes, Pown500DoubleIsTight) {
  const Intervald r = ia::pown(Intervald::of(-1.2, 1.2), 500);
  const long double want = std::pow(1.2L, 500.0L);
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_GE(static_cast<long double>(r.hi), want);
  EXPECT_LE(static_cast<long double>(r.hi), want * (1 + 1e-13L));  // ~500 ulps at most
  const Intervald n = ia::pown(Intervald::of(2.0, 3.0), -2);
  EXPECT_TRUE(n.contains(0.25) && n.contains(1.0 / 9.0));
  EXPECT_TRUE(ia::pown(Intervald::of(-2.0, 3.0), -2).contains(1.0 / 9.0));
  EXPECT_EQ(ia::pown(Intervald::of(-2.0, 3.0), -2).hi, kInf);
  EXPECT_TRUE(ia::pown(Intervald::point(0.0), -3).is_empty());
  EXPECT_EQ(ia::pown(Intervald::entire(), 0), Intervald::point(1.0));
  EXPECT_EQ(ia::pown(Intervald::of(kMax, kInf), 2), Intervald::of(kMax, kInf));
  EXPECT_TRUE(valid(ia::pown(Intervald::of(-kDen, kDen), 7)));
  EXPECT_TRUE(ia::pown(Intervald::of(-kDen, kDen), 7).contains(0.0));
  EXPECT_TRUE(valid(ia::pown(Intervald::point(1.5), std::numeric_limits<long>::min())));
}

TEST(Extremes, InfMinusInfAndZeroTimesInf) {
  const Intervald a = Intervald::of(-kInf, 0.0), b = Intervald::of(0.0, kInf);
  EXPECT_EQ(a - a, Intervald::entire());
  EXPECT_EQ(a + b, Intervald::entire());
  EXPECT_EQ(Intervald::point(0.0) * Intervald::entire(), Intervald::point(0.0));
  EXPECT_EQ(Intervald::of(0.0, 1.0) * Intervald::of(0.0, kInf), Intervald::of(0.0, kInf));
  EXPECT_EQ(b / b, Intervald::of(0.0, kInf));
  EXPECT_EQ(Intervald::entire() / Intervald::entire(), Intervald::entire());
  // Overflowing points are "beyond max", never NaN.
  const Intervald big = Intervald::point(kInf);
  EXPECT_EQ(big, Intervald::of(kMax, kInf));
  EXPECT_TRUE(valid(big - big));
  EXPECT_TRUE((big - big).contains(0.0));
  EXPECT_TRUE(Intervald::point(std::nan("")).is_empty());
}

TEST(Extremes, OverflowAndSubnormalBounds) {
  const Intervald m = Intervald::point(kMax);
  EXPECT_EQ((m + m).lo, kMax);
  EXPECT_EQ((m + m).hi, kInf);
  EXPECT_EQ((m * m).hi, kInf);
  const Intervald d = Intervald::point(kDen);
  const Intervald dd = d * d;  // underflows: true value 2^-2148 > 0
  EXPECT_EQ(dd.lo, 0.0);
  EXPECT_EQ(dd.hi, kDen);
  const Intervald q = d / Intervald::point(3.0);
  EXPECT_EQ(q.lo, 0.0);
  EXPECT_GT(q.hi, 0.0);
  const Intervald nd = Intervald::point(-kDen) * d;
  EXPECT_LT(nd.lo, 0.0);
  EXPECT_EQ(nd.hi, 0.0);
  EXPECT_EQ(ia::sqrt(Intervald::of(0.0, kDen)).lo, 0.0);
  EXPECT_TRUE(ia::sqrt(Intervald::of(0.0, kDen)).contains(std::sqrt(kDen)));
}

TEST(Extremes, ZeroWidthAndOuterRounding) {
  const Intervald one = Intervald::point(1.0), three = Intervald::point(3.0);
  const Intervald r = one / three;
  EXPECT_LT(r.lo, r.hi);
  EXPECT_LE(ia::ulp_distance(r.lo, r.hi), 2);  // at most one step beyond the tightest per bound
  EXPECT_TRUE(r.contains(1.0 / 3.0));
  EXPECT_EQ(one - one, Intervald::point(0.0));  // a zero sum is exact
  const Intervalf f = Intervalf::point(0.1f) * Intervalf::point(10.0f);
  EXPECT_TRUE(f.contains(1.0f) || f.contains(ia::next_up(1.0f)));
  EXPECT_EQ(Intervald::of(2.0, 2.0).width(), 0.0);
}

TEST(Extremes, EmptyPropagates) {
  const Intervald e = Intervald::empty(), x = Intervald::of(1.0, 2.0);
  EXPECT_TRUE((e + x).is_empty());
  EXPECT_TRUE((x * e).is_empty());
  EXPECT_TRUE((e / x).is_empty());
  EXPECT_TRUE(ia::sqrt(e).is_empty());
  EXPECT_TRUE(ia::exp(e).is_empty());
  EXPECT_TRUE(ia::sin(e).is_empty());
  EXPECT_TRUE(ia::pown(e, 0).is_empty());
  EXPECT_TRUE(ia::pow(x, e).is_empty());
  EXPECT_TRUE(ia::atan2(e, x).is_empty());
  EXPECT_TRUE(ia::mod(x, e).is_empty());
  EXPECT_TRUE(ia::min(e, x).is_empty());
  EXPECT_EQ(ia::hull(e, x), x);
  EXPECT_TRUE(ia::intersect(x, Intervald::of(3.0, 4.0)).is_empty());
  EXPECT_EQ(ia::lt(e, x), Tri::Unknown);
  EXPECT_EQ(e.width(), 0.0);
  EXPECT_TRUE(valid(e));
}

// r holds the long double reference (the double library's value would share
// the errors of the code under test).
template <class T> bool holds(ia::Interval<T> r, long double ref) {
  return !r.is_empty() && static_cast<long double>(r.lo) <= ref && ref <= static_cast<long double>(r.hi);
}

TEST(Extremes, TrigHugeArguments) {
  for (double v : {1e300, -1e300, 1e22, 0x1p1023, 1e17, 1e6, 0x1p60, 355.0, 103993.0}) {
    const Intervald x = Intervald::point(v);
    const Intervald s = ia::sin(x), c = ia::cos(x), t = ia::tan(x);
    const long double w = v;
    EXPECT_TRUE(holds(s, std::sin(w))) << v << " " << str(s);
    EXPECT_TRUE(holds(c, std::cos(w))) << v << " " << str(c);
    EXPECT_TRUE(holds(t, std::tan(w))) << v << " " << str(t);
    EXPECT_TRUE(subset(s, Intervald::of(-1.0, 1.0)));
  }
  for (float v : {1e30f, -1e30f, 1e10f, 0x1p100f, 355.0f, 103993.0f}) {
    const Intervalf x = Intervalf::point(v);
    const long double w = v;
    EXPECT_TRUE(holds(ia::sin(x), std::sin(w))) << v << " " << str(ia::sin(x));
    EXPECT_TRUE(holds(ia::cos(x), std::cos(w))) << v << " " << str(ia::cos(x));
    EXPECT_TRUE(holds(ia::tan(x), std::tan(w))) << v << " " << str(ia::tan(x));
  }
  EXPECT_EQ(ia::sin(Intervald::point(1e300)), Intervald::of(-1.0, 1.0));
  EXPECT_EQ(ia::cos(Intervalf::point(1e30f)), Intervalf::of(-1.0f, 1.0f));
  // Wider than 2 pi: full range; a pole inside: entire.
  EXPECT_EQ(ia::sin(Intervald::of(0.0, 6.3)), Intervald::of(-1.0, 1.0));
  EXPECT_EQ(ia::tan(Intervald::of(1.5, 1.6)), Intervald::entire());
  const Intervald t = ia::tan(Intervald::of(-1.5, 1.5));
  EXPECT_TRUE(t.contains(std::tan(1.5)) && t.contains(std::tan(-1.5)));
  // Moderate arguments stay tight: sin on [1, 2] has its max 1 at pi/2.
  const Intervald s = ia::sin(Intervald::of(1.0, 2.0));
  EXPECT_EQ(s.hi, 1.0);
  EXPECT_LE(ia::ulp_distance(s.lo, std::sin(1.0)), 8);  // sin 1 < sin 2
  const Intervald s2 = ia::sin(Intervald::of(1e6, 1e6 + 1.0));
  EXPECT_TRUE(holds(s2, std::sin(1e6L)) && holds(s2, std::sin(1e6L + 1.0L)));
  EXPECT_LT(s2.hi - s2.lo, 2.0);
  EXPECT_EQ(ia::cos(Intervald::point(0.0)), Intervald::point(1.0));
}

TEST(Extremes, PartialDomains) {
  EXPECT_EQ(ia::sqrt(Intervald::of(-5.0, 25.0)).lo, 0.0);
  EXPECT_TRUE(ia::sqrt(Intervald::of(-5.0, 25.0)).contains(5.0));
  EXPECT_TRUE(ia::sqrt(Intervald::of(-5.0, -1.0)).is_empty());
  const Intervald l = ia::log(Intervald::of(-1.0, 1.0));
  EXPECT_EQ(l.lo, -kInf);
  EXPECT_EQ(l.hi, 0.0);
  EXPECT_TRUE(ia::log(Intervald::of(-1.0, 0.0)).is_empty());
  EXPECT_EQ(Intervald::of(1.0, 2.0) / Intervald::of(-1.0, 1.0), Intervald::entire());
  EXPECT_TRUE((Intervald::of(1.0, 2.0) / Intervald::point(0.0)).is_empty());
  const Intervald h = Intervald::of(1.0, 2.0) / Intervald::of(0.0, 4.0);
  EXPECT_EQ(h.hi, kInf);
  EXPECT_LE(h.lo, 0.25);
  EXPECT_GT(h.lo, 0.24);
  EXPECT_EQ(ia::pow(Intervald::of(-2.0, 4.0), Intervald::point(0.5)).lo, 0.0);
  EXPECT_TRUE(ia::pow(Intervald::of(-2.0, 4.0), Intervald::point(0.5)).contains(2.0));
  EXPECT_TRUE(ia::pow(Intervald::point(0.0), Intervald::of(-2.0, 0.0)).is_empty());
  EXPECT_EQ(ia::pow(Intervald::point(0.0), Intervald::of(-2.0, 1.0)), Intervald::point(0.0));
  EXPECT_TRUE(ia::pow(Intervald::of(-3.0, -1.0), Intervald::point(2.0)).is_empty());
  EXPECT_TRUE(ia::atan2(Intervald::point(0.0), Intervald::point(0.0)).is_empty());
  EXPECT_TRUE(ia::mod(Intervald::of(1.0, 2.0), Intervald::point(0.0)).is_empty());
}

TEST(Extremes, PiecewiseFunctions) {
  EXPECT_EQ(ia::fract(Intervald::of(0.5, 1.5)), Intervald::of(0.0, 1.0));
  EXPECT_EQ(ia::fract(Intervald::of(2.25, 2.5)), Intervald::of(0.25, 0.5));  // exact for x >= 0
  const Intervald fn = ia::fract(Intervald::point(-1e-30));
  EXPECT_EQ(fn.hi, 1.0);  // 1 - 1e-30 rounds to 1; clamped, still an enclosure
  EXPECT_LT(fn.lo, 1.0);
  const Intervald m = ia::mod(Intervald::of(5.25, 5.5), Intervald::point(2.0));
  EXPECT_TRUE(m.contains(1.25) && m.contains(1.5) && m.hi < 1.6);
  EXPECT_EQ(ia::mod(Intervald::of(1.0, 3.0), Intervald::point(2.0)), Intervald::of(0.0, 2.0));
  const Intervald mn = ia::mod(Intervald::of(-0.5, -0.25), Intervald::point(-2.0));
  EXPECT_TRUE(mn.contains(-0.5) && mn.contains(-0.25) && mn.hi <= 0.0);
  EXPECT_EQ(ia::sign(Intervald::of(-3.0, 0.0)), Intervald::of(-1.0, 0.0));
  EXPECT_EQ(ia::sign(Intervald::of(-3.0, 2.0)), Intervald::of(-1.0, 1.0));
  EXPECT_EQ(ia::abs(Intervald::of(-3.0, 2.0)), Intervald::of(0.0, 3.0));
  EXPECT_EQ(ia::min(Intervald::of(0.0, 4.0), Intervald::of(1.0, 2.0)), Intervald::of(0.0, 2.0));
  EXPECT_EQ(ia::max(Intervald::of(0.0, 4.0), Intervald::of(1.0, 2.0)), Intervald::of(1.0, 4.0));
  EXPECT_EQ(ia::clamp(Intervald::of(-5.0, 5.0), 0.0, 1.0), Intervald::of(0.0, 1.0));
  EXPECT_EQ(ia::floor(Intervald::of(-0.5, 1.5)), Intervald::of(-1.0, 1.0));
  const Intervald c = ia::cbrt(Intervald::of(-8.0, 27.0));
  EXPECT_TRUE(c.contains(-2.0) && c.contains(3.0) && c.lo > -2.001 && c.hi < 3.001);
}

TEST(Extremes, ThreeValuedLogic) {
  const Intervald a = Intervald::of(0.0, 1.0), b = Intervald::of(2.0, 3.0), c = Intervald::of(0.5, 2.5);
  EXPECT_EQ(ia::lt(a, b), Tri::True);
  EXPECT_EQ(ia::gt(a, b), Tri::False);
  EXPECT_EQ(ia::lt(a, c), Tri::Unknown);
  EXPECT_EQ(ia::le(Intervald::of(0.0, 2.0), Intervald::of(2.0, 3.0)), Tri::True);
  EXPECT_EQ(ia::lt(Intervald::of(0.0, 2.0), Intervald::of(2.0, 3.0)), Tri::Unknown);
  EXPECT_EQ(ia::eq(Intervald::point(2.0), Intervald::point(2.0)), Tri::True);
  EXPECT_EQ(ia::eq(a, b), Tri::False);
  EXPECT_EQ(ia::ne(a, c), Tri::Unknown);
  EXPECT_EQ(ia::tri_and(Tri::True, Tri::Unknown), Tri::Unknown);
  EXPECT_EQ(ia::tri_and(Tri::False, Tri::Unknown), Tri::False);
  EXPECT_EQ(ia::tri_or(Tri::True, Tri::Unknown), Tri::True);
  EXPECT_EQ(ia::tri_or(Tri::False, Tri::False), Tri::False);
  EXPECT_EQ(ia::tri_not(Tri::Unknown), Tri::Unknown);
  EXPECT_EQ(ia::select(Tri::True, a, b), a);
  EXPECT_EQ(ia::select(Tri::False, a, b), b);
  EXPECT_EQ(ia::select(Tri::Unknown, a, b), Intervald::of(0.0, 3.0));
}

TEST(Extremes, PointHelpers) {
  EXPECT_EQ(ia::next_up(1.0), std::nextafter(1.0, 2.0));
  EXPECT_EQ(ia::next_down(1.0), std::nextafter(1.0, 0.0));
  EXPECT_EQ(ia::next_up(0.0), kDen);
  EXPECT_EQ(ia::next_up(-0.0), kDen);
  EXPECT_EQ(ia::next_down(0.0), -kDen);
  EXPECT_EQ(ia::next_up(kMax), kInf);
  EXPECT_EQ(ia::next_down(kInf), kMax);
  EXPECT_EQ(ia::next_up(-kInf), -kMax);
  EXPECT_EQ(ia::next_up(kInf), kInf);
  EXPECT_EQ(ia::next_down(-kInf), -kInf);
  EXPECT_EQ(ia::next_up(std::nan("")), kInf);
  EXPECT_EQ(ia::next_down(std::nan("")), -kInf);
  EXPECT_EQ(ia::next_up(-kDen), 0.0);
  EXPECT_EQ(ia::next_up(std::numeric_limits<float>::max()), kInfF);
  EXPECT_EQ(ia::step(1.0f, 3), std::nextafter(std::nextafter(std::nextafter(1.0f, 2.0f), 2.0f), 2.0f));
  EXPECT_EQ(ia::float_down(0.1), std::nextafter(0.1f, 0.0f));  // 0.1f > 0.1
  EXPECT_EQ(ia::float_up(0.1), 0.1f);
  EXPECT_EQ(ia::float_up(1e300), kInfF);
  EXPECT_EQ(ia::float_down(1e300), std::numeric_limits<float>::max());
  EXPECT_EQ(ia::float_down(-1e-300), -std::numeric_limits<float>::denorm_min());
  EXPECT_EQ(Intervald::of(-kInf, kInf).mid(), 0.0);
  EXPECT_EQ(Intervald::of(kMax, kInf).mid(), kMax);
  EXPECT_EQ(Intervald::of(kMax, kMax).mid(), kMax);
  EXPECT_EQ(Intervald::of(1.0, 3.0).mid(), 2.0);
}

}  // namespace
