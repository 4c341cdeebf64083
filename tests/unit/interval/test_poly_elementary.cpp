// poly_elementary.hpp (Intervalf's and Interval8f's exp, log, sin, cos): the
// error bounds docs/interval.md proves, checked against long double (64-bit
// significand, ~2^-11 u of resolution), and containment of the interval
// functions over wide ranges, huge sin/cos arguments included.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "csg/interval.hpp"

namespace {

namespace ia = csg::ia;
namespace pm = csg::ia::pm;
using L = long double;
constexpr L kU = 0x1p-53L;  // u: half a double ulp at 1

L rel_err(L got, L want) { return std::fabs(got - want) / std::fabs(want); }
L rel_err(double got, L want) { return rel_err(static_cast<L>(got), want); }
double to_d(float f) { return static_cast<double>(f); }

// The polynomials with their double coefficients, evaluated in long double:
// approximation and coefficient rounding, the evaluation's rounding apart.
template <std::size_t N> L horner_l(L x, const double (&c)[N]) {
  L p = static_cast<L>(c[N - 1]);
  for (std::size_t i = N - 1; i-- > 0;) p = p * x + static_cast<L>(c[i]);
  return p;
}

// The bounds used in the proof (docs/interval.md): approximation error
// relative to the function, over the reduced ranges.
constexpr L kExpR = 0.3466L, kSinCosR = 0.7854L, kLogS = 0.1716L;
constexpr L kApproxBound = 0.25L * kU;

TEST(PolyElementary, ApproximationErrorOnDenseGrids) {
  constexpr int n = 1 << 18;
  L e_exp = 0, e_sin = 0, e_cos = 0, e_log = 0;
  for (int i = -n; i <= n; ++i) {
    const L t = static_cast<L>(i) / n;
    const L r = t * kExpR;
    e_exp = std::fmax(e_exp, rel_err(horner_l(r * r, pm::kExpE) + r * horner_l(r * r, pm::kExpO), std::exp(r)));
    const L a = t * kSinCosR, z = a * a;
    if (a != 0) e_sin = std::fmax(e_sin, rel_err(a + a * z * horner_l(z, pm::kSinC), std::sin(a)));
    e_cos = std::fmax(e_cos, rel_err(1 + z * horner_l(z, pm::kCosC), std::cos(a)));
    const L s = t * kLogS, zs = s * s;
    if (s != 0) e_log = std::fmax(e_log, rel_err(2 * s + s * zs * horner_l(zs, pm::kLogC), 2 * std::atanh(s)));
  }
  std::printf("approximation error / u: exp %.4Lf sin %.4Lf cos %.4Lf log %.4Lf\n", e_exp / kU, e_sin / kU,
              e_cos / kU, e_log / kU);
  EXPECT_LE(e_exp, kApproxBound);
  EXPECT_LE(e_sin, kApproxBound);
  EXPECT_LE(e_cos, kApproxBound);
  EXPECT_LE(e_log, kApproxBound);
}

// The point functions' total error (reduction, approximation, evaluation)
// stays below the proven 8 u that kPolyRel = 16 u covers.
constexpr L kPointBound = 8 * kU;

TEST(PolyElementary, PointErrorOnRandomFloats) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> uni(0, 1);
  L e_exp = 0, e_log = 0, e_sin = 0, e_cos = 0;
  for (int i = 0; i < 400000; ++i) {
    const double xe = to_d(static_cast<float>(-110.0 + 210.0 * uni(rng)));
    e_exp = std::fmax(e_exp, rel_err(pm::exp_point(xe), std::exp(static_cast<L>(xe))));
    const double xl = to_d(static_cast<float>(std::ldexp(1.0 + uni(rng), static_cast<int>(uni(rng) * 276) - 149)));
    if (xl != 1.0) e_log = std::fmax(e_log, rel_err(pm::log_point(xl), std::log(static_cast<L>(xl))));
    const double mag = std::ldexp(1.0, static_cast<int>(uni(rng) * 40) - 20);  // 2^-20 .. 2^20
    const double xs = to_d(static_cast<float>((uni(rng) - 0.5) * 2 * mag));
    if (xs != 0) e_sin = std::fmax(e_sin, rel_err(pm::sincos_point(xs, 0), std::sin(static_cast<L>(xs))));
    e_cos = std::fmax(e_cos, rel_err(pm::sincos_point(xs, 1), std::cos(static_cast<L>(xs))));
  }
  std::printf("point error / u: exp %.3Lf log %.3Lf sin %.3Lf cos %.3Lf\n", e_exp / kU, e_log / kU, e_sin / kU,
              e_cos / kU);
  EXPECT_LE(e_exp, kPointBound);
  EXPECT_LE(e_log, kPointBound);
  EXPECT_LE(e_sin, kPointBound);
  EXPECT_LE(e_cos, kPointBound);
}

// The reduction's hard cases: the floats nearest every k pi/2 up to
// kSinCosMax (|x - k pi/2| >= 4.18e-9 among them, so the Cody-Waite
// remainder keeps its relative accuracy), through sin and cos.
TEST(PolyElementary, ReductionNearEveryMultipleOfHalfPi) {
  const L half_pi = 1.5707963267948966192313216916397514L;
  L worst = 0, dmin = 1;
  const long kmax = static_cast<long>(pm::kSinCosMax / 1.5707963267948966);
  for (long k = 1; k <= kmax; ++k) {
    const float f = static_cast<float>(k * half_pi);
    for (const float x : {ia::next_down(f), f, ia::next_up(f)}) {
      const double xd = to_d(x);
      dmin = std::fmin(dmin, std::fabs(static_cast<L>(xd) - k * half_pi));
      for (int phase = 0; phase < 2; ++phase) {
        const L want = phase == 0 ? std::sin(static_cast<L>(xd)) : std::cos(static_cast<L>(xd));
        worst = std::fmax(worst, rel_err(pm::sincos_point(xd, phase), want));
      }
    }
  }
  std::printf("near k pi/2 (k <= %ld): min |x - k pi/2| %.3Lg, worst error %.3Lf u\n", kmax, dmin, worst / kU);
  EXPECT_GE(dmin, 4.18e-9L);
  EXPECT_LE(worst, kPointBound);
}

// Interval containment: random float intervals in wide ranges, each
// function's true values (long double) at the ends and inside.
TEST(PolyElementary, IntervalsContainTheRealRange) {
  std::mt19937_64 rng(78);
  std::uniform_real_distribution<double> uni(0, 1);
  int bad = 0, checked = 0;
  for (int i = 0; i < 100000; ++i) {
    const int scale = static_cast<int>(uni(rng) * 260) - 130;  // 2^-130 .. 2^130: huge sin/cos arguments too
    const double a = std::ldexp(uni(rng) - 0.5, scale);
    const double w = i % 4 == 0 ? 0.0 : std::ldexp(uni(rng), scale - static_cast<int>(uni(rng) * 30));
    const float lo = static_cast<float>(a), hi = static_cast<float>(a + w);
    if (!(lo <= hi) || std::isinf(hi) || std::isinf(lo)) continue;
    const ia::Intervalf x{lo, hi};
    const ia::Intervalf r[4] = {ia::exp(x), ia::log(x), ia::sin(x), ia::cos(x)};
    for (int k = 0; k <= 8; ++k) {
      const L p = static_cast<L>(lo) + (static_cast<L>(hi) - static_cast<L>(lo)) * static_cast<L>(k) / 8;
      const L v[4] = {std::exp(p), p > 0 ? std::log(p) : std::numeric_limits<L>::quiet_NaN(), std::sin(p), std::cos(p)};
      for (int f = 0; f < 4; ++f) {
        if (std::isnan(v[f])) continue;
        ++checked;
        const L rlo = static_cast<L>(r[f].lo), rhi = static_cast<L>(r[f].hi);
        const bool in = (v[f] >= rlo || (std::isinf(rlo) && rlo < 0)) && (v[f] <= rhi || (std::isinf(rhi) && rhi > 0));
        if (!in && bad++ < 5)
          ADD_FAILURE() << "op " << f << " x [" << to_d(lo) << ", " << to_d(hi) << "] at " << static_cast<double>(p)
                        << ": [" << to_d(r[f].lo) << ", " << to_d(r[f].hi) << "]";
      }
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(checked, 2000000);
}

}  // namespace
