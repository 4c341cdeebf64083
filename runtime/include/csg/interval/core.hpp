// Interval type and the basic operations (+ - * / recip sqr sqrt), each
// outward rounded by one step of the round-to-nearest result: IEEE 754 makes
// these correctly rounded, so the true bound lies within half an ulp.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "csg/interval/fp.hpp"

namespace csg::ia {

namespace detail {
// Sum/difference bounds: a zero result of + or - is exact (no underflow in
// IEEE addition), so it is kept; anything else moves one step outward.
template <class T> inline T down_sum(T s) noexcept { return s == T(0) ? s : next_down(s); }
template <class T> inline T up_sum(T s) noexcept { return s == T(0) ? s : next_up(s); }
}  // namespace detail

// A closed interval of reals; infinite bounds allowed. Invariants for a
// non-empty interval: lo <= hi, lo < +inf, hi > -inf, no NaN. The empty set
// is {+inf, -inf}. Use of()/point() to build from untrusted numbers.
template <class T> struct Interval {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "float or double");
  T lo, hi;

  static constexpr T inf() noexcept { return std::numeric_limits<T>::infinity(); }
  static constexpr Interval entire() noexcept { return {-inf(), inf()}; }
  static constexpr Interval empty() noexcept { return {inf(), -inf()}; }
  // NaN gives empty; an infinite value stands for "beyond the largest
  // finite", e.g. point(+inf) = [max, +inf], so every result stays a set of reals.
  static constexpr Interval of(T l, T h) noexcept {
    if (!(l <= h)) return empty();
    constexpr T mx = std::numeric_limits<T>::max();
    return {l == inf() ? mx : l, h == -inf() ? -mx : h};
  }
  static constexpr Interval point(T v) noexcept { return of(v, v); }

  constexpr bool is_empty() const noexcept { return !(lo <= hi); }
  constexpr bool contains(T v) const noexcept { return lo <= v && v <= hi; }
  constexpr bool contains_zero() const noexcept { return lo <= T(0) && T(0) <= hi; }
  constexpr bool is_point() const noexcept { return lo == hi; }
  constexpr bool is_entire() const noexcept { return lo == -inf() && hi == inf(); }
  // Upper bound of hi - lo; 0 for empty.
  T width() const noexcept { return is_empty() ? T(0) : detail::up_sum(hi - lo); }
  // A finite point inside a non-empty interval (0 for entire and for empty).
  constexpr T mid() const noexcept {
    constexpr T mx = std::numeric_limits<T>::max();
    if (is_empty() || (lo == -inf() && hi == inf())) return T(0);
    if (lo == -inf()) return -mx;
    if (hi == inf()) return mx;
    const T m = lo * T(0.5) + hi * T(0.5);  // no overflow, unlike (lo + hi) / 2
    return m < lo ? lo : (m > hi ? hi : m);
  }
  // Largest and smallest magnitude.
  constexpr T mag() const noexcept { return detail::fmax2(-lo, hi); }
  constexpr T mig() const noexcept { return lo >= T(0) ? lo : (hi <= T(0) ? -hi : T(0)); }
};

using Intervald = Interval<double>;
using Intervalf = Interval<float>;

template <class T> constexpr bool operator==(Interval<T> a, Interval<T> b) noexcept {
  return (a.is_empty() && b.is_empty()) || (a.lo == b.lo && a.hi == b.hi);
}
template <class T> constexpr bool operator!=(Interval<T> a, Interval<T> b) noexcept { return !(a == b); }
// Set inclusion a <= b.
template <class T> constexpr bool subset(Interval<T> a, Interval<T> b) noexcept {
  return a.is_empty() || (b.lo <= a.lo && a.hi <= b.hi);
}

namespace detail {
// Bound product/quotient with the IEEE 1788 rule 0 * inf = 0 (likewise the
// inf / inf corner, whose limits the other corners already cover).
template <class T> inline T nz(T p) noexcept { return p == p ? p : T(0); }
template <class T> inline T min4(T a, T b, T c, T d) noexcept { return fmin2(fmin2(a, b), fmin2(c, d)); }
template <class T> inline T max4(T a, T b, T c, T d) noexcept { return fmax2(fmax2(a, b), fmax2(c, d)); }
}  // namespace detail

template <class T> inline Interval<T> neg(Interval<T> x) noexcept {
  return x.is_empty() ? x : Interval<T>{-x.hi, -x.lo};
}
template <class T> inline Interval<T> add(Interval<T> x, Interval<T> y) noexcept {
  if (x.is_empty() || y.is_empty()) return Interval<T>::empty();
  return {detail::down_sum(x.lo + y.lo), detail::up_sum(x.hi + y.hi)};
}
template <class T> inline Interval<T> sub(Interval<T> x, Interval<T> y) noexcept {
  if (x.is_empty() || y.is_empty()) return Interval<T>::empty();
  return {detail::down_sum(x.lo - y.hi), detail::up_sum(x.hi - y.lo)};
}

template <class T> inline Interval<T> mul(Interval<T> x, Interval<T> y) noexcept {
  using detail::nz;
  if (x.is_empty() || y.is_empty()) return Interval<T>::empty();
  const T a = nz(x.lo * y.lo), b = nz(x.lo * y.hi), c = nz(x.hi * y.lo), d = nz(x.hi * y.hi);
  T lo = next_down(detail::min4(a, b, c, d));
  T hi = next_up(detail::max4(a, b, c, d));
  // Sign-definite operands give a sign-definite product (a zero operand, both
  // signs): keeps 0 bounds tight.
  const bool xp = x.lo >= T(0), xn = x.hi <= T(0), yp = y.lo >= T(0), yn = y.hi <= T(0);
  const bool zero = (xp && xn) || (yp && yn);
  if ((xp && yp) || (xn && yn) || zero) lo = detail::fmax2(lo, T(0));
  if ((xp && yn) || (xn && yp) || zero) hi = detail::fmin2(hi, T(0));
  return {lo, hi};
}

// Set-based division (IEEE 1788): points y = 0 are dropped, so X / [0,0] is
// empty and a divisor with 0 on its boundary gives a half-line.
template <class T> inline Interval<T> div(Interval<T> x, Interval<T> y) noexcept {
  using detail::nz;
  using I = Interval<T>;
  constexpr T z = T(0), inf = I::inf();
  if (x.is_empty() || y.is_empty() || (y.lo == z && y.hi == z)) return I::empty();
  if (y.lo > z || y.hi < z) {
    const T a = nz(x.lo / y.lo), b = nz(x.lo / y.hi), c = nz(x.hi / y.lo), d = nz(x.hi / y.hi);
    T lo = next_down(detail::min4(a, b, c, d));
    T hi = next_up(detail::max4(a, b, c, d));
    if ((x.lo >= z && y.lo > z) || (x.hi <= z && y.hi < z)) lo = detail::fmax2(lo, z);
    if ((x.lo >= z && y.hi < z) || (x.hi <= z && y.lo > z)) hi = detail::fmin2(hi, z);
    return {lo, hi};
  }
  if (x.lo == z && x.hi == z) return {z, z};
  if (y.lo < z && y.hi > z) return I::entire();
  if (y.lo == z) {  // y in (0, y.hi]
    if (x.lo >= z) return {detail::fmax2(next_down(x.lo / y.hi), z), inf};
    if (x.hi <= z) return {-inf, detail::fmin2(next_up(x.hi / y.hi), z)};
    return I::entire();
  }
  // y in [y.lo, 0)
  if (x.lo >= z) return {-inf, detail::fmin2(next_up(x.lo / y.lo), z)};
  if (x.hi <= z) return {detail::fmax2(next_down(x.hi / y.lo), z), inf};
  return I::entire();
}

template <class T> inline Interval<T> recip(Interval<T> x) noexcept { return div(Interval<T>::point(T(1)), x); }

template <class T> inline Interval<T> sqr(Interval<T> x) noexcept {
  if (x.is_empty()) return x;
  const T m = x.mig(), M = x.mag();
  return {detail::fmax2(next_down(m * m), T(0)), next_up(M * M)};
}

template <class T> inline Interval<T> sqrt(Interval<T> x) noexcept {
  if (x.is_empty() || x.hi < T(0)) return Interval<T>::empty();
  const T l = detail::fmax2(x.lo, T(0));
  return {detail::fmax2(next_down(std::sqrt(l)), T(0)), next_up(std::sqrt(x.hi))};
}

template <class T> inline Interval<T> operator+(Interval<T> a, Interval<T> b) noexcept { return add(a, b); }
template <class T> inline Interval<T> operator-(Interval<T> a, Interval<T> b) noexcept { return sub(a, b); }
template <class T> inline Interval<T> operator*(Interval<T> a, Interval<T> b) noexcept { return mul(a, b); }
template <class T> inline Interval<T> operator/(Interval<T> a, Interval<T> b) noexcept { return div(a, b); }
template <class T> inline Interval<T> operator-(Interval<T> a) noexcept { return neg(a); }
template <class T> inline Interval<T>& operator+=(Interval<T>& a, Interval<T> b) noexcept { return a = add(a, b); }
template <class T> inline Interval<T>& operator-=(Interval<T>& a, Interval<T> b) noexcept { return a = sub(a, b); }
template <class T> inline Interval<T>& operator*=(Interval<T>& a, Interval<T> b) noexcept { return a = mul(a, b); }
template <class T> inline Interval<T>& operator/=(Interval<T>& a, Interval<T> b) noexcept { return a = div(a, b); }

}  // namespace csg::ia
