// 8 double lanes beside simd_lanes.hpp's 8 float lanes, for the Interval8f
// functions whose scalar Intervalf code computes in double and narrows
// outward (pown): AVX2 holds them as two __m256d (lanes 0-3, 4-7), the
// portable backend as an array. Same semantics as the scalar double code of
// fp.hpp (fmin2/fmax2 operand order, step by keys), lane by lane.
#pragma once

#include "csg/interval/poly_ops.hpp"
#include "csg/interval/simd_lanes.hpp"

namespace csg::ia::lanes {
inline namespace CSG_IA_SIMD_ABI {

constexpr double kInfD = std::numeric_limits<double>::infinity();

#if CSG_IA_SIMD_AVX2

struct D8 {
  __m256d a, b;
};
struct DM8 {
  __m256d a, b;  // all-ones or all-zeros per lane
};

#define CSG_IA_D8_MAP2(f) {f(x.a, y.a), f(x.b, y.b)}
inline D8 set1d(double v) noexcept { return {_mm256_set1_pd(v), _mm256_set1_pd(v)}; }
inline D8 widen(F8 x) noexcept {
  return {_mm256_cvtps_pd(_mm256_castps256_ps128(x.v)), _mm256_cvtps_pd(_mm256_extractf128_ps(x.v, 1))};
}
// Round to nearest, as static_cast<float> (the default MXCSR rounding).
inline F8 narrow_nearest(D8 x) noexcept { return {_mm256_set_m128(_mm256_cvtpd_ps(x.b), _mm256_cvtpd_ps(x.a))}; }
inline M8 narrow_mask(DM8 m) noexcept {
  const __m256i even = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);  // the low half of each 64-bit lane
  const __m256i a = _mm256_permutevar8x32_epi32(_mm256_castpd_si256(m.a), even);
  const __m256i b = _mm256_permutevar8x32_epi32(_mm256_castpd_si256(m.b), even);
  return {_mm256_castsi256_ps(_mm256_permute2x128_si256(a, b, 0x20))};
}
inline D8 mul(D8 x, D8 y) noexcept { return CSG_IA_D8_MAP2(_mm256_mul_pd); }
inline D8 div(D8 x, D8 y) noexcept { return CSG_IA_D8_MAP2(_mm256_div_pd); }
inline D8 min(D8 x, D8 y) noexcept { return CSG_IA_D8_MAP2(_mm256_min_pd); }  // x < y ? x : y
inline D8 max(D8 x, D8 y) noexcept { return CSG_IA_D8_MAP2(_mm256_max_pd); }  // x > y ? x : y
inline D8 neg(D8 x) noexcept {
  const __m256d s = _mm256_set1_pd(-0.0);
  return {_mm256_xor_pd(x.a, s), _mm256_xor_pd(x.b, s)};
}
inline DM8 lt(D8 x, D8 y) noexcept {
  return {_mm256_cmp_pd(x.a, y.a, _CMP_LT_OQ), _mm256_cmp_pd(x.b, y.b, _CMP_LT_OQ)};
}
inline DM8 le(D8 x, D8 y) noexcept {
  return {_mm256_cmp_pd(x.a, y.a, _CMP_LE_OQ), _mm256_cmp_pd(x.b, y.b, _CMP_LE_OQ)};
}
inline DM8 eq(D8 x, D8 y) noexcept {
  return {_mm256_cmp_pd(x.a, y.a, _CMP_EQ_OQ), _mm256_cmp_pd(x.b, y.b, _CMP_EQ_OQ)};
}
inline DM8 operator&(DM8 x, DM8 y) noexcept { return CSG_IA_D8_MAP2(_mm256_and_pd); }
inline DM8 operator|(DM8 x, DM8 y) noexcept { return CSG_IA_D8_MAP2(_mm256_or_pd); }
inline DM8 operator~(DM8 x) noexcept {
  const __m256d ones = _mm256_castsi256_pd(_mm256_set1_epi32(-1));
  return {_mm256_xor_pd(x.a, ones), _mm256_xor_pd(x.b, ones)};
}
inline bool any(DM8 m) noexcept { return (_mm256_movemask_pd(m.a) | _mm256_movemask_pd(m.b)) != 0; }
// m ? x : y
inline D8 blend(DM8 m, D8 x, D8 y) noexcept {
  return {_mm256_blendv_pd(y.a, x.a, m.a), _mm256_blendv_pd(y.b, x.b, m.b)};
}
#undef CSG_IA_D8_MAP2

namespace detail_d {
// csg::ia::step on four doubles: AVX2 has no 64-bit arithmetic shift or
// min/max, so the sign comes from a compare and the saturation from blends.
inline __m256d step4(__m256d x, int n) noexcept {
  const __m256i zero = _mm256_setzero_si256(), mag = _mm256_set1_epi64x(0x7fffffffffffffffLL);
  const __m256i inf = _mm256_set1_epi64x(0x7ff0000000000000LL), ninf = _mm256_sub_epi64(zero, inf);
  const __m256i b = _mm256_castpd_si256(x);
  __m256i s = _mm256_cmpgt_epi64(zero, b);
  __m256i k = _mm256_sub_epi64(_mm256_xor_si256(_mm256_and_si256(b, mag), s), s);
  k = _mm256_add_epi64(k, _mm256_set1_epi64x(n));
  k = _mm256_blendv_epi8(k, inf, _mm256_cmpgt_epi64(k, inf));
  k = _mm256_blendv_epi8(k, ninf, _mm256_cmpgt_epi64(ninf, k));
  s = _mm256_cmpgt_epi64(zero, k);
  const __m256i r = _mm256_or_si256(_mm256_sub_epi64(_mm256_xor_si256(k, s), s), _mm256_andnot_si256(mag, s));
  const __m256d nan = _mm256_cmp_pd(x, x, _CMP_UNORD_Q);
  return _mm256_blendv_pd(_mm256_castsi256_pd(r), _mm256_set1_pd(n > 0 ? kInfD : -kInfD), nan);
}
}  // namespace detail_d
inline D8 step(D8 x, int n) noexcept { return {detail_d::step4(x.a, n), detail_d::step4(x.b, n)}; }

// For x >= +0 (not NaN) the key is the bit pattern, so next_up(x) and
// fmax2(next_down(x), 0) are one integer add: +1 below +inf, -1 above +0.
namespace detail_d {
inline __m256d up_nonneg4(__m256d x) noexcept {
  const __m256i b = _mm256_castpd_si256(x);
  return _mm256_castsi256_pd(_mm256_sub_epi64(b, _mm256_cmpgt_epi64(_mm256_set1_epi64x(0x7ff0000000000000LL), b)));
}
inline __m256d down_nonneg4(__m256d x) noexcept {
  const __m256i b = _mm256_castpd_si256(x);
  return _mm256_castsi256_pd(_mm256_add_epi64(b, _mm256_cmpgt_epi64(b, _mm256_setzero_si256())));
}
}  // namespace detail_d
inline D8 next_up_nonneg(D8 x) noexcept { return {detail_d::up_nonneg4(x.a), detail_d::up_nonneg4(x.b)}; }
inline D8 next_down_nonneg(D8 x) noexcept { return {detail_d::down_nonneg4(x.a), detail_d::down_nonneg4(x.b)}; }

// The rest of poly_ops.hpp's lane operations (poly_elementary.hpp's templates).
inline D8 like(D8, double c) noexcept { return set1d(c); }
inline D8 add(D8 x, D8 y) noexcept { return {_mm256_add_pd(x.a, y.a), _mm256_add_pd(x.b, y.b)}; }
inline D8 sub(D8 x, D8 y) noexcept { return {_mm256_sub_pd(x.a, y.a), _mm256_sub_pd(x.b, y.b)}; }
inline D8 abs(D8 x) noexcept {
  const __m256d s = _mm256_set1_pd(-0.0);
  return {_mm256_andnot_pd(s, x.a), _mm256_andnot_pd(s, x.b)};
}
inline D8 floor(D8 x) noexcept { return {_mm256_floor_pd(x.a), _mm256_floor_pd(x.b)}; }
inline D8 ceil(D8 x) noexcept { return {_mm256_ceil_pd(x.a), _mm256_ceil_pd(x.b)}; }
inline void store(double* p, D8 x) noexcept {
  _mm256_storeu_pd(p, x.a);
  _mm256_storeu_pd(p + 4, x.b);
}
inline D8 load_d(const double* p) noexcept { return {_mm256_loadu_pd(p), _mm256_loadu_pd(p + 4)}; }
inline void store(bool* p, DM8 m) noexcept {
  const int bits = _mm256_movemask_pd(m.a) | (_mm256_movemask_pd(m.b) << 4);
  for (int i = 0; i < kLanes; ++i) p[i] = ((bits >> i) & 1) != 0;
}
namespace detail_d {
inline __m256d pow2i4(__m256d k) noexcept {
  const __m256i t = _mm256_castpd_si256(_mm256_add_pd(k, _mm256_set1_pd(0x1.8p52)));
  const __m256i e = _mm256_add_epi64(_mm256_sub_epi64(t, _mm256_set1_epi64x(pm::bits_of(0x1.8p52))), _mm256_set1_epi64x(1023));
  return _mm256_castsi256_pd(_mm256_slli_epi64(e, 52));
}
inline void split_exponent4(__m256d x, __m256d& e, __m256d& m) noexcept {
  const __m256i b = _mm256_castpd_si256(x);
  const __m256i eb = _mm256_or_si256(_mm256_srli_epi64(b, 52), _mm256_set1_epi64x(pm::bits_of(0x1p52)));
  e = _mm256_sub_pd(_mm256_castsi256_pd(eb), _mm256_set1_pd(0x1p52 + 1023.0));
  m = _mm256_castsi256_pd(_mm256_or_si256(_mm256_and_si256(b, _mm256_set1_epi64x(0x000fffffffffffffLL)),
                                          _mm256_set1_epi64x(0x3ff0000000000000LL)));
}
}  // namespace detail_d
inline D8 pow2i(D8 k) noexcept { return {detail_d::pow2i4(k.a), detail_d::pow2i4(k.b)}; }
inline void split_exponent(D8 x, D8& e, D8& m) noexcept {
  detail_d::split_exponent4(x.a, e.a, m.a);
  detail_d::split_exponent4(x.b, e.b, m.b);
}

#else  // portable fallback: the scalar functions, lane by lane

struct D8 {
  double v[kLanes];
};
struct DM8 {
  bool v[kLanes];
};

#define CSG_IA_D8_MAP(T, expr) \
  T r;                         \
  for (int i = 0; i < kLanes; ++i) r.v[i] = (expr);  \
  return r
inline D8 set1d(double v) noexcept { CSG_IA_D8_MAP(D8, v); }
inline D8 widen(F8 x) noexcept { CSG_IA_D8_MAP(D8, static_cast<double>(x.v[i])); }
inline F8 narrow_nearest(D8 x) noexcept { CSG_IA_D8_MAP(F8, static_cast<float>(x.v[i])); }
inline M8 narrow_mask(DM8 m) noexcept { CSG_IA_D8_MAP(M8, m.v[i]); }
inline D8 mul(D8 x, D8 y) noexcept { CSG_IA_D8_MAP(D8, x.v[i] * y.v[i]); }
inline D8 div(D8 x, D8 y) noexcept { CSG_IA_D8_MAP(D8, x.v[i] / y.v[i]); }
inline D8 min(D8 x, D8 y) noexcept { CSG_IA_D8_MAP(D8, detail::fmin2(x.v[i], y.v[i])); }
inline D8 max(D8 x, D8 y) noexcept { CSG_IA_D8_MAP(D8, detail::fmax2(x.v[i], y.v[i])); }
inline D8 neg(D8 x) noexcept { CSG_IA_D8_MAP(D8, -x.v[i]); }
inline DM8 lt(D8 x, D8 y) noexcept { CSG_IA_D8_MAP(DM8, x.v[i] < y.v[i]); }
inline DM8 le(D8 x, D8 y) noexcept { CSG_IA_D8_MAP(DM8, x.v[i] <= y.v[i]); }
inline DM8 eq(D8 x, D8 y) noexcept { CSG_IA_D8_MAP(DM8, x.v[i] == y.v[i]); }
inline DM8 operator&(DM8 x, DM8 y) noexcept { CSG_IA_D8_MAP(DM8, x.v[i] && y.v[i]); }
inline DM8 operator|(DM8 x, DM8 y) noexcept { CSG_IA_D8_MAP(DM8, x.v[i] || y.v[i]); }
inline DM8 operator~(DM8 x) noexcept { CSG_IA_D8_MAP(DM8, !x.v[i]); }
inline bool any(DM8 m) noexcept {
  bool r = false;
  for (int i = 0; i < kLanes; ++i) r = r || m.v[i];
  return r;
}
inline D8 blend(DM8 m, D8 x, D8 y) noexcept { CSG_IA_D8_MAP(D8, m.v[i] ? x.v[i] : y.v[i]); }
inline D8 step(D8 x, int n) noexcept { CSG_IA_D8_MAP(D8, csg::ia::step(x.v[i], n)); }
inline D8 next_up_nonneg(D8 x) noexcept { CSG_IA_D8_MAP(D8, csg::ia::next_up(x.v[i])); }
inline D8 next_down_nonneg(D8 x) noexcept { CSG_IA_D8_MAP(D8, detail::fmax2(csg::ia::next_down(x.v[i]), 0.0)); }
inline D8 like(D8, double c) noexcept { CSG_IA_D8_MAP(D8, c); }
inline D8 add(D8 x, D8 y) noexcept { CSG_IA_D8_MAP(D8, x.v[i] + y.v[i]); }
inline D8 sub(D8 x, D8 y) noexcept { CSG_IA_D8_MAP(D8, x.v[i] - y.v[i]); }
inline D8 abs(D8 x) noexcept { CSG_IA_D8_MAP(D8, pm::abs(x.v[i])); }
inline D8 floor(D8 x) noexcept { CSG_IA_D8_MAP(D8, pm::floor(x.v[i])); }
inline D8 ceil(D8 x) noexcept { CSG_IA_D8_MAP(D8, pm::ceil(x.v[i])); }
inline D8 load_d(const double* p) noexcept { CSG_IA_D8_MAP(D8, p[i]); }
inline D8 pow2i(D8 k) noexcept { CSG_IA_D8_MAP(D8, pm::pow2i(k.v[i])); }
inline void store(double* p, D8 x) noexcept {
  for (int i = 0; i < kLanes; ++i) p[i] = x.v[i];
}
inline void store(bool* p, DM8 m) noexcept {
  for (int i = 0; i < kLanes; ++i) p[i] = m.v[i];
}
inline void split_exponent(D8 x, D8& e, D8& m) noexcept {
  for (int i = 0; i < kLanes; ++i) pm::split_exponent(x.v[i], e.v[i], m.v[i]);
}
#undef CSG_IA_D8_MAP

#endif

inline DM8 gt(D8 x, D8 y) noexcept { return lt(y, x); }
inline DM8 ge(D8 x, D8 y) noexcept { return le(y, x); }
inline D8 next_up(D8 x) noexcept { return step(x, 1); }
inline D8 next_down(D8 x) noexcept { return step(x, -1); }

// float_down / float_up of fp.hpp: round to nearest, then one float step
// where the rounding went the wrong way.
inline F8 float_down(D8 d) noexcept {
  const F8 f = narrow_nearest(d);
  return blend(narrow_mask(gt(widen(f), d)), next_down(f), f);
}
inline F8 float_up(D8 d) noexcept {
  const F8 f = narrow_nearest(d);
  return blend(narrow_mask(lt(widen(f), d)), next_up(f), f);
}

}  // namespace CSG_IA_SIMD_ABI
}  // namespace csg::ia::lanes
