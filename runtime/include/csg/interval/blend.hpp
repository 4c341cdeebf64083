// Monotone blends of two fields (docs/interval.md, "Monotone blends"): the
// R-function union and the polynomial smooth minimum. Both are
// non-decreasing in a and b where their parameter lies in the domain given
// below, so their range over a box is [f(a.lo, b.lo), f(a.hi, b.hi)]: each end
// is the formula evaluated with interval arithmetic on the point bounds
// (so it stays outward rounded). Outside that domain they are the naive
// interval extension of the formula, which is sound for every parameter.
#pragma once

#include <cmath>

#include "csg/interval/core.hpp"
#include "csg/interval/misc.hpp"

namespace csg::ia {

// The formulas, written as the stdlib writes them (the point evaluators use
// the same operations, so point and box agree).
// r_union: (a + b - sqrt(|(a - alpha b)^2 + (1 - alpha^2) b^2|)) / (1 + alpha).
template <class T> inline Interval<T> r_union_formula(Interval<T> a, Interval<T> b, Interval<T> alpha) noexcept {
  const Interval<T> one = Interval<T>::point(T(1));
  const Interval<T> rad = abs(sqr(a - alpha * b) + (one - sqr(alpha)) * sqr(b));
  return (a + b - sqrt(rad)) / (one + alpha);
}
// smooth_union: h = clamp(0.5 + 0.5 (b - a) / k, 0, 1), b (1 - h) + a h - k h (1 - h).
template <class T> inline Interval<T> smooth_union_formula(Interval<T> a, Interval<T> b, Interval<T> k) noexcept {
  const Interval<T> one = Interval<T>::point(T(1)), half = Interval<T>::point(T(0.5));
  const Interval<T> h = clamp(half + half * (b - a) / k, T(0), T(1));
  return b * (one - h) + a * h - k * h * (one - h);
}

namespace detail {

// One end of a non-decreasing f whose limits are those of min(a, b): -inf as
// either operand goes to -inf, the other operand as one goes to +inf, +inf as
// both do. u, v are the operands' lower ends (upper = false) or upper ends.
template <class T, class F> inline T monotone_end(T u, T v, Interval<T> p, bool upper, F formula) noexcept {
  const T inf = Interval<T>::inf();
  if (u == -inf || v == -inf) return -inf;
  if (u == inf && v == inf) return inf;
  if (u == inf) return v;
  if (v == inf) return u;
  const Interval<T> r = formula(Interval<T>::point(u), Interval<T>::point(v), p);
  if (r.is_empty()) return upper ? inf : -inf;
  return upper ? r.hi : r.lo;
}

template <class T, class F> inline Interval<T> monotone_range(Interval<T> a, Interval<T> b, Interval<T> p, F formula) noexcept {
  if (a.is_empty() || b.is_empty() || p.is_empty()) return Interval<T>::empty();
  return {monotone_end(a.lo, b.lo, p, false, formula), monotone_end(a.hi, b.hi, p, true, formula)};
}

}  // namespace detail

// R_alpha union. For alpha in [0, 1] the radicand is a sum of squares and
// |a - alpha b| <= sqrt(radicand), so df/da = (1 - (a - alpha b) / sqrt) /
// (1 + alpha) >= 0, likewise df/db; f <= min(a, b) with f -> b as a -> +inf.
template <class T> inline Interval<T> r_union(Interval<T> a, Interval<T> b, Interval<T> alpha) noexcept {
  if (!(alpha.lo >= T(0) && alpha.hi <= T(1))) return r_union_formula(a, b, alpha);
  return detail::monotone_range(a, b, alpha, [](Interval<T> u, Interval<T> v, Interval<T> p) {
    return r_union_formula(u, v, p);
  });
}

// Polynomial smooth minimum. For finite k > 0 (any k != 0 in fact), df/da = h
// and df/db = 1 - h with h in [0, 1], f is continuous, and f -> b as a -> +inf.
template <class T> inline Interval<T> smooth_union(Interval<T> a, Interval<T> b, Interval<T> k) noexcept {
  if (!(k.lo > T(0) && k.hi < Interval<T>::inf())) return smooth_union_formula(a, b, k);
  return detail::monotone_range(a, b, k, [](Interval<T> u, Interval<T> v, Interval<T> p) {
    return smooth_union_formula(u, v, p);
  });
}

}  // namespace csg::ia
