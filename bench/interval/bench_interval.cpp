// Throughput of each interval op: scalar double, scalar float, SIMD float x8,
// sound (csg::ia) vs round-to-nearest baseline (rn::), so the cost of
// soundness is visible. Items/s counts intervals (8 per SIMD call).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include "rn_interval.hpp"

namespace {

namespace ia = csg::ia;
constexpr std::size_t kN = 1024;  // fits in L1 with results

// Mixed-sign and positive intervals with moderate magnitudes.
template <class T> std::vector<ia::Interval<T>> inputs(unsigned seed, bool positive) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(positive ? 0.5 : -4.0, 4.0), w(0.0, 0.5);
  std::vector<ia::Interval<T>> v(kN);
  for (auto& x : v) {
    const double a = u(rng);
    x = ia::Interval<T>::of(static_cast<T>(a), static_cast<T>(a + w(rng)));
  }
  return v;
}

template <class T, class F> void run2(benchmark::State& st, F f, bool pos_y = false) {
  const auto x = inputs<T>(1, false), y = inputs<T>(2, pos_y);
  std::vector<ia::Interval<T>> r(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) r[i] = f(x[i], y[i]);
    benchmark::DoNotOptimize(r.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<long>(st.iterations()) * static_cast<long>(kN));
}

template <class F> void run8(benchmark::State& st, F f, bool pos_y = false) {
  const auto x = inputs<float>(1, false), y = inputs<float>(2, pos_y);
  std::vector<ia::Interval8f> a(kN / 8), b(kN / 8), r(kN / 8);
  for (std::size_t i = 0; i < kN / 8; ++i) {
    a[i] = b[i] = ia::Interval8f::empty();
    for (int k = 0; k < 8; ++k) {
      a[i].set_lane(k, x[i * 8 + static_cast<std::size_t>(k)]);
      b[i].set_lane(k, y[i * 8 + static_cast<std::size_t>(k)]);
    }
  }
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN / 8; ++i) r[i] = f(a[i], b[i]);
    benchmark::DoNotOptimize(r.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<long>(st.iterations()) * static_cast<long>(kN));
}

#define BENCH_OP(op, sound, plain, pos_y)                                                         \
  void op##_f64_sound(benchmark::State& s) { run2<double>(s, []([[maybe_unused]] auto x, [[maybe_unused]] auto y) { return sound; }, pos_y); } \
  void op##_f64_rn(benchmark::State& s) { run2<double>(s, []([[maybe_unused]] auto x, [[maybe_unused]] auto y) { return plain; }, pos_y); }    \
  void op##_f32_sound(benchmark::State& s) { run2<float>(s, []([[maybe_unused]] auto x, [[maybe_unused]] auto y) { return sound; }, pos_y); }  \
  void op##_f32_rn(benchmark::State& s) { run2<float>(s, []([[maybe_unused]] auto x, [[maybe_unused]] auto y) { return plain; }, pos_y); }     \
  void op##_x8_sound(benchmark::State& s) { run8(s, []([[maybe_unused]] auto x, [[maybe_unused]] auto y) { return sound; }, pos_y); }          \
  BENCHMARK(op##_f64_sound);                                                                      \
  BENCHMARK(op##_f64_rn);                                                                         \
  BENCHMARK(op##_f32_sound);                                                                      \
  BENCHMARK(op##_f32_rn);                                                                         \
  BENCHMARK(op##_x8_sound)

#define BENCH_X8_RN(op, plain, pos_y)                                                             \
  void op##_x8_rn(benchmark::State& s) { run8(s, []([[maybe_unused]] auto x, [[maybe_unused]] auto y) { return plain; }, pos_y); } \
  BENCHMARK(op##_x8_rn)

BENCH_OP(add, ia::add(x, y), rn::add(x, y), false);
BENCH_X8_RN(add, rn::add(x, y), false);
BENCH_OP(mul, ia::mul(x, y), rn::mul(x, y), false);
BENCH_X8_RN(mul, rn::mul(x, y), false);
BENCH_OP(div, ia::div(x, y), rn::div(x, y), true);
BENCH_X8_RN(div, rn::div(x, y), true);
BENCH_OP(sqr, ia::sqr(x), rn::sqr(x), false);
BENCH_X8_RN(sqr, rn::sqr(x), false);
BENCH_OP(sqrt, ia::sqrt(y), rn::sqrt(y), true);
BENCH_X8_RN(sqrt, rn::sqrt(y), true);
BENCH_OP(exp, ia::exp(x), rn::exp(x), false);

// Sound only (no baseline written): cost relative to the ops above.
#define BENCH_SOUND(op, expr, pos_y)                                                              \
  void op##_f64(benchmark::State& s) { run2<double>(s, []([[maybe_unused]] auto x, [[maybe_unused]] auto y) { return expr; }, pos_y); } \
  void op##_f32(benchmark::State& s) { run2<float>(s, []([[maybe_unused]] auto x, [[maybe_unused]] auto y) { return expr; }, pos_y); }  \
  void op##_x8(benchmark::State& s) { run8(s, []([[maybe_unused]] auto x, [[maybe_unused]] auto y) { return expr; }, pos_y); }          \
  BENCHMARK(op##_f64);                                                                            \
  BENCHMARK(op##_f32);                                                                            \
  BENCHMARK(op##_x8)

BENCH_SOUND(min, ia::min(x, y), false);
BENCH_SOUND(abs, ia::abs(x), false);
BENCH_SOUND(pown3, ia::pown(x, 3), false);
BENCH_SOUND(pown500, ia::pown(x, 500), false);
BENCH_SOUND(log, ia::log(y), true);
BENCH_SOUND(sin, ia::sin(x), false);
BENCH_SOUND(cos, ia::cos(x), false);
BENCH_SOUND(tan, ia::tan(x), false);
BENCH_SOUND(pow, ia::pow(y, x), true);
BENCH_SOUND(atan2, ia::atan2(x, y), false);
BENCH_SOUND(fract, ia::fract(x), false);

}  // namespace

BENCHMARK_MAIN();
