// Exact or piecewise operations (abs sign min max clamp floor ceil fract mod
// hull intersect), three-valued comparisons and select.
#pragma once

#include <cmath>

#include "csg/interval/core.hpp"

namespace csg::ia {

template <class T> inline Interval<T> abs(Interval<T> x) noexcept {
  return x.is_empty() ? x : Interval<T>{x.mig(), x.mag()};
}

// sign(v) in {-1, 0, 1}; the interval result is the hull of the values.
template <class T> inline Interval<T> sign(Interval<T> x) noexcept {
  if (x.is_empty()) return x;
  auto s = [](T v) { return v > T(0) ? T(1) : (v < T(0) ? T(-1) : T(0)); };
  return {s(x.lo), s(x.hi)};
}

// Componentwise min/max (the exact range of the point functions).
template <class T> inline Interval<T> min(Interval<T> x, Interval<T> y) noexcept {
  if (x.is_empty() || y.is_empty()) return Interval<T>::empty();
  return {detail::fmin2(x.lo, y.lo), detail::fmin2(x.hi, y.hi)};
}
template <class T> inline Interval<T> max(Interval<T> x, Interval<T> y) noexcept {
  if (x.is_empty() || y.is_empty()) return Interval<T>::empty();
  return {detail::fmax2(x.lo, y.lo), detail::fmax2(x.hi, y.hi)};
}
// GLSL clamp: min(max(x, lo), hi).
template <class T> inline Interval<T> clamp(Interval<T> x, Interval<T> lo, Interval<T> hi) noexcept {
  return min(max(x, lo), hi);
}
template <class T> inline Interval<T> clamp(Interval<T> x, T lo, T hi) noexcept {
  return clamp(x, Interval<T>::point(lo), Interval<T>::point(hi));
}

template <class T> inline Interval<T> floor(Interval<T> x) noexcept {
  return x.is_empty() ? x : Interval<T>{std::floor(x.lo), std::floor(x.hi)};
}
template <class T> inline Interval<T> ceil(Interval<T> x) noexcept {
  return x.is_empty() ? x : Interval<T>{std::ceil(x.lo), std::ceil(x.hi)};
}
// trunc is non-decreasing too (floor on x >= 0, ceil on x <= 0).
template <class T> inline Interval<T> trunc(Interval<T> x) noexcept {
  return x.is_empty() ? x : Interval<T>{std::trunc(x.lo), std::trunc(x.hi)};
}

// Set operations. With empty = {+inf, -inf}, hull needs no special case.
template <class T> inline Interval<T> hull(Interval<T> x, Interval<T> y) noexcept {
  return {detail::fmin2(x.lo, y.lo), detail::fmax2(x.hi, y.hi)};
}
template <class T> inline Interval<T> intersect(Interval<T> x, Interval<T> y) noexcept {
  const Interval<T> r{detail::fmax2(x.lo, y.lo), detail::fmin2(x.hi, y.hi)};
  return r.is_empty() ? Interval<T>::empty() : r;
}

// fract(x) = x - floor(x) in [0, 1). x - floor(x) is exact (Sterbenz) unless
// -1 < x < 0, where it rounds (-1e-30 + 1 = 1): those bounds are stepped
// outward and clamped to [0, 1]. Any integer inside the interval gives [0, 1].
template <class T> inline Interval<T> fract(Interval<T> x) noexcept {
  if (x.is_empty()) return x;
  const Interval<T> unit{T(0), T(1)};
  if (!std::isfinite(x.lo) || !std::isfinite(x.hi)) return unit;
  const T f = std::floor(x.lo);
  if (std::floor(x.hi) != f) return unit;
  auto rounds = [](T v) { return v > T(-1) && v < T(0); };
  const T lo = x.lo - f, hi = x.hi - f;
  return {rounds(x.lo) ? detail::fmax2(next_down(lo), T(0)) : lo,
          rounds(x.hi) ? detail::fmin2(next_up(hi), T(1)) : hi};
}

// GLSL mod(x, y) = x - y * floor(x / y), in [0, y) for y > 0 and (y, 0] for
// y < 0; points y = 0 are dropped. When floor(X / Y) is a single integer q the
// result is X - Y*q, else the range bound.
template <class T> inline Interval<T> mod(Interval<T> x, Interval<T> y) noexcept {
  if (x.is_empty() || y.is_empty() || (y.lo == T(0) && y.hi == T(0))) return Interval<T>::empty();
  const Interval<T> range{detail::fmin2(y.lo, T(0)), detail::fmax2(y.hi, T(0))};
  const Interval<T> q = floor(div(x, y));
  if (q.lo != q.hi || !std::isfinite(q.lo)) return range;
  const Interval<T> r = intersect(sub(x, mul(y, Interval<T>{q.lo, q.lo})), range);
  return r.is_empty() ? range : r;  // cannot happen for sound r; belt and braces
}

// Three-valued logic: True only if true for every pair of points, False only
// if false for every pair; an empty operand gives Unknown.
enum class Tri : unsigned char { False, True, Unknown };

constexpr Tri tri_not(Tri a) noexcept { return a == Tri::True ? Tri::False : (a == Tri::False ? Tri::True : Tri::Unknown); }
constexpr Tri tri_and(Tri a, Tri b) noexcept {
  if (a == Tri::False || b == Tri::False) return Tri::False;
  return (a == Tri::True && b == Tri::True) ? Tri::True : Tri::Unknown;
}
constexpr Tri tri_or(Tri a, Tri b) noexcept { return tri_not(tri_and(tri_not(a), tri_not(b))); }
constexpr bool certainly(Tri a) noexcept { return a == Tri::True; }
constexpr bool possibly(Tri a) noexcept { return a != Tri::False; }

template <class T> constexpr Tri lt(Interval<T> x, Interval<T> y) noexcept {
  if (x.is_empty() || y.is_empty()) return Tri::Unknown;
  if (x.hi < y.lo) return Tri::True;
  return x.lo >= y.hi ? Tri::False : Tri::Unknown;
}
template <class T> constexpr Tri le(Interval<T> x, Interval<T> y) noexcept {
  if (x.is_empty() || y.is_empty()) return Tri::Unknown;
  if (x.hi <= y.lo) return Tri::True;
  return x.lo > y.hi ? Tri::False : Tri::Unknown;
}
template <class T> constexpr Tri gt(Interval<T> x, Interval<T> y) noexcept { return lt(y, x); }
template <class T> constexpr Tri ge(Interval<T> x, Interval<T> y) noexcept { return le(y, x); }
template <class T> constexpr Tri eq(Interval<T> x, Interval<T> y) noexcept {
  if (x.is_empty() || y.is_empty()) return Tri::Unknown;
  if (x.lo == x.hi && y.lo == y.hi && x.lo == y.lo) return Tri::True;
  return (x.hi < y.lo || y.hi < x.lo) ? Tri::False : Tri::Unknown;
}
template <class T> constexpr Tri ne(Interval<T> x, Interval<T> y) noexcept { return tri_not(eq(x, y)); }

// Branch on a three-valued condition: both branches' hull when Unknown.
template <class T> inline Interval<T> select(Tri c, Interval<T> a, Interval<T> b) noexcept {
  return c == Tri::True ? a : (c == Tri::False ? b : hull(a, b));
}

}  // namespace csg::ia
