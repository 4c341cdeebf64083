// Shared helpers for the interval tests: deterministic random intervals biased
// toward the hard cases, points inside them, and bit-level comparisons.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "csg/interval.hpp"

namespace ia_test {

using csg::ia::Interval;

template <class T> struct Wider;
template <> struct Wider<double> { using type = long double; };  // 80-bit on x86-64
template <> struct Wider<float> { using type = double; };
template <class T> using WiderT = typename Wider<T>::type;

template <class T> bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
template <class T> bool same_bits(Interval<T> a, Interval<T> b) {
  return same_bits(a.lo, b.lo) && same_bits(a.hi, b.hi);
}
template <class T> std::string str(Interval<T> x) {
  if (x.is_empty()) return "empty";
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%a, %a]", static_cast<double>(x.lo), static_cast<double>(x.hi));
  return buf;
}

template <class T> class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}

  double uni() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  // A finite or infinite value from one of several hard regions.
  T value() {
    using L = std::numeric_limits<T>;
    const T sgn = pick(2) != 0 ? T(1) : T(-1);
    switch (pick(12)) {
      case 0: return sgn * static_cast<T>(std::ldexp(uni(), -pick(40)));  // near zero
      case 1:
      case 2: return sgn * static_cast<T>(std::ldexp(0.5 + 1.5 * uni(), pick(21) - 10));
      case 3: return csg::ia::step(sgn * static_cast<T>(std::ldexp(1.0, pick(41) - 20)), pick(7) - 3);  // near 2^k
      case 4: return sgn * static_cast<T>(static_cast<double>(L::max()) * (0.5 + 0.5 * uni()));   // near overflow
      case 5: return csg::ia::step(sgn * L::max(), -pick(4));
      case 6: return sgn * L::denorm_min() * static_cast<T>(pick(1000));  // subnormal
      case 7: return sgn * L::min() * static_cast<T>(uni() * 4.0);
      case 8: return pick(2) != 0 ? T(0) : -T(0);
      case 9: return static_cast<T>(pick(41) - 20);  // small integers
      case 10: return pick(16) == 0 ? sgn * L::infinity() : sgn * static_cast<T>(uni() * 10.0);
      default: return sgn * static_cast<T>(std::ldexp(uni(), pick(120) - 60));
    }
  }

  // Mixed-sign, point, narrow and wide intervals (never empty).
  Interval<T> interval() {
    const T a = value();
    switch (pick(5)) {
      case 0: return Interval<T>::point(a);
      case 1: {  // narrow: a few ulps
        const T b = csg::ia::step(a, pick(64) + 1);
        return Interval<T>::of(a, b);
      }
      case 2: {  // mixed sign around zero
        const T m = std::fabs(a), n = std::fabs(value());
        return Interval<T>::of(-m, n);
      }
      default: {
        const T b = value();
        return a <= b ? Interval<T>::of(a, b) : Interval<T>::of(b, a);
      }
    }
  }

  // Points of x: both finite bounds, zero if inside, random interior points.
  std::vector<T> points(Interval<T> x, int n_inner = 3) {
    std::vector<T> p;
    using L = std::numeric_limits<T>;
    const T lo = x.lo == -L::infinity() ? -L::max() : x.lo;
    const T hi = x.hi == L::infinity() ? L::max() : x.hi;
    p.push_back(lo);
    p.push_back(hi);
    if (x.contains(T(0))) p.push_back(T(0));
    for (int i = 0; i < n_inner; ++i) {
      const double t = uni();
      double v = static_cast<double>(lo) * (1.0 - t) + static_cast<double>(hi) * t;
      if (!std::isfinite(v)) v = t < 0.5 ? static_cast<double>(lo) : static_cast<double>(hi);
      T tv = static_cast<T>(v);
      if (tv < lo) tv = lo;
      if (tv > hi) tv = hi;
      p.push_back(tv == T(0) ? T(0) : tv);  // the reals have one zero
      // also a point a few ulps from a bound
      p.push_back(i == 0 ? csg::ia::detail::fmin2(csg::ia::step(lo, pick(4) + 1), hi)
                         : csg::ia::detail::fmax2(csg::ia::step(hi, -(pick(4) + 1)), lo));
    }
    if (x.lo == -L::infinity()) p.push_back(-L::infinity());
    if (x.hi == L::infinity()) p.push_back(L::infinity());
    return p;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace ia_test
