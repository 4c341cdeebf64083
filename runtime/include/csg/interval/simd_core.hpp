// Interval8f without the elementary functions: the arithmetic, min/max,
// floor, sign/fract/mod, comparisons and select (see csg/interval_simd.hpp).
// Generated kernels include only this part unless their scene uses one of
// the functions of csg/interval/simd_elementary.hpp.
#pragma once

#include "csg/interval/core.hpp"
#include "csg/interval/misc.hpp"
#include "csg/interval/simd_lanes.hpp"

namespace csg::ia {
inline namespace CSG_IA_SIMD_ABI {  // see simd_lanes.hpp

struct Interval8f {
  lanes::F8 lo, hi;

  static Interval8f broadcast(Intervalf x) noexcept { return {lanes::set1(x.lo), lanes::set1(x.hi)}; }
  static Interval8f empty() noexcept { return broadcast(Intervalf::empty()); }
  static Interval8f entire() noexcept { return broadcast(Intervalf::entire()); }
  // Bounds from arrays of 8; must already satisfy the Interval invariants.
  static Interval8f load(const float* lo, const float* hi) noexcept { return {lanes::load(lo), lanes::load(hi)}; }
  void store(float* lo_out, float* hi_out) const noexcept {
    lanes::store(lo_out, lo);
    lanes::store(hi_out, hi);
  }
  Intervalf lane(int i) const noexcept {
    float l[lanes::kLanes], h[lanes::kLanes];
    store(l, h);
    return {l[i], h[i]};
  }
  void set_lane(int i, Intervalf x) noexcept {
    float l[lanes::kLanes], h[lanes::kLanes];
    store(l, h);
    l[i] = x.lo;
    h[i] = x.hi;
    *this = load(l, h);
  }
  lanes::M8 is_empty() const noexcept { return ~lanes::le(lo, hi); }
  lanes::M8 contains_zero() const noexcept {
    const lanes::F8 z = lanes::set1(0.0f);
    return lanes::le(lo, z) & lanes::le(z, hi);
  }
};

// Per-lane three-valued result: t = certainly true, f = certainly false.
struct Tri8 {
  lanes::M8 t, f;
  Tri lane(int i) const noexcept {
    return lanes::lane(t, i) ? Tri::True : (lanes::lane(f, i) ? Tri::False : Tri::Unknown);
  }
};

namespace detail8 {
using lanes::F8;
using lanes::M8;
inline F8 zero() noexcept { return lanes::set1(0.0f); }
inline Interval8f with_empty(M8 em, F8 lo, F8 hi) noexcept {
  return {lanes::blend(em, lanes::set1(lanes::kInfF), lo), lanes::blend(em, lanes::set1(-lanes::kInfF), hi)};
}
inline M8 either_empty(Interval8f x, Interval8f y) noexcept { return x.is_empty() | y.is_empty(); }
inline F8 down_sum(F8 s) noexcept { return lanes::blend(lanes::eq(s, zero()), s, lanes::next_down(s)); }
inline F8 up_sum(F8 s) noexcept { return lanes::blend(lanes::eq(s, zero()), s, lanes::next_up(s)); }
inline F8 min4(F8 a, F8 b, F8 c, F8 d) noexcept { return lanes::min(lanes::min(a, b), lanes::min(c, d)); }
inline F8 max4(F8 a, F8 b, F8 c, F8 d) noexcept { return lanes::max(lanes::max(a, b), lanes::max(c, d)); }
inline F8 mig(Interval8f x) noexcept {
  const F8 z = zero();
  return lanes::blend(lanes::ge(x.lo, z), x.lo, lanes::blend(lanes::le(x.hi, z), lanes::neg(x.hi), z));
}
inline F8 mag(Interval8f x) noexcept { return lanes::max(lanes::neg(x.lo), x.hi); }

template <class F> inline Interval8f map1(Interval8f x, F f) noexcept {
  float l[lanes::kLanes], h[lanes::kLanes];
  x.store(l, h);
  for (int i = 0; i < lanes::kLanes; ++i) {
    const Intervalf r = f(Intervalf{l[i], h[i]});
    l[i] = r.lo;
    h[i] = r.hi;
  }
  return Interval8f::load(l, h);
}
template <class F> inline Interval8f map2(Interval8f x, Interval8f y, F f) noexcept {
  float l[lanes::kLanes], h[lanes::kLanes], m[lanes::kLanes], n[lanes::kLanes];
  x.store(l, h);
  y.store(m, n);
  for (int i = 0; i < lanes::kLanes; ++i) {
    const Intervalf r = f(Intervalf{l[i], h[i]}, Intervalf{m[i], n[i]});
    l[i] = r.lo;
    h[i] = r.hi;
  }
  return Interval8f::load(l, h);
}
template <class F> inline Interval8f map3(Interval8f x, Interval8f y, Interval8f w, F f) noexcept {
  float l[lanes::kLanes], h[lanes::kLanes], m[lanes::kLanes], n[lanes::kLanes], p[lanes::kLanes], q[lanes::kLanes];
  x.store(l, h);
  y.store(m, n);
  w.store(p, q);
  for (int i = 0; i < lanes::kLanes; ++i) {
    const Intervalf r = f(Intervalf{l[i], h[i]}, Intervalf{m[i], n[i]}, Intervalf{p[i], q[i]});
    l[i] = r.lo;
    h[i] = r.hi;
  }
  return Interval8f::load(l, h);
}
}  // namespace detail8

inline Interval8f neg(Interval8f x) noexcept {
  return detail8::with_empty(x.is_empty(), lanes::neg(x.hi), lanes::neg(x.lo));
}
inline Interval8f add(Interval8f x, Interval8f y) noexcept {
  using namespace detail8;
  return with_empty(either_empty(x, y), down_sum(lanes::add(x.lo, y.lo)), up_sum(lanes::add(x.hi, y.hi)));
}
inline Interval8f sub(Interval8f x, Interval8f y) noexcept {
  using namespace detail8;
  return with_empty(either_empty(x, y), down_sum(lanes::sub(x.lo, y.hi)), up_sum(lanes::sub(x.hi, y.lo)));
}

inline Interval8f mul(Interval8f x, Interval8f y) noexcept {
  using namespace detail8;
  using lanes::nz;
  const F8 z = zero();
  const F8 a = nz(lanes::mul(x.lo, y.lo)), b = nz(lanes::mul(x.lo, y.hi));
  const F8 c = nz(lanes::mul(x.hi, y.lo)), d = nz(lanes::mul(x.hi, y.hi));
  F8 lo = lanes::next_down(min4(a, b, c, d));
  F8 hi = lanes::next_up(max4(a, b, c, d));
  const M8 xp = lanes::ge(x.lo, z), xn = lanes::le(x.hi, z), yp = lanes::ge(y.lo, z), yn = lanes::le(y.hi, z);
  const M8 zero = (xp & xn) | (yp & yn);
  lo = lanes::blend((xp & yp) | (xn & yn) | zero, lanes::max(lo, z), lo);
  hi = lanes::blend((xp & yn) | (xn & yp) | zero, lanes::min(hi, z), hi);
  return with_empty(either_empty(x, y), lo, hi);
}

// Mirrors csg::ia::div case by case (see core.hpp), blending in reverse order.
inline Interval8f div(Interval8f x, Interval8f y) noexcept {
  using namespace detail8;
  using lanes::blend;
  using lanes::nz;
  const F8 z = zero(), inf = lanes::set1(lanes::kInfF), ninf = lanes::set1(-lanes::kInfF);
  const M8 xp = lanes::ge(x.lo, z), xn = lanes::le(x.hi, z);
  const M8 ylo0 = lanes::eq(y.lo, z), yhi0 = lanes::eq(y.hi, z);
  // y in [y.lo, 0)
  F8 lo = blend(xp, ninf, blend(xn, lanes::max(lanes::next_down(lanes::div(x.hi, y.lo)), z), ninf));
  F8 hi = blend(xp, lanes::min(lanes::next_up(lanes::div(x.lo, y.lo)), z), inf);
  // y in (0, y.hi]
  const F8 lo1 = blend(xp, lanes::max(lanes::next_down(lanes::div(x.lo, y.hi)), z), ninf);
  const F8 hi1 = blend(xp, inf, blend(xn, lanes::min(lanes::next_up(lanes::div(x.hi, y.hi)), z), inf));
  lo = blend(ylo0, lo1, lo);
  hi = blend(ylo0, hi1, hi);
  const M8 straddle = lanes::lt(y.lo, z) & lanes::gt(y.hi, z);
  lo = blend(straddle, ninf, lo);
  hi = blend(straddle, inf, hi);
  const M8 xzero = lanes::eq(x.lo, z) & lanes::eq(x.hi, z);
  lo = blend(xzero, z, lo);
  hi = blend(xzero, z, hi);
  // y sign-definite: four quotients
  const M8 ypos = lanes::gt(y.lo, z), yneg = lanes::lt(y.hi, z);
  const F8 a = nz(lanes::div(x.lo, y.lo)), b = nz(lanes::div(x.lo, y.hi));
  const F8 c = nz(lanes::div(x.hi, y.lo)), d = nz(lanes::div(x.hi, y.hi));
  F8 alo = lanes::next_down(min4(a, b, c, d));
  F8 ahi = lanes::next_up(max4(a, b, c, d));
  alo = blend((xp & ypos) | (xn & yneg), lanes::max(alo, z), alo);
  ahi = blend((xp & yneg) | (xn & ypos), lanes::min(ahi, z), ahi);
  lo = blend(ypos | yneg, alo, lo);
  hi = blend(ypos | yneg, ahi, hi);
  return with_empty(either_empty(x, y) | (ylo0 & yhi0), lo, hi);
}

inline Interval8f recip(Interval8f x) noexcept { return div(Interval8f::broadcast(Intervalf::point(1.0f)), x); }

inline Interval8f sqr(Interval8f x) noexcept {
  using namespace detail8;
  const F8 m = mig(x), M = mag(x);
  return with_empty(x.is_empty(), lanes::max(lanes::next_down(lanes::mul(m, m)), zero()),
                    lanes::next_up(lanes::mul(M, M)));
}
inline Interval8f sqrt(Interval8f x) noexcept {
  using namespace detail8;
  const F8 z = zero();
  const F8 l = lanes::sqrt(lanes::max(x.lo, z));
  return with_empty(x.is_empty() | lanes::lt(x.hi, z), lanes::max(lanes::next_down(l), z),
                    lanes::next_up(lanes::sqrt(x.hi)));
}
inline Interval8f abs(Interval8f x) noexcept {
  return detail8::with_empty(x.is_empty(), detail8::mig(x), detail8::mag(x));
}
inline Interval8f min(Interval8f x, Interval8f y) noexcept {
  return detail8::with_empty(detail8::either_empty(x, y), lanes::min(x.lo, y.lo), lanes::min(x.hi, y.hi));
}
inline Interval8f max(Interval8f x, Interval8f y) noexcept {
  return detail8::with_empty(detail8::either_empty(x, y), lanes::max(x.lo, y.lo), lanes::max(x.hi, y.hi));
}
inline Interval8f clamp(Interval8f x, Interval8f lo, Interval8f hi) noexcept { return min(max(x, lo), hi); }
inline Interval8f floor(Interval8f x) noexcept {
  return detail8::with_empty(x.is_empty(), lanes::floor(x.lo), lanes::floor(x.hi));
}
inline Interval8f ceil(Interval8f x) noexcept {
  return detail8::with_empty(x.is_empty(), lanes::ceil(x.lo), lanes::ceil(x.hi));
}
inline Interval8f hull(Interval8f x, Interval8f y) noexcept {
  return {lanes::min(x.lo, y.lo), lanes::max(x.hi, y.hi)};
}
inline Interval8f intersect(Interval8f x, Interval8f y) noexcept {
  const Interval8f r{lanes::max(x.lo, y.lo), lanes::min(x.hi, y.hi)};
  return detail8::with_empty(r.is_empty(), r.lo, r.hi);
}

inline Interval8f operator+(Interval8f a, Interval8f b) noexcept { return add(a, b); }
inline Interval8f operator-(Interval8f a, Interval8f b) noexcept { return sub(a, b); }
inline Interval8f operator*(Interval8f a, Interval8f b) noexcept { return mul(a, b); }
inline Interval8f operator/(Interval8f a, Interval8f b) noexcept { return div(a, b); }
inline Interval8f operator-(Interval8f a) noexcept { return neg(a); }

namespace detail8 {
inline Interval8f keep_empty(Interval8f x, Interval8f r) noexcept {  // an empty x is returned as it is
  const M8 e = x.is_empty();
  return {lanes::blend(e, x.lo, r.lo), lanes::blend(e, x.hi, r.hi)};
}
inline F8 sign_of(F8 v) noexcept {
  const F8 z = zero();
  return lanes::blend(lanes::gt(v, z), lanes::set1(1.0f), lanes::blend(lanes::lt(v, z), lanes::set1(-1.0f), z));
}
}  // namespace detail8

inline Interval8f trunc(Interval8f x) noexcept {
  return detail8::keep_empty(x, {lanes::trunc(x.lo), lanes::trunc(x.hi)});
}
inline Interval8f sign(Interval8f x) noexcept {
  return detail8::keep_empty(x, {detail8::sign_of(x.lo), detail8::sign_of(x.hi)});
}
// misc.hpp's fract case by case: [0, 1] for an infinite bound or an integer
// inside; else x - floor(x.lo), stepped outward where a bound is in (-1, 0).
inline Interval8f fract(Interval8f x) noexcept {
  using namespace detail8;
  const F8 z = zero(), one = lanes::set1(1.0f), m1 = lanes::set1(-1.0f);
  const F8 inf = lanes::set1(lanes::kInfF), ninf = lanes::set1(-lanes::kInfF);
  const F8 f = lanes::floor(x.lo);
  const M8 finite = lanes::lt(x.lo, inf) & lanes::gt(x.lo, ninf) & lanes::lt(x.hi, inf) & lanes::gt(x.hi, ninf);
  const M8 one_piece = finite & lanes::eq(lanes::floor(x.hi), f);
  const F8 lo = lanes::sub(x.lo, f), hi = lanes::sub(x.hi, f);
  const M8 lo_rounds = lanes::gt(x.lo, m1) & lanes::lt(x.lo, z), hi_rounds = lanes::gt(x.hi, m1) & lanes::lt(x.hi, z);
  const F8 rlo = lanes::blend(lo_rounds, lanes::max(lanes::next_down(lo), z), lo);
  const F8 rhi = lanes::blend(hi_rounds, lanes::min(lanes::next_up(hi), one), hi);
  return keep_empty(x, {lanes::blend(one_piece, rlo, z), lanes::blend(one_piece, rhi, one)});
}
// misc.hpp's mod from the 8-lane div, floor, mul, sub and intersect: X - Y q
// where floor(X / Y) is one finite integer q, else the range bound.
inline Interval8f mod(Interval8f x, Interval8f y) noexcept {
  using namespace detail8;
  const F8 z = zero(), inf = lanes::set1(lanes::kInfF);
  const M8 em = either_empty(x, y) | (lanes::eq(y.lo, z) & lanes::eq(y.hi, z));
  const Interval8f range{lanes::min(y.lo, z), lanes::max(y.hi, z)};
  const Interval8f q = floor(div(x, y));
  const M8 single = lanes::eq(q.lo, q.hi) & lanes::lt(q.lo, inf) & lanes::gt(q.lo, lanes::neg(inf));
  const Interval8f r = intersect(sub(x, mul(y, Interval8f{q.lo, q.lo})), range);
  const M8 use_r = single & ~r.is_empty();
  return with_empty(em, lanes::blend(use_r, r.lo, range.lo), lanes::blend(use_r, r.hi, range.hi));
}

// Comparisons (see misc.hpp): an empty lane is Unknown.
inline Tri8 lt(Interval8f x, Interval8f y) noexcept {
  const lanes::M8 ok = ~detail8::either_empty(x, y);
  return {ok & lanes::lt(x.hi, y.lo), ok & lanes::ge(x.lo, y.hi)};
}
inline Tri8 le(Interval8f x, Interval8f y) noexcept {
  const lanes::M8 ok = ~detail8::either_empty(x, y);
  return {ok & lanes::le(x.hi, y.lo), ok & lanes::gt(x.lo, y.hi)};
}
inline Tri8 gt(Interval8f x, Interval8f y) noexcept { return lt(y, x); }
inline Tri8 ge(Interval8f x, Interval8f y) noexcept { return le(y, x); }
inline Tri8 eq(Interval8f x, Interval8f y) noexcept {
  const lanes::M8 ok = ~detail8::either_empty(x, y);
  const lanes::M8 same = lanes::eq(x.lo, x.hi) & lanes::eq(y.lo, y.hi) & lanes::eq(x.lo, y.lo);
  return {ok & same, ok & (lanes::lt(x.hi, y.lo) | lanes::lt(y.hi, x.lo))};
}
inline Tri8 tri_not(Tri8 a) noexcept { return {a.f, a.t}; }
inline Tri8 ne(Interval8f x, Interval8f y) noexcept { return tri_not(eq(x, y)); }
inline Tri8 tri_and(Tri8 a, Tri8 b) noexcept { return {a.t & b.t, a.f | b.f}; }
inline Tri8 tri_or(Tri8 a, Tri8 b) noexcept { return {a.t | b.t, a.f & b.f}; }
inline Interval8f select(Tri8 c, Interval8f a, Interval8f b) noexcept {
  const Interval8f h = hull(a, b);
  return {lanes::blend(c.t, a.lo, lanes::blend(c.f, b.lo, h.lo)), lanes::blend(c.t, a.hi, lanes::blend(c.f, b.hi, h.hi))};
}

}  // namespace CSG_IA_SIMD_ABI
}  // namespace csg::ia
