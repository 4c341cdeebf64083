// The lane operations of poly_elementary.hpp's templates on one double: the
// same names and semantics as simd_lanes_double.hpp's 8 double lanes (min/max
// with minpd/maxpd's operand order, steps by integer keys), so the scalar and
// the 8-lane instantiations of one template compute the same bits.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "csg/interval/fp.hpp"

namespace csg::ia::pm {

struct M1 {  // a one-lane mask
  bool v;
};
inline M1 operator&(M1 a, M1 b) noexcept { return {a.v && b.v}; }
inline M1 operator|(M1 a, M1 b) noexcept { return {a.v || b.v}; }
inline M1 operator~(M1 a) noexcept { return {!a.v}; }
inline bool any(M1 a) noexcept { return a.v; }

inline double like(double, double c) noexcept { return c; }  // a constant in x's lane shape
inline double add(double a, double b) noexcept { return a + b; }
inline double sub(double a, double b) noexcept { return a - b; }
inline double mul(double a, double b) noexcept { return a * b; }
inline double div(double a, double b) noexcept { return a / b; }
inline double min(double a, double b) noexcept { return detail::fmin2(a, b); }
inline double max(double a, double b) noexcept { return detail::fmax2(a, b); }
inline double abs(double a) noexcept { return std::fabs(a); }
inline double floor(double a) noexcept { return std::floor(a); }
inline double ceil(double a) noexcept { return std::ceil(a); }
inline M1 lt(double a, double b) noexcept { return {a < b}; }
inline M1 le(double a, double b) noexcept { return {a <= b}; }
inline M1 eq(double a, double b) noexcept { return {a == b}; }
inline M1 gt(double a, double b) noexcept { return {a > b}; }
inline M1 ge(double a, double b) noexcept { return {a >= b}; }
inline double blend(M1 m, double a, double b) noexcept { return m.v ? a : b; }
inline double next_up(double a) noexcept { return csg::ia::next_up(a); }
inline double next_down(double a) noexcept { return csg::ia::next_down(a); }

inline std::int64_t bits_of(double a) noexcept {
  std::int64_t b;
  std::memcpy(&b, &a, sizeof b);
  return b;
}
inline double of_bits(std::int64_t b) noexcept {
  double a;
  std::memcpy(&a, &b, sizeof a);
  return a;
}
// 2^k for an integer-valued k in [-1022, 1023]: k + 1.5 * 2^52 holds k in
// its low bits (exact for |k| < 2^51), moved into the exponent field.
inline double pow2i(double k) noexcept {
  const std::int64_t magic = bits_of(0x1.8p52);
  return of_bits((bits_of(k + 0x1.8p52) - magic + 1023) << 52);
}
// x = 2^e * m, m in [1, 2), for a positive normal finite x (e exact, as a double).
inline void split_exponent(double x, double& e, double& m) noexcept {
  const std::int64_t b = bits_of(x);
  e = of_bits((b >> 52) | bits_of(0x1p52)) - (0x1p52 + 1023.0);
  m = of_bits((b & 0x000fffffffffffffLL) | 0x3ff0000000000000LL);
}

}  // namespace csg::ia::pm
