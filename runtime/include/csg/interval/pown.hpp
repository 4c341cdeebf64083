// pown(X, n) for integer n: square-and-multiply chains in double, stepped
// outward, narrowed outward for float (docs/interval.md, "pown"). Apart from
// elementary.hpp so that kernels whose scene uses only pown include no libm
// code.
#pragma once

#include <cmath>
#include <type_traits>

#include "csg/interval/core.hpp"

namespace csg::ia {
namespace detail {

// Interval<T> from rigorous double bounds.
template <class T> inline Interval<T> narrow(double lo, double hi) noexcept {
  if constexpr (std::is_same_v<T, double>) {
    return {lo, hi};
  } else {
    return {float_down(lo), float_up(hi)};
  }
}
template <class T> inline Interval<T> narrow(Intervald x) noexcept {
  return x.is_empty() ? Interval<T>::empty() : narrow<T>(x.lo, x.hi);
}
// Enclosure [lo, hi] of x^n for x >= 0, n >= 1: square-and-multiply with each
// product rounded to nearest and then stepped outward, so each chain is a
// rigorous one-sided bound (relative error about (n-1) ulps, no dependency
// problem). Overflow saturates at +inf / max, underflow at 0 / denorm_min.
inline double pow_chain(double x, unsigned long n, bool up) noexcept {
  if (x == 0.0 || x == 1.0 || std::isinf(x)) return x;  // exact
  double acc = 1.0, base = x;
  bool have = false;
  for (;;) {
    if (n & 1UL) {
      if (!have) {
        acc = base;
        have = true;
      } else {
        acc = up ? next_up(acc * base) : fmax2(next_down(acc * base), 0.0);
      }
    }
    n >>= 1;
    if (n == 0) return acc;
    base = up ? next_up(base * base) : fmax2(next_down(base * base), 0.0);
  }
}

inline Intervald pown_pos(Intervald x, unsigned long n) noexcept {
  const bool odd = (n & 1UL) != 0;
  if (x.lo >= 0.0) return {pow_chain(x.lo, n, false), pow_chain(x.hi, n, true)};
  if (x.hi <= 0.0) {
    if (odd) return {-pow_chain(-x.lo, n, true), -pow_chain(-x.hi, n, false)};
    return {pow_chain(-x.hi, n, false), pow_chain(-x.lo, n, true)};
  }
  if (odd) return {-pow_chain(-x.lo, n, true), pow_chain(x.hi, n, true)};
  return {0.0, pow_chain(x.mag(), n, true)};
}

}  // namespace detail

// x^n for integer n; pown(X, 0) = [1, 1] (also for X holding 0).
template <class T> inline Interval<T> pown(Interval<T> x, long n) noexcept {
  if (x.is_empty()) return x;
  if (n == 0) return {T(1), T(1)};
  if (n == 1) return x;
  const Intervald xd{static_cast<double>(x.lo), static_cast<double>(x.hi)};
  const unsigned long m = n < 0 ? 0UL - static_cast<unsigned long>(n) : static_cast<unsigned long>(n);
  const Intervald p = detail::pown_pos(xd, m);
  return detail::narrow<T>(n > 0 ? p : recip(p));
}

}  // namespace csg::ia
