// Elementary functions: pown, pow, exp, log, sin, cos, tan, atan2, cbrt,
// asin, acos, atan, sinh, cosh, tanh, log10.
// Every bound is computed in double and, for float intervals, converted
// outward (float_down/float_up): the float result is then the tightest float
// enclosure of a rigorous double one, and SIMD lanes can reuse it bit-exactly.
// Double intervals call libm (widened); float exp, log, sin, cos use
// poly_elementary.hpp, which Interval8f instantiates on 8 lanes.
#pragma once

#include <cmath>

#include "csg/interval/core.hpp"
#include "csg/interval/poly_elementary.hpp"
#include "csg/interval/pown.hpp"

// libm is not correctly rounded; each libm result is widened by this many
// double ulps. glibc documents <= 1-2 ulps for these functions on x86_64
// (cbrt up to 4); the margin also covers ulps measured across a binade edge.
#ifndef CSG_IA_LIBM_ULPS
#define CSG_IA_LIBM_ULPS 4
#endif
#ifndef CSG_IA_CBRT_ULPS
#define CSG_IA_CBRT_ULPS 8
#endif

namespace csg::ia {
namespace detail {

constexpr int kLibmUlps = CSG_IA_LIBM_ULPS;
constexpr double kInfD = std::numeric_limits<double>::infinity();

inline double clampd(double v, double lo, double hi) noexcept { return fmin2(fmax2(v, lo), hi); }

// libm result r widened by n ulps, unless `exact` (a mathematically exact case).
inline double lm_down(double r, bool exact, int n = kLibmUlps) noexcept { return exact ? r : step(r, -n); }
inline double lm_up(double r, bool exact, int n = kLibmUlps) noexcept { return exact ? r : step(r, n); }

// Exact cases and known ranges (exp >= 1 on x >= 0, ...) are applied after
// widening: they keep signs right and make results monotone across x = 0.
inline Intervald exp_d(Intervald x) noexcept {
  double lo = fmax2(lm_down(std::exp(x.lo), x.lo == 0.0 || std::isinf(x.lo)), 0.0);
  double hi = lm_up(std::exp(x.hi), x.hi == 0.0 || std::isinf(x.hi));
  if (x.lo >= 0.0) lo = fmax2(lo, 1.0);
  if (x.hi <= 0.0) hi = fmin2(hi, 1.0);
  return {lo, hi};
}

inline Intervald log_d(Intervald x) noexcept {
  if (x.hi <= 0.0) return Intervald::empty();
  double lo = x.lo <= 0.0 ? -kInfD : lm_down(std::log(x.lo), x.lo == 1.0 || std::isinf(x.lo));
  double hi = lm_up(std::log(x.hi), x.hi == 1.0 || std::isinf(x.hi));
  if (x.lo >= 1.0) lo = fmax2(lo, 0.0);
  if (x.hi <= 1.0) hi = fmin2(hi, 0.0);
  return {lo, hi};
}

inline Intervald cbrt_d(Intervald x) noexcept {
  auto exact = [](double v) { return v == 0.0 || std::isinf(v); };
  return {lm_down(std::cbrt(x.lo), exact(x.lo), CSG_IA_CBRT_ULPS),
          lm_up(std::cbrt(x.hi), exact(x.hi), CSG_IA_CBRT_ULPS)};
}

// Quarter-period indices (pm::quarters): every critical point k*pi/2 inside
// [a, b] has an integer k in [k0, k1]; huge arguments make k1 - k0 large, so
// callers fall back to the full range: no exact argument reduction is needed
// for soundness.
struct Quarters {
  double k0, k1;
  bool wide;  // four or more quarter periods: full range
};
inline Quarters quarters(double a, double b) noexcept {
  Quarters q{};
  q.wide = pm::quarters(a, b, q.k0, q.k1).v;
  return q;
}
// k mod 4 in 0..3 for an integer-valued double |k| < 2^53.
inline int mod4(double k) noexcept { return static_cast<int>(pm::mod4(k)); }

// sin (phase 0) or cos (phase 1): cos(x) = sin(x + pi/2) is applied to the
// critical-point index only, never to the argument.
inline Intervald sincos_d(Intervald x, int phase) noexcept {
  const Intervald full{-1.0, 1.0};
  if (!std::isfinite(x.lo) || !std::isfinite(x.hi) || !(x.hi - x.lo < 6.25)) return full;
  const Quarters q = quarters(x.lo, x.hi);
  if (q.wide) return full;
  auto f = [phase](double v) { return phase == 0 ? std::sin(v) : std::cos(v); };
  auto exact = [](double v) { return v == 0.0; };  // sin(+-0) = +-0, cos(+-0) = 1
  const double fa = f(x.lo), fb = f(x.hi);
  double lo = fmin2(lm_down(fa, exact(x.lo)), lm_down(fb, exact(x.hi)));
  double hi = fmax2(lm_up(fa, exact(x.lo)), lm_up(fb, exact(x.hi)));
  for (double k = q.k0; k <= q.k1; k += 1.0) {
    const int m = (mod4(k) + phase) % 4;  // sin peaks at k = 1, troughs at 3
    if (m == 1) hi = 1.0;
    if (m == 3) lo = -1.0;
  }
  if (phase == 0 && x.lo >= 0.0 && x.hi <= 3.0) {  // 0 <= sin x <= x on [0, 3] (3 < pi)
    lo = fmax2(lo, 0.0);
    hi = fmin2(hi, x.hi);
  }
  if (phase == 0 && x.hi <= 0.0 && x.lo >= -3.0) {
    hi = fmin2(hi, 0.0);
    lo = fmax2(lo, x.lo);
  }
  return {clampd(lo, -1.0, 1.0), clampd(hi, -1.0, 1.0)};
}

inline Intervald tan_d(Intervald x) noexcept {
  if (!std::isfinite(x.lo) || !std::isfinite(x.hi) || !(x.hi - x.lo < 3.0)) return Intervald::entire();
  const Quarters q = quarters(x.lo, x.hi);
  if (q.wide) return Intervald::entire();
  for (double k = q.k0; k <= q.k1; k += 1.0)
    if (mod4(k) % 2 == 1) return Intervald::entire();  // a pole may be inside
  double lo = lm_down(std::tan(x.lo), x.lo == 0.0), hi = lm_up(std::tan(x.hi), x.hi == 0.0);
  if (x.lo >= 0.0 && x.hi <= 1.5) lo = fmax2(lo, x.lo);  // tan x >= x >= 0 on [0, pi/2)
  if (x.hi <= 0.0 && x.lo >= -1.5) hi = fmin2(hi, x.hi);
  return {lo, hi};
}

// Real power x^y on x >= 0 (x = 0 only with y > 0), IEEE 1788 pow. y*ln(x)
// is bilinear in (ln x, y), so extremes lie at the corners; std::pow's
// special cases (0^-y = inf, 1^inf = 1, inf^0 = 1, ...) are the corner limits.
inline Intervald pow_d(Intervald x, Intervald y) noexcept {
  if (x.hi < 0.0) return Intervald::empty();
  const double a = fmax2(x.lo, 0.0), b = x.hi;
  if (b == 0.0) return y.hi > 0.0 ? Intervald{0.0, 0.0} : Intervald::empty();
  double lo = kInfD, hi = -kInfD;
  const double xs[2] = {a, b}, ys[2] = {y.lo, y.hi};
  for (double xv : xs) {
    for (double yv : ys) {
      const double r = std::pow(xv, yv);
      const bool exact = yv == 0.0 || xv == 1.0 || xv == 0.0 || std::isinf(xv) || std::isinf(yv) || yv == 1.0;
      const double rv = yv == 1.0 ? xv : r;
      lo = fmin2(lo, lm_down(rv, exact));
      hi = fmax2(hi, lm_up(rv, exact));
    }
  }
  lo = fmax2(lo, 0.0);
  // x^y >= 1 when (x >= 1, y >= 0) or (x <= 1, y <= 0); <= 1 in the other two.
  if ((a >= 1.0 && y.lo >= 0.0) || (b <= 1.0 && y.hi <= 0.0)) lo = fmax2(lo, 1.0);
  if ((a >= 1.0 && y.hi <= 0.0) || (b <= 1.0 && y.lo >= 0.0)) hi = fmin2(hi, 1.0);
  return {lo, hi};
}

// Enclosure of pi: [pi_lo, pi_hi] with adjacent doubles.
constexpr double kPiLo = 3.141592653589793116;  // 0x1.921fb54442d18p+1 < pi
inline double pi_hi() noexcept { return next_up(kPiLo); }

// atan2(y, x) over a box, IEEE 1788 (range (-pi, pi], (0,0) dropped).
inline Intervald atan2_d(Intervald y, Intervald x) noexcept {
  const double ph = pi_hi();
  const Intervald full{-ph, ph};
  auto at = [](double yv, double xv, bool up) {
    const double r = std::atan2(yv, xv);
    const bool exact = (yv == 0.0 && xv > 0.0);  // atan2(+-0, x > 0) = +-0
    return up ? lm_up(r, exact) : lm_down(r, exact);
  };
  if (x.lo == 0.0 && x.hi == 0.0 && y.lo == 0.0 && y.hi == 0.0) return Intervald::empty();
  const bool y0 = y.lo <= 0.0 && 0.0 <= y.hi;
  if (y0 && x.lo <= 0.0 && 0.0 <= x.hi) {  // box holds the origin
    if (x.lo < 0.0) return full;
    // x in [0, x.hi]: angles within [-pi/2, pi/2], sign from y
    return {y.lo < 0.0 ? -ph * 0.5 : 0.0, y.hi > 0.0 ? ph * 0.5 : 0.0};
  }
  if (y0 && x.hi < 0.0) {  // touches the branch cut on the negative x-axis
    if (y.lo < 0.0) return full;
    return {at(y.hi == 0.0 ? 0.0 : y.hi, x.hi, false), ph};  // y in [0, y.hi]: angles up to pi
  }
  // Continuous on the box; extremes at corners (signed zeros only occur for x > 0).
  double lo = kInfD, hi = -kInfD;
  const double xs[2] = {x.lo, x.hi}, ys[2] = {y.lo, y.hi};
  for (double xv : xs) {
    for (double yv : ys) {
      const double yy = yv == 0.0 ? 0.0 : yv;  // -0 and +0 are the same real
      lo = fmin2(lo, at(yy, xv, false));
      hi = fmax2(hi, at(yy, xv, true));
    }
  }
  // Quadrant ranges: keep signs and +-pi/2 exact at the edges.
  const double h = ph * 0.5, hl = kPiLo * 0.5;
  if (y.lo >= 0.0) lo = fmax2(lo, 0.0);
  if (y.hi <= 0.0) hi = fmin2(hi, 0.0);
  if (x.lo >= 0.0) {
    lo = fmax2(lo, -h);
    hi = fmin2(hi, h);
  }
  if (x.hi <= 0.0 && y.lo >= 0.0) lo = fmax2(lo, hl);
  if (x.hi <= 0.0 && y.hi <= 0.0) hi = fmin2(hi, -hl);
  return {fmax2(lo, -ph), fmin2(hi, ph)};
}

// The functions of issue 13, each monotone (cosh: on each side of 0), so the
// range is the widened libm value at the ends; known ranges and the bounds
// |asin x| >= |x|, |atan x| <= |x|, |sinh x| >= |x|, |tanh x| <= |x| are
// applied after widening (they keep signs right and 0 tight).
// asin, acos: set-based on [-1, 1], points outside dropped (as sqrt, log).
inline Intervald asin_d(Intervald x) noexcept {
  if (x.hi < -1.0 || x.lo > 1.0) return Intervald::empty();
  const double a = fmax2(x.lo, -1.0), b = fmin2(x.hi, 1.0), h = pi_hi() * 0.5;
  double lo = lm_down(std::asin(a), a == 0.0), hi = lm_up(std::asin(b), b == 0.0);
  if (a >= 0.0) lo = fmax2(lo, a);
  if (b <= 0.0) hi = fmin2(hi, b);
  return {fmax2(lo, -h), fmin2(hi, h)};
}
inline Intervald acos_d(Intervald x) noexcept {
  if (x.hi < -1.0 || x.lo > 1.0) return Intervald::empty();
  const double a = fmax2(x.lo, -1.0), b = fmin2(x.hi, 1.0);
  const double lo = lm_down(std::acos(b), b == 1.0), hi = lm_up(std::acos(a), a == 1.0);
  return {fmax2(lo, 0.0), fmin2(hi, pi_hi())};
}
inline Intervald atan_d(Intervald x) noexcept {
  const double h = pi_hi() * 0.5;
  double lo = lm_down(std::atan(x.lo), x.lo == 0.0), hi = lm_up(std::atan(x.hi), x.hi == 0.0);
  if (x.lo >= 0.0) lo = fmax2(lo, 0.0), hi = fmin2(hi, x.hi);
  if (x.hi <= 0.0) hi = fmin2(hi, 0.0), lo = fmax2(lo, x.lo);
  return {fmax2(lo, -h), fmin2(hi, h)};
}
inline bool zero_or_inf(double v) noexcept { return v == 0.0 || std::isinf(v); }
inline Intervald sinh_d(Intervald x) noexcept {
  double lo = lm_down(std::sinh(x.lo), zero_or_inf(x.lo)), hi = lm_up(std::sinh(x.hi), zero_or_inf(x.hi));
  if (x.lo >= 0.0) lo = fmax2(lo, x.lo);
  if (x.hi <= 0.0) hi = fmin2(hi, x.hi);
  return {lo, hi};
}
inline Intervald cosh_d(Intervald x) noexcept {
  const double m = x.mig(), g = x.mag();  // cosh is even and grows with |x|
  return {fmax2(lm_down(std::cosh(m), zero_or_inf(m)), 1.0), lm_up(std::cosh(g), zero_or_inf(g))};
}
inline Intervald tanh_d(Intervald x) noexcept {
  double lo = lm_down(std::tanh(x.lo), zero_or_inf(x.lo)), hi = lm_up(std::tanh(x.hi), zero_or_inf(x.hi));
  if (x.lo >= 0.0) lo = fmax2(lo, 0.0), hi = fmin2(hi, x.hi);
  if (x.hi <= 0.0) hi = fmin2(hi, 0.0), lo = fmax2(lo, x.lo);
  return {fmax2(lo, -1.0), fmin2(hi, 1.0)};
}
// log10 is exact at the powers of ten that are doubles (10^0 .. 10^22).
inline bool log10_exact(double v, double& k) noexcept {
  double p = 1.0;
  for (int i = 0; i <= 22; ++i, p *= 10.0)
    if (v == p) return k = i, true;
  return false;
}
inline double log10_bound(double v, bool up) noexcept {
  double k = 0;
  if (log10_exact(v, k)) return k;
  const double r = std::log10(v);
  return up ? lm_up(r, std::isinf(v)) : lm_down(r, std::isinf(v));
}
inline Intervald log10_d(Intervald x) noexcept {
  if (x.hi <= 0.0) return Intervald::empty();
  double lo = x.lo <= 0.0 ? -kInfD : log10_bound(x.lo, false);
  double hi = log10_bound(x.hi, true);
  if (x.lo >= 1.0) lo = fmax2(lo, 0.0);
  if (x.hi <= 1.0) hi = fmin2(hi, 0.0);
  return {lo, hi};
}

}  // namespace detail

template <class T> inline Interval<T> pow(Interval<T> x, Interval<T> y) noexcept {
  if (x.is_empty() || y.is_empty()) return Interval<T>::empty();
  const Intervald xd{static_cast<double>(x.lo), static_cast<double>(x.hi)};
  const Intervald yd{static_cast<double>(y.lo), static_cast<double>(y.hi)};
  return detail::narrow<T>(detail::pow_d(xd, yd));
}

#define CSG_IA_UNARY_VIA_DOUBLE(name, core)                                              \
  template <class T> inline Interval<T> name(Interval<T> x) noexcept {                   \
    if (x.is_empty()) return x;                                                          \
    return detail::narrow<T>(core(Intervald{static_cast<double>(x.lo), static_cast<double>(x.hi)})); \
  }
CSG_IA_UNARY_VIA_DOUBLE(cbrt, detail::cbrt_d)
CSG_IA_UNARY_VIA_DOUBLE(tan, detail::tan_d)
CSG_IA_UNARY_VIA_DOUBLE(asin, detail::asin_d)
CSG_IA_UNARY_VIA_DOUBLE(acos, detail::acos_d)
CSG_IA_UNARY_VIA_DOUBLE(atan, detail::atan_d)
CSG_IA_UNARY_VIA_DOUBLE(sinh, detail::sinh_d)
CSG_IA_UNARY_VIA_DOUBLE(cosh, detail::cosh_d)
CSG_IA_UNARY_VIA_DOUBLE(tanh, detail::tanh_d)
CSG_IA_UNARY_VIA_DOUBLE(log10, detail::log10_d)
#undef CSG_IA_UNARY_VIA_DOUBLE

// exp, log, sin, cos: Intervald through libm (widened), Intervalf through
// poly_elementary.hpp's one implementation that Interval8f shares (bit-equal).
namespace detail {
inline Intervalf narrow_pm(pm::Pair<double> r) noexcept { return {float_down(r.lo), float_up(r.hi)}; }
inline void sincos_libm(double lo, double hi, pm::M1 use, int phase, double& rlo, double& rhi) noexcept {
  if (!use.v) return;
  const Intervald r = sincos_d({lo, hi}, phase);
  rlo = r.lo, rhi = r.hi;
}
template <class T> inline Interval<T> sincos(Interval<T> x, int phase) noexcept {
  if (x.is_empty()) return x;
  if constexpr (std::is_same_v<T, float>) {
    const auto libm = [phase](double lo, double hi, pm::M1 use, double& rlo, double& rhi) {
      sincos_libm(lo, hi, use, phase, rlo, rhi);
    };
    return narrow_pm(pm::sincos_iv(static_cast<double>(x.lo), static_cast<double>(x.hi), phase, libm));
  } else {
    return sincos_d(x, phase);
  }
}
}  // namespace detail

template <class T> inline Interval<T> exp(Interval<T> x) noexcept {
  if (x.is_empty()) return x;
  if constexpr (std::is_same_v<T, float>) {
    return detail::narrow_pm(pm::exp_iv(static_cast<double>(x.lo), static_cast<double>(x.hi)));
  } else {
    return detail::exp_d(x);
  }
}
template <class T> inline Interval<T> log(Interval<T> x) noexcept {
  if (x.is_empty()) return x;
  if constexpr (std::is_same_v<T, float>) {
    pm::M1 empty{};
    const pm::Pair<double> r = pm::log_iv(static_cast<double>(x.lo), static_cast<double>(x.hi), empty);
    return empty.v ? Intervalf::empty() : detail::narrow_pm(r);
  } else {
    return detail::log_d(x);
  }
}
template <class T> inline Interval<T> sin(Interval<T> x) noexcept { return detail::sincos(x, 0); }
template <class T> inline Interval<T> cos(Interval<T> x) noexcept { return detail::sincos(x, 1); }

template <class T> inline Interval<T> atan2(Interval<T> y, Interval<T> x) noexcept {
  if (x.is_empty() || y.is_empty()) return Interval<T>::empty();
  const Intervald yd{static_cast<double>(y.lo), static_cast<double>(y.hi)};
  const Intervald xd{static_cast<double>(x.lo), static_cast<double>(x.hi)};
  return detail::narrow<T>(detail::atan2_d(yd, xd));
}

}  // namespace csg::ia
