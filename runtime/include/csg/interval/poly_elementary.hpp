// exp, log, sin, cos of float intervals by range reduction and polynomials
// in double, written once over a lane type V: one double (poly_ops.hpp) for
// Intervalf, 8 double lanes (simd_lanes_double.hpp) for Interval8f, so the
// two agree bit for bit by construction. Each point value has a proven
// relative error below 8 u (u = 2^-53; the proof is in docs/interval.md,
// "exp, log, sin, cos of float intervals") and is widened by kPolyRel =
// 16 u before the caller rounds it outward to float. The arguments are the
// (double) bounds of float intervals: the error proofs use that they are
// float values.
#pragma once

#include <cstddef>
#include <limits>

#include "csg/interval/poly_ops.hpp"

namespace csg::ia::pm {

constexpr double kPolyRel = 0x1p-49;  // 16 u: the widening of every point value
constexpr double kSinCosMax = 0x1p20;  // |x| beyond it: the libm path (Cody-Waite's k*P1, k*P2 exact below)
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class V> struct Pair {
  V lo, hi;
};

template <class V> inline V neg_of(V x) noexcept { return sub(like(x, 0.0), x); }
// Round to nearest (even) integer for |t| < 2^51, by add and subtract alone.
template <class V> inline V round_int(V t) noexcept { return sub(add(t, like(t, 0x1.8p52)), like(t, 0x1.8p52)); }
// k mod 4 in {0, 1, 2, 3} for an integer-valued |k| < 2^53 (every step exact).
template <class V> inline V mod4(V k) noexcept {
  return sub(k, mul(like(k, 4.0), floor(mul(k, like(k, 0.25)))));
}
// A value with relative error below kPolyRel, moved outward past its error.
template <class V> inline V widen_up(V r) noexcept { return next_up(add(r, mul(abs(r), like(r, kPolyRel)))); }
template <class V> inline V widen_down(V r) noexcept { return next_down(sub(r, mul(abs(r), like(r, kPolyRel)))); }
template <class V, std::size_t N> inline V horner(V x, const double (&c)[N]) noexcept {
  V p = like(x, c[N - 1]);
  for (std::size_t i = N - 1; i-- > 0;) p = add(mul(p, x), like(x, c[i]));
  return p;
}

// Taylor coefficients rounded to nearest: exp's 1/i! (i = 0..13, even and odd
// parts); sin's (-1)^j/(2j+1)!
// and cos's (-1)^j/(2j)! (j = 1..8); log's 2/(2j+1) (j = 1..9), atanh's series.
constexpr double kExpE[7] = {0x1p+0, 0x1p-1, 0x1.5555555555555p-5, 0x1.6c16c16c16c17p-10, 0x1.a01a01a01a01ap-16,
                             0x1.27e4fb7789f5cp-22, 0x1.1eed8eff8d898p-29};  // 1/(2i)!
constexpr double kExpO[7] = {0x1p+0, 0x1.5555555555555p-3, 0x1.1111111111111p-7, 0x1.a01a01a01a01ap-13,
                             0x1.71de3a556c734p-19, 0x1.ae64567f544e4p-26, 0x1.6124613a86d09p-33};  // 1/(2i+1)!
constexpr double kSinC[8] = {-0x1.5555555555555p-3, 0x1.1111111111111p-7, -0x1.a01a01a01a01ap-13,
                             0x1.71de3a556c734p-19, -0x1.ae64567f544e4p-26, 0x1.6124613a86d09p-33,
                             -0x1.ae7f3e733b81fp-41, 0x1.952c77030ad4ap-49};
constexpr double kCosC[8] = {-0x1p-1, 0x1.5555555555555p-5, -0x1.6c16c16c16c17p-10, 0x1.a01a01a01a01ap-16,
                             -0x1.27e4fb7789f5cp-22, 0x1.1eed8eff8d898p-29, -0x1.93974a8c07c9dp-37,
                             0x1.ae7f3e733b81fp-45};
constexpr double kLogC[9] = {0x1.5555555555555p-1, 0x1.999999999999ap-2, 0x1.2492492492492p-2,
                             0x1.c71c71c71c71cp-3, 0x1.745d1745d1746p-3, 0x1.3b13b13b13b14p-3,
                             0x1.1111111111111p-3, 0x1.e1e1e1e1e1e1ep-4, 0x1.af286bca1af28p-4};
// ln 2 = kLn2Hi + kLn2Lo + 1.2e-26, kLn2Hi with 32 significant bits (k * kLn2Hi exact for |k| < 2^21).
constexpr double kLn2Hi = 0x1.62e42feep-1, kLn2Lo = 0x1.a39ef35793c76p-33, kLog2e = 0x1.71547652b82fep+0;
// pi/2 = kP1 + kP2 + kP3 + 1.0e-37; kP1, kP2 with 31 and 32 significant bits (k * kP1, k * kP2 exact for |k| < 2^21).
constexpr double kP1 = 0x1.921fb544p+0, kP2 = 0x1.0b4611a6p-34, kP3 = 0x1.3198a2e037073p-69;
constexpr double k2OverPi = 0x1.45f306dc9c883p-1, kSqrt2 = 0x1.6a09e667f3bcdp+0;

// e^x for a float x in [-110, 100]: x = k ln2 + r, |r| <= 0.3466, e^r by its
// Taylor polynomial of degree 13 as E(r^2) + r O(r^2) (two short Horner
// chains side by side, not one long one), times 2^k (exact: the result stays normal).
template <class V> inline V exp_point(V x) noexcept {
  const V k = round_int(mul(x, like(x, kLog2e)));
  const V r = sub(sub(x, mul(k, like(x, kLn2Hi))), mul(k, like(x, kLn2Lo)));
  const V z = mul(r, r);
  return mul(add(horner(z, kExpE), mul(r, horner(z, kExpO))), pow2i(k));
}

// ln x for a positive normal x: x = 2^e m, m in [sqrt(1/2), sqrt 2],
// ln m = 2 atanh(s) with s = (m - 1)/(m + 1), |s| <= 0.1716, to s^19.
template <class V> inline V log_point(V x) noexcept {
  V e, m;
  split_exponent(x, e, m);
  const auto big = gt(m, like(x, kSqrt2));
  m = blend(big, mul(m, like(x, 0.5)), m);
  e = blend(big, add(e, like(x, 1.0)), e);
  const V s = div(sub(m, like(x, 1.0)), add(m, like(x, 1.0)));
  const V z = mul(s, s);
  const V lm = add(add(s, s), mul(mul(s, z), horner(z, kLogC)));
  return add(mul(e, like(x, kLn2Hi)), add(lm, mul(e, like(x, kLn2Lo))));
}

// sin(x + phase pi/2), phase 0 or 1, for a float |x| <= kSinCosMax:
// x = k pi/2 + r (Cody-Waite, three parts), |r| <= 0.7854, Taylor to r^17 / r^16.
template <class V> inline V sincos_point(V x, double phase) noexcept {
  const V k = round_int(mul(x, like(x, k2OverPi)));
  const V r = sub(sub(sub(x, mul(k, like(x, kP1))), mul(k, like(x, kP2))), mul(k, like(x, kP3)));
  const V z = mul(r, r);
  const V s = add(r, mul(r, mul(z, horner(z, kSinC))));
  const V c = add(like(x, 1.0), mul(z, horner(z, kCosC)));
  const V q = mod4(add(k, like(x, phase)));
  const V v = blend(eq(q, like(x, 1.0)) | eq(q, like(x, 3.0)), c, s);
  return blend(ge(q, like(x, 2.0)), neg_of(v), v);
}

// Quarter-period indices t = x 2/pi enclosed outward: every critical point
// k pi/2 in [a, b] has an integer k in [k0, k1]; `wide` (returned) marks four
// or more, and huge arguments, whose t has lost integer resolution, get there.
template <class V> inline auto quarters(V a, V b, V& k0, V& k1) noexcept {
  constexpr double c = 0.63661977236758134308;  // 2/pi rounded to nearest
  const V clo = like(a, csg::ia::next_down(c)), chi = like(a, csg::ia::next_up(c));
  const V zero = like(a, 0.0);
  const V tlo = next_down(mul(a, blend(ge(a, zero), clo, chi)));
  const V thi = next_up(mul(b, blend(ge(b, zero), chi, clo)));
  k0 = ceil(tlo);
  k1 = floor(thi);
  return ~lt(sub(k1, k0), like(a, 4.0));
}

// The interval functions on the double bounds of a non-empty float interval.
template <class V> inline Pair<V> exp_iv(V lo, V hi) noexcept {
  const V a = like(lo, -110.0), b = like(lo, 100.0), zero = like(lo, 0.0), one = like(lo, 1.0);
  V rlo = widen_down(exp_point(min(max(lo, a), b)));  // e^100 < e^lo: still a lower bound
  V rhi = widen_up(exp_point(min(max(hi, a), b)));    // e^-110 > e^hi: still an upper bound
  rlo = max(blend(lt(lo, a), zero, rlo), zero);
  rhi = blend(gt(hi, b), like(lo, kInf), rhi);
  rlo = blend(ge(lo, zero), max(rlo, one), rlo);  // e^x >= 1 on x >= 0, <= 1 on x <= 0
  rhi = blend(le(hi, zero), min(rhi, one), rhi);
  return {rlo, rhi};
}

// `empty` marks hi <= 0 (no point of the domain).
template <class V, class M> inline Pair<V> log_iv(V lo, V hi, M& empty) noexcept {
  const V tiny = like(lo, std::numeric_limits<double>::min()), big = like(lo, std::numeric_limits<double>::max());
  const V zero = like(lo, 0.0), one = like(lo, 1.0);
  empty = le(hi, zero);
  V rlo = widen_down(log_point(min(max(lo, tiny), big)));
  V rhi = widen_up(log_point(min(max(hi, tiny), big)));  // ln of a larger x: still an upper bound
  rlo = blend(lt(lo, tiny), like(lo, -kInf), rlo);
  rhi = blend(eq(hi, like(lo, kInf)), like(lo, kInf), rhi);
  rlo = blend(ge(lo, one), max(rlo, zero), rlo);  // ln x >= 0 on x >= 1, <= 0 on x <= 1
  rhi = blend(le(hi, one), min(rhi, zero), rhi);
  return {rlo, rhi};
}

// sin (phase 0) or cos (phase 1). Lanes with an end beyond kSinCosMax (and
// not the full range) are handed to `libm(lo, hi, mask, rlo, rhi)`, which
// overwrites them with elementary.hpp's libm-based result.
template <class V, class F> inline Pair<V> sincos_iv(V lo, V hi, int phase, F libm) noexcept {
  const V zero = like(lo, 0.0), one = like(lo, 1.0), mone = like(lo, -1.0), inf = like(lo, kInf);
  V k0, k1;
  const auto full = ~(lt(abs(lo), inf) & lt(abs(hi), inf) & lt(sub(hi, lo), like(lo, 6.25))) | quarters(lo, hi, k0, k1);
  const V fa = sincos_point(lo, phase), fb = sincos_point(hi, phase);
  V alo = blend(eq(lo, zero), fa, widen_down(fa)), ahi = blend(eq(lo, zero), fa, widen_up(fa));  // sin(+-0) = +-0,
  V blo = blend(eq(hi, zero), fb, widen_down(fb)), bhi = blend(eq(hi, zero), fb, widen_up(fb));  // cos(0) = 1: exact
  if (phase == 0) {  // 0 <= sin x <= x on [0, 3] (3 < pi), x <= sin x <= 0 on [-3, 0]: tight for tiny x
    const V three = like(lo, 3.0), mthree = like(lo, -3.0);
    const auto ap = ge(lo, zero) & le(lo, three), an = le(lo, zero) & ge(lo, mthree);
    const auto bp = ge(hi, zero) & le(hi, three), bn = le(hi, zero) & ge(hi, mthree);
    alo = blend(ap, max(alo, zero), blend(an, max(alo, lo), alo));
    ahi = blend(ap, min(ahi, lo), blend(an, min(ahi, zero), ahi));
    blo = blend(bp, max(blo, zero), blend(bn, max(blo, hi), blo));
    bhi = blend(bp, min(bhi, hi), blend(bn, min(bhi, zero), bhi));
  }
  V rlo = min(alo, blo), rhi = max(ahi, bhi);
  for (int j = 0; j < 4; ++j) {  // the critical points k0 .. k0 + 3 that are <= k1
    const V k = add(k0, like(lo, static_cast<double>(j)));
    const auto in = le(k, k1);
    const V m = mod4(add(k, like(lo, phase)));  // sin peaks at m = 1, troughs at 3
    rhi = blend(in & eq(m, one), one, rhi);
    rlo = blend(in & eq(m, like(lo, 3.0)), mone, rlo);
  }
  rlo = blend(full, mone, min(max(rlo, mone), one));
  rhi = blend(full, one, min(max(rhi, mone), one));
  const V cap = like(lo, kSinCosMax);
  const auto huge = ~full & (gt(abs(lo), cap) | gt(abs(hi), cap));
  if (any(huge)) libm(lo, hi, huge, rlo, rhi);
  return {rlo, rhi};
}

}  // namespace csg::ia::pm
