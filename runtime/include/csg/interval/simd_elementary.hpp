// The elementary functions of Interval8f. exp, log, sin, cos are
// poly_elementary.hpp's templates on 8 double lanes, the code Intervalf runs
// on one (so bit-equal); pown is 8-lane code (simd_pown.hpp); the other
// libm-based ones (tan cbrt pow atan2 ...) are the scalar Intervalf code per
// lane (see csg/interval_simd.hpp).
#pragma once

#include "csg/interval/elementary.hpp"
#include "csg/interval/simd_core.hpp"
#include "csg/interval/simd_lanes_double.hpp"
#include "csg/interval/simd_pown.hpp"

namespace csg::ia {
inline namespace CSG_IA_SIMD_ABI {  // see simd_lanes.hpp

namespace detail8 {
// The outward float rounding of a pm result; an empty x stays as it is.
inline Interval8f narrow_pm(Interval8f x, M8 empty, pm::Pair<lanes::D8> r) noexcept {
  return keep_empty(x, with_empty(empty, lanes::float_down(r.lo), lanes::float_up(r.hi)));
}
// sincos_iv's lanes beyond its reduction: elementary.hpp's libm path, lane by lane.
inline void sincos_libm8(lanes::D8 lo, lanes::D8 hi, lanes::DM8 use, int phase, lanes::D8& rlo, lanes::D8& rhi) noexcept {
  double l[lanes::kLanes], h[lanes::kLanes], ol[lanes::kLanes], oh[lanes::kLanes];
  bool u[lanes::kLanes];
  lanes::store(l, lo), lanes::store(h, hi), lanes::store(ol, rlo), lanes::store(oh, rhi), lanes::store(u, use);
  for (int i = 0; i < lanes::kLanes; ++i) detail::sincos_libm(l[i], h[i], pm::M1{u[i]}, phase, ol[i], oh[i]);
  rlo = lanes::load_d(ol), rhi = lanes::load_d(oh);
}
inline Interval8f sincos8(Interval8f x, int phase) noexcept {
  const auto libm = [phase](lanes::D8 lo, lanes::D8 hi, lanes::DM8 use, lanes::D8& rlo, lanes::D8& rhi) {
    sincos_libm8(lo, hi, use, phase, rlo, rhi);
  };
  return narrow_pm(x, ~lanes::eq(zero(), zero()), pm::sincos_iv(lanes::widen(x.lo), lanes::widen(x.hi), phase, libm));
}
}  // namespace detail8

inline Interval8f exp(Interval8f x) noexcept {
  return detail8::narrow_pm(x, ~lanes::eq(detail8::zero(), detail8::zero()),
                            pm::exp_iv(lanes::widen(x.lo), lanes::widen(x.hi)));
}
inline Interval8f log(Interval8f x) noexcept {
  lanes::DM8 empty;
  const pm::Pair<lanes::D8> r = pm::log_iv(lanes::widen(x.lo), lanes::widen(x.hi), empty);
  return detail8::narrow_pm(x, lanes::narrow_mask(empty), r);
}
inline Interval8f sin(Interval8f x) noexcept { return detail8::sincos8(x, 0); }
inline Interval8f cos(Interval8f x) noexcept { return detail8::sincos8(x, 1); }
inline Interval8f tan(Interval8f x) noexcept { return detail8::map1(x, [](Intervalf v) { return tan(v); }); }
inline Interval8f cbrt(Interval8f x) noexcept { return detail8::map1(x, [](Intervalf v) { return cbrt(v); }); }
inline Interval8f asin(Interval8f x) noexcept { return detail8::map1(x, [](Intervalf v) { return asin(v); }); }
inline Interval8f acos(Interval8f x) noexcept { return detail8::map1(x, [](Intervalf v) { return acos(v); }); }
inline Interval8f atan(Interval8f x) noexcept { return detail8::map1(x, [](Intervalf v) { return atan(v); }); }
inline Interval8f sinh(Interval8f x) noexcept { return detail8::map1(x, [](Intervalf v) { return sinh(v); }); }
inline Interval8f cosh(Interval8f x) noexcept { return detail8::map1(x, [](Intervalf v) { return cosh(v); }); }
inline Interval8f tanh(Interval8f x) noexcept { return detail8::map1(x, [](Intervalf v) { return tanh(v); }); }
inline Interval8f log10(Interval8f x) noexcept { return detail8::map1(x, [](Intervalf v) { return log10(v); }); }
inline Interval8f pow(Interval8f x, Interval8f y) noexcept {
  return detail8::map2(x, y, [](Intervalf a, Intervalf b) { return pow(a, b); });
}
inline Interval8f atan2(Interval8f y, Interval8f x) noexcept {
  return detail8::map2(y, x, [](Intervalf a, Intervalf b) { return atan2(a, b); });
}

}  // namespace CSG_IA_SIMD_ABI
}  // namespace csg::ia
