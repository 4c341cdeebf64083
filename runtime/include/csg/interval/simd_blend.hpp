// The monotone blends (blend.hpp) on eight float intervals, lane by lane
// through the scalar code (bit-equal to Intervalf by construction).
#pragma once

#include "csg/interval/blend.hpp"
#include "csg/interval/simd_core.hpp"

namespace csg::ia {
inline namespace CSG_IA_SIMD_ABI {  // see simd_lanes.hpp

inline Interval8f r_union(Interval8f a, Interval8f b, Interval8f alpha) noexcept {
  Interval8f r = a;
  for (int l = 0; l < lanes::kLanes; ++l) r.set_lane(l, r_union(a.lane(l), b.lane(l), alpha.lane(l)));
  return r;
}
inline Interval8f smooth_union(Interval8f a, Interval8f b, Interval8f k) noexcept {
  Interval8f r = a;
  for (int l = 0; l < lanes::kLanes; ++l) r.set_lane(l, smooth_union(a.lane(l), b.lane(l), k.lane(l)));
  return r;
}

}  // namespace CSG_IA_SIMD_ABI
}  // namespace csg::ia
