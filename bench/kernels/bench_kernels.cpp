// Points and boxes per second on each scene given: the interpreter in double
// against the scene's kernel (built by the system compiler through csgc
// build's cache, as `csgc build` would, and loaded with render::Kernel):
// scalar double and float, and the 8-lane float entry points (points_f,
// box8_f). Every rate is per CPU second of the measuring thread, measured
// in one process, scene after scene, on the same inputs: 4096 points in the
// bounds; 1024 boxes, 16 regions of 1/8 of the bounds with 64 boxes of 1/64
// in each (as bench/eval). The compiler's
// time per kernel is reported apart (a fresh cache unless --cache DIR is
// given: then a cached kernel shows "cached"). A markdown table on stdout.
// Usage: bench_kernels [--seconds S] [--cache DIR] FILE.csg...
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "compiler/ir/interpreter.hpp"
#include "compiler/kernel_build/scene_kernel.hpp"
#include "csg/interval.hpp"
#include "runtime/render/kernel/kernel_loader.hpp"

namespace {

using namespace csg;
using Clock = std::chrono::steady_clock;
using Id = ia::Interval<double>;
using If = ia::Interval<float>;

constexpr std::size_t kPoints = 4096, kRegions = 16, kPerRegion = 64, kBoxes = kRegions * kPerRegion;

struct Inputs {
  std::vector<double> x, y, z;   // points
  std::vector<float> xf, yf, zf;  // the same, rounded to float
  std::vector<Id> bx, by, bz;     // boxes
  std::vector<float> lo[3], hi[3];  // the boxes in float, outward, structure of arrays
};

Inputs make_inputs(const ir::Function& fn) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0, 1);
  Inputs in;
  for (std::size_t i = 0; i < kPoints; ++i) {
    double p[3];
    for (int a = 0; a < 3; ++a) p[a] = fn.bounds_lo[a] + unit(rng) * (fn.bounds_hi[a] - fn.bounds_lo[a]);
    in.x.push_back(p[0]), in.y.push_back(p[1]), in.z.push_back(p[2]);
    in.xf.push_back(static_cast<float>(p[0])), in.yf.push_back(static_cast<float>(p[1]));
    in.zf.push_back(static_cast<float>(p[2]));
  }
  std::vector<Id>* box[3] = {&in.bx, &in.by, &in.bz};
  for (std::size_t r = 0; r < kRegions; ++r) {
    double rlo[3], rhi[3];
    for (int a = 0; a < 3; ++a) {
      const double e = fn.bounds_hi[a] - fn.bounds_lo[a];
      rlo[a] = fn.bounds_lo[a] + unit(rng) * e * 7 / 8;
      rhi[a] = rlo[a] + e / 8;
    }
    for (std::size_t i = 0; i < kPerRegion; ++i)
      for (int a = 0; a < 3; ++a) {
        const double e = (rhi[a] - rlo[a]) / 8, lo = rlo[a] + unit(rng) * 7 * e;
        box[a]->push_back(Id::of(lo, lo + e));
        in.lo[a].push_back(ia::float_down(lo));
        in.hi[a].push_back(ia::float_up(lo + e));
      }
  }
  return in;
}

// This thread's CPU seconds: on a loaded machine (the shared CI one runs at
// load 10-20) wall-clock rates mostly measure the scheduler's share.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Items per CPU second of `pass` (one pass handles `items`), repeated for at least `seconds` of CPU time.
template <class F> double rate(double seconds, std::size_t items, F&& pass) {
  pass();  // warm up
  std::size_t done = 0;
  const double t0 = thread_cpu_seconds();
  double elapsed = 0;
  do {
    pass();
    done += items;
    elapsed = thread_cpu_seconds() - t0;
  } while (elapsed < seconds);
  return static_cast<double>(done) / elapsed;
}

volatile double g_sink = 0;  // keeps the results alive

std::string mega(double r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", r / 1e6);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 0.3;
  std::string cache;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc) seconds = std::atof(argv[++i]);
    else if (a == "--cache" && i + 1 < argc) cache = argv[++i];
    else files.push_back(a);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: bench_kernels [--seconds S] [--cache DIR] FILE.csg...\n");
    return 2;
  }
  const bool fresh = cache.empty();
  if (fresh) cache = (std::filesystem::temp_directory_path() / ("bench_kernels_" + std::to_string(::getpid()))).string();
  const kbuild::Toolchain tc = kbuild::find_toolchain();
  std::printf("Rates in millions per CPU second; `8f / interp` is the 8-lane kernel's box rate over the interpreter's.\n\n"
              "| scene | compile s | pts interp d | pts kernel d | pts kernel f | pts kernel 8f | boxes interp d |"
              " boxes kernel d | boxes kernel f | boxes kernel 8f | 8f / interp |\n"
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& file : files) {
    auto c = driver::compile_file(file, {});
    const ir::Function* fn = c->ok() ? driver::select_scene(*c, "") : nullptr;
    if (fn == nullptr) {
      c->diags.print(std::cerr);
      return 1;
    }
    const auto t0 = Clock::now();
    const kbuild::CachedKernel built =
        kbuild::build_cached(kbuild::scene_source(*c->module, *fn, ""), kbuild::OutputKind::SharedObject, tc, cache);
    const double compile_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const auto kernel = render::Kernel::load(built.path);
    const csg_kernel& k = kernel->descriptor();
    const std::vector<double> params = ir::default_params(*c->module);
    const double* p = params.empty() ? nullptr : params.data();
    const Inputs in = make_inputs(*fn);

    ir::PointEvaluator<double> points_interp(*fn);
    ir::BoxEvaluator<double> boxes_interp(*fn);
    std::vector<float> out_f(kPoints), lo(8), hi(8);
    double acc = 0;
    const double r_pi = rate(seconds, kPoints, [&] {
      for (std::size_t i = 0; i < kPoints; ++i) acc += points_interp.eval(in.x[i], in.y[i], in.z[i], 0, params).field;
    });
    const double r_pd = rate(seconds, kPoints, [&] {
      for (std::size_t i = 0; i < kPoints; ++i) acc += k.point_d(in.x[i], in.y[i], in.z[i], 0, p);
    });
    const double r_pf = rate(seconds, kPoints, [&] {
      for (std::size_t i = 0; i < kPoints; ++i) acc += static_cast<double>(k.point_f(in.xf[i], in.yf[i], in.zf[i], 0, p));
    });
    const double r_p8 = rate(seconds, kPoints, [&] {
      k.points_f(kPoints, in.xf.data(), in.yf.data(), in.zf.data(), 0, p, out_f.data());
      acc += static_cast<double>(out_f[kPoints / 2]);
    });
    const double r_bi = rate(seconds, kBoxes, [&] {
      for (std::size_t i = 0; i < kBoxes; ++i) acc += boxes_interp.eval(in.bx[i], in.by[i], in.bz[i], 0.0, params).lo;
    });
    const double r_bd = rate(seconds, kBoxes, [&] {
      for (std::size_t i = 0; i < kBoxes; ++i)
        acc += k.box_d({in.bx[i].lo, in.bx[i].hi}, {in.by[i].lo, in.by[i].hi}, {in.bz[i].lo, in.bz[i].hi}, 0, p).lo;
    });
    const double r_bf = rate(seconds, kBoxes, [&] {
      for (std::size_t i = 0; i < kBoxes; ++i)
        acc += static_cast<double>(k.box_f({in.lo[0][i], in.hi[0][i]}, {in.lo[1][i], in.hi[1][i]},
                                           {in.lo[2][i], in.hi[2][i]}, 0, p).lo);
    });
    const double r_b8 = rate(seconds, kBoxes, [&] {
      for (std::size_t i = 0; i < kBoxes; i += 8) {
        k.box8_f(&in.lo[0][i], &in.hi[0][i], &in.lo[1][i], &in.hi[1][i], &in.lo[2][i], &in.hi[2][i], 0, p, lo.data(),
                 hi.data());
        acc += static_cast<double>(lo[0]);
      }
    });
    g_sink = acc;
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.1fx", r_b8 / r_bi);
    char compile[32];
    std::snprintf(compile, sizeof compile, "%.2f", compile_s);
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                std::filesystem::path(file).stem().string().c_str(), built.compiled ? compile : "cached",
                mega(r_pi).c_str(), mega(r_pd).c_str(), mega(r_pf).c_str(), mega(r_p8).c_str(), mega(r_bi).c_str(),
                mega(r_bd).c_str(), mega(r_bf).c_str(), mega(r_b8).c_str(), ratio);
    std::fflush(stdout);
  }
  if (fresh) {
    std::error_code ec;
    std::filesystem::remove_all(cache, ec);
  }
  return 0;
}
