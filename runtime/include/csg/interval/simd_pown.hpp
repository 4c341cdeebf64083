// pown(Interval8f, n) on 8 lanes: pown.hpp's pown (double chains of
// square-and-multiply stepped outward, recip for n < 0, outward narrowing)
// step for step in double lanes, so it equals Intervalf's pown bit for bit.
// n is the same for every lane, so every lane runs the same chain.
#pragma once

#include "csg/interval/pown.hpp"
#include "csg/interval/simd_core.hpp"
#include "csg/interval/simd_lanes_double.hpp"

namespace csg::ia {
inline namespace CSG_IA_SIMD_ABI {  // see simd_lanes.hpp

namespace detail8 {
using lanes::D8;
using lanes::DM8;

// detail::pow_chain on 8 lanes. In a lane that is used, x is >= 0, and where
// it is not 0, 1 or inf (returned exactly) it is > 0 and finite, so every
// product is >= +0 and no 0 * inf arises: the nonneg steps give the bits of
// next_up(p) and fmax2(next_down(p), 0).
inline D8 pow_chain8(D8 x, unsigned long n, bool up) noexcept {
  const D8 zero = lanes::set1d(0.0);
  const D8 one = lanes::set1d(1.0);
  const DM8 exact = lanes::eq(x, zero) | lanes::eq(x, one) | lanes::eq(x, lanes::set1d(lanes::kInfD)) |
                    lanes::eq(x, lanes::set1d(-lanes::kInfD));
  const auto rounded = [up](D8 p) { return up ? lanes::next_up_nonneg(p) : lanes::next_down_nonneg(p); };
  D8 acc = one, base = x;
  bool have = false;
  for (;;) {
    if (n & 1UL) {
      acc = have ? rounded(lanes::mul(acc, base)) : base;
      have = true;
    }
    n >>= 1;
    if (n == 0) break;
    base = rounded(lanes::mul(base, base));
  }
  return lanes::blend(exact, x, acc);
}

struct D8Interval {
  D8 lo, hi;
};

// detail::pown_pos: the case of each lane picks its chains' inputs. Only a
// lane that straddles 0 with n odd needs two upper chains.
inline D8Interval pown_pos8(D8 lo, D8 hi, unsigned long n) noexcept {
  const D8 zero = lanes::set1d(0.0);
  const bool odd = (n & 1UL) != 0;
  const DM8 pos = lanes::ge(lo, zero), negative = ~pos & lanes::le(hi, zero), straddle = ~pos & ~negative;
  const D8 nlo = lanes::neg(lo), nhi = lanes::neg(hi);
  const D8 mig = lanes::blend(pos, lo, lanes::blend(negative, nhi, zero));
  const D8 down = pow_chain8(mig, n, false);
  // upper chain of: hi (pos), -lo (negative), -lo (straddle, odd), mag (straddle, even)
  const D8 mag = lanes::blend(lanes::gt(nlo, hi), nlo, hi);
  const D8 up_in = lanes::blend(pos, hi, odd ? nlo : lanes::blend(negative, nlo, mag));
  const D8 up = pow_chain8(up_in, n, true);
  if (!odd) {  // even: [mig^n, up]; 0 for a straddling lane
    return {lanes::blend(straddle, zero, down), up};
  }
  const D8 up_hi = lanes::any(straddle) ? pow_chain8(hi, n, true) : up;  // straddle: hi from hi's chain
  const D8 plo = lanes::blend(pos, down, lanes::neg(up));
  const D8 phi = lanes::blend(pos, up, lanes::blend(negative, lanes::neg(down), up_hi));
  return {plo, phi};
}

// recip of a non-empty double interval (core.hpp's div([1, 1], p), case by
// case, blended in reverse order); `empty` marks p = [0, 0].
inline D8Interval recip8(D8Interval p, DM8& empty) noexcept {
  const D8 zero = lanes::set1d(0.0), one = lanes::set1d(1.0);
  const D8 inf = lanes::set1d(lanes::kInfD), ninf = lanes::set1d(-lanes::kInfD);
  const D8 a = lanes::div(one, p.lo), b = lanes::div(one, p.hi);
  // p.hi == 0: [-inf, 1/p.lo]
  D8 lo = ninf, hi = lanes::min(lanes::next_up(a), zero);
  // p.lo == 0: [1/p.hi, inf]
  const DM8 lo0 = lanes::eq(p.lo, zero), hi0 = lanes::eq(p.hi, zero);
  lo = lanes::blend(lo0, lanes::max(lanes::next_down(b), zero), lo);
  hi = lanes::blend(lo0, inf, hi);
  const DM8 straddle = lanes::lt(p.lo, zero) & lanes::gt(p.hi, zero);
  lo = lanes::blend(straddle, ninf, lo);
  hi = lanes::blend(straddle, inf, hi);
  const DM8 ppos = lanes::gt(p.lo, zero), pneg = lanes::lt(p.hi, zero);
  D8 dlo = lanes::next_down(lanes::min(a, b)), dhi = lanes::next_up(lanes::max(a, b));
  dlo = lanes::blend(ppos, lanes::max(dlo, zero), dlo);
  dhi = lanes::blend(pneg, lanes::min(dhi, zero), dhi);
  lo = lanes::blend(ppos | pneg, dlo, lo);
  hi = lanes::blend(ppos | pneg, dhi, hi);
  empty = lo0 & hi0;
  return {lo, hi};
}
}  // namespace detail8

inline Interval8f pown(Interval8f x, long n) noexcept {
  using namespace detail8;
  const M8 in_empty = x.is_empty();
  if (n == 1) return x;
  Interval8f r;
  if (n == 0) {
    r = Interval8f::broadcast({1.0f, 1.0f});
  } else {
    const unsigned long m = n < 0 ? 0UL - static_cast<unsigned long>(n) : static_cast<unsigned long>(n);
    D8Interval p = pown_pos8(lanes::widen(x.lo), lanes::widen(x.hi), m);
    M8 out_empty = ~lanes::eq(zero(), zero());
    if (n < 0) {
      DM8 e;
      p = recip8(p, e);
      out_empty = lanes::narrow_mask(e);
    }
    r = with_empty(out_empty, lanes::float_down(p.lo), lanes::float_up(p.hi));
  }
  return {lanes::blend(in_empty, x.lo, r.lo), lanes::blend(in_empty, x.hi, r.hi)};
}

}  // namespace CSG_IA_SIMD_ABI
}  // namespace csg::ia
