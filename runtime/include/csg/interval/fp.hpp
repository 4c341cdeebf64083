// Point helpers for outward rounding: IEEE nextUp/nextDown by bit arithmetic
// (std::nextafter is a slow libm call), multi-ulp steps, and directed
// double -> float conversion. Header-only, C++17, standard library only.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>

namespace csg::ia {
namespace detail {

template <class T> struct FpBits;
template <> struct FpBits<double> {
  using S = std::int64_t;
  static constexpr S kMag = 0x7fffffffffffffffLL;  // all but the sign bit
  static constexpr S kInf = 0x7ff0000000000000LL;  // key of +inf
};
template <> struct FpBits<float> {
  using S = std::int32_t;
  static constexpr S kMag = 0x7fffffff;
  static constexpr S kInf = 0x7f800000;
};

// Monotone integer key: sign-magnitude bits -> two's complement, so that
// consecutive floats have consecutive keys and both zeros map to 0.
template <class T> inline typename FpBits<T>::S key_of(T x) noexcept {
  using S = typename FpBits<T>::S;
  S b;
  std::memcpy(&b, &x, sizeof b);
  const S sign = b >> (sizeof(S) * 8 - 1);  // 0 or -1
  return ((b & FpBits<T>::kMag) ^ sign) - sign;
}

template <class T> inline T from_key(typename FpBits<T>::S k) noexcept {
  using S = typename FpBits<T>::S;
  const S sign = k >> (sizeof(S) * 8 - 1);
  const S b = ((k ^ sign) - sign) | (sign & ~FpBits<T>::kMag);
  T x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

}  // namespace detail

// x moved by n representable steps (n > 0 up, n < 0 down), saturating at
// +-inf. NaN goes to the outward infinity (+inf up, -inf down) so a bound
// computed as NaN still yields a valid enclosure. Zero steps from 0 (either
// sign) to +-denorm_min, exactly like IEEE 754 nextUp/nextDown.
template <class T> inline T step(T x, int n) noexcept {
  using S = typename detail::FpBits<T>::S;
  if (x != x) return n > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
  S k = detail::key_of(x) + static_cast<S>(n);
  if (k > detail::FpBits<T>::kInf) k = detail::FpBits<T>::kInf;
  if (k < -detail::FpBits<T>::kInf) k = -detail::FpBits<T>::kInf;
  return detail::from_key<T>(k);
}

template <class T> inline T next_up(T x) noexcept { return step(x, 1); }
template <class T> inline T next_down(T x) noexcept { return step(x, -1); }

// Number of representable steps from a to b (b - a in ulps); both finite or inf.
template <class T> inline long long ulp_distance(T a, T b) noexcept {
  return static_cast<long long>(detail::key_of(b)) - static_cast<long long>(detail::key_of(a));
}

// Directed conversions: the largest float <= d and the smallest float >= d.
inline float float_down(double d) noexcept {
  float f = static_cast<float>(d);
  if (static_cast<double>(f) > d) f = next_down(f);
  return f;
}
inline float float_up(double d) noexcept {
  float f = static_cast<float>(d);
  if (static_cast<double>(f) < d) f = next_up(f);
  return f;
}

// The float enclosure of [lo, hi] that flush-to-zero arithmetic (GPUs)
// keeps: a denormal bound moves outward to 0 or the smallest normal (a
// denormal pair would collapse); an infinite bound toward the inside means
// "beyond the largest float". The GLSL backend's constants and the GL
// renderer's param and time uniforms both come from here.
struct FloatBounds {
  float lo, hi;
};
inline FloatBounds flushed_float_enclosure(double lo, double hi) noexcept {
  constexpr float kMin = std::numeric_limits<float>::min(), kMax = std::numeric_limits<float>::max();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  FloatBounds r{float_down(lo), float_up(hi)};
  if (r.lo == kInf) r.lo = kMax;
  if (r.hi == -kInf) r.hi = -kMax;
  if (r.lo != 0 && r.lo < kMin && r.lo > -kMin) r.lo = r.lo > 0 ? 0.0f : -kMin;
  if (r.hi != 0 && r.hi < kMin && r.hi > -kMin) r.hi = r.hi > 0 ? kMin : 0.0f;
  return r;
}

namespace detail {
// min/max with the operand order of x86 minps/maxps (second operand on ties
// and NaN), so scalar and SIMD code pick the same signed zero.
template <class T> inline T fmin2(T a, T b) noexcept { return a < b ? a : b; }
template <class T> inline T fmax2(T a, T b) noexcept { return a > b ? a : b; }
}  // namespace detail

}  // namespace csg::ia
