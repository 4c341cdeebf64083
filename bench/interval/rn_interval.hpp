// Round-to-nearest interval ops for the benchmark baseline: the same
// algorithms as csg/interval.hpp with the outward steps removed (NOT sound).
#pragma once

#include <cmath>

#include "csg/interval.hpp"
#include "csg/interval_simd.hpp"

namespace rn {

namespace ia = csg::ia;
using ia::detail::fmax2;
using ia::detail::fmin2;
using ia::detail::max4;
using ia::detail::min4;
using ia::detail::nz;

template <class T> inline ia::Interval<T> add(ia::Interval<T> x, ia::Interval<T> y) {
  if (x.is_empty() || y.is_empty()) return ia::Interval<T>::empty();
  return {x.lo + y.lo, x.hi + y.hi};
}
template <class T> inline ia::Interval<T> mul(ia::Interval<T> x, ia::Interval<T> y) {
  if (x.is_empty() || y.is_empty()) return ia::Interval<T>::empty();
  const T a = nz(x.lo * y.lo), b = nz(x.lo * y.hi), c = nz(x.hi * y.lo), d = nz(x.hi * y.hi);
  return {min4(a, b, c, d), max4(a, b, c, d)};
}
template <class T> inline ia::Interval<T> div(ia::Interval<T> x, ia::Interval<T> y) {
  if (x.is_empty() || y.is_empty() || (y.lo == T(0) && y.hi == T(0))) return ia::Interval<T>::empty();
  if (!(y.lo > T(0) || y.hi < T(0))) return ia::Interval<T>::entire();  // simplified: holds 0
  const T a = nz(x.lo / y.lo), b = nz(x.lo / y.hi), c = nz(x.hi / y.lo), d = nz(x.hi / y.hi);
  return {min4(a, b, c, d), max4(a, b, c, d)};
}
template <class T> inline ia::Interval<T> sqr(ia::Interval<T> x) {
  if (x.is_empty()) return x;
  const T m = x.mig(), M = x.mag();
  return {m * m, M * M};
}
template <class T> inline ia::Interval<T> sqrt(ia::Interval<T> x) {
  if (x.is_empty() || x.hi < T(0)) return ia::Interval<T>::empty();
  return {std::sqrt(fmax2(x.lo, T(0))), std::sqrt(x.hi)};
}
template <class T> inline ia::Interval<T> exp(ia::Interval<T> x) {
  if (x.is_empty()) return x;
  return {std::exp(x.lo), std::exp(x.hi)};
}

// SIMD x8, same shapes.
namespace l = ia::lanes;
inline ia::Interval8f with_empty(l::M8 em, l::F8 lo, l::F8 hi) { return ia::detail8::with_empty(em, lo, hi); }
inline ia::Interval8f add(ia::Interval8f x, ia::Interval8f y) {
  return with_empty(x.is_empty() | y.is_empty(), l::add(x.lo, y.lo), l::add(x.hi, y.hi));
}
inline ia::Interval8f mul(ia::Interval8f x, ia::Interval8f y) {
  const l::F8 a = l::nz(l::mul(x.lo, y.lo)), b = l::nz(l::mul(x.lo, y.hi));
  const l::F8 c = l::nz(l::mul(x.hi, y.lo)), d = l::nz(l::mul(x.hi, y.hi));
  return with_empty(x.is_empty() | y.is_empty(), ia::detail8::min4(a, b, c, d), ia::detail8::max4(a, b, c, d));
}
inline ia::Interval8f div(ia::Interval8f x, ia::Interval8f y) {
  const l::F8 z = l::set1(0.0f);
  const l::F8 a = l::nz(l::div(x.lo, y.lo)), b = l::nz(l::div(x.lo, y.hi));
  const l::F8 c = l::nz(l::div(x.hi, y.lo)), d = l::nz(l::div(x.hi, y.hi));
  const l::M8 def = l::gt(y.lo, z) | l::lt(y.hi, z);
  const l::F8 lo = l::blend(def, ia::detail8::min4(a, b, c, d), l::set1(-l::kInfF));
  const l::F8 hi = l::blend(def, ia::detail8::max4(a, b, c, d), l::set1(l::kInfF));
  return with_empty(x.is_empty() | y.is_empty() | (l::eq(y.lo, z) & l::eq(y.hi, z)), lo, hi);
}
inline ia::Interval8f sqr(ia::Interval8f x) {
  const l::F8 m = ia::detail8::mig(x), M = ia::detail8::mag(x);
  return with_empty(x.is_empty(), l::mul(m, m), l::mul(M, M));
}
inline ia::Interval8f sqrt(ia::Interval8f x) {
  const l::F8 z = l::set1(0.0f);
  return with_empty(x.is_empty() | l::lt(x.hi, z), l::sqrt(l::max(x.lo, z)), l::sqrt(x.hi));
}

}  // namespace rn
