// The 8-lane part of csg/kernel_support.hpp: boxes from the ABI's arrays of
// 8 into Interval8f, lane by lane as the scalar calls read them.
#pragma once

#include <limits>

#include "csg/interval/simd_core.hpp"
#include "csg/kernel_support.hpp"

namespace csg::kernel {

using I8 = ia::Interval8f;

// Intervalf::of on 8 lanes at once (lo > hi or NaN: empty; an infinite end
// toward the inside: the largest finite), the same bits as box_f per lane
// without a scalar pass through the lanes.
inline I8 box8(const float* lo, const float* hi) noexcept {
  namespace lanes = ia::lanes;
  const lanes::F8 l = lanes::load(lo), h = lanes::load(hi);
  const lanes::F8 inf = lanes::set1(lanes::kInfF), ninf = lanes::set1(-lanes::kInfF);
  const lanes::F8 mx = lanes::set1(std::numeric_limits<float>::max()), nmx = lanes::set1(-std::numeric_limits<float>::max());
  const lanes::M8 ok = lanes::le(l, h);
  return {lanes::blend(ok, lanes::blend(lanes::eq(l, inf), mx, l), inf),
          lanes::blend(ok, lanes::blend(lanes::eq(h, ninf), nmx, h), ninf)};
}

// The segments' boxes o + [t0, t1] d, each lane as ray_axis<float>.
inline I8 ray_axis8(const float* o, const float* d, const float* t0, const float* t1) noexcept {
  float l[CSG_KERNEL_LANES], h[CSG_KERNEL_LANES];
  for (int i = 0; i < CSG_KERNEL_LANES; ++i) {
    const If r = ray_axis(o[i], d[i], t0[i], t1[i]);
    l[i] = r.lo;
    h[i] = r.hi;
  }
  return I8::load(l, h);
}

// A boolean constant in every lane.
inline ia::Tri8 tri8(bool v) noexcept {
  const ia::lanes::F8 z = ia::lanes::set1(0.0f);
  const ia::lanes::M8 all = ia::lanes::eq(z, z);
  return v ? ia::Tri8{all, ~all} : ia::Tri8{~all, all};
}

}  // namespace csg::kernel
