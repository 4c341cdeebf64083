// Boxes per second: the interpreter's float boxes, the tape VM's 8-lane float
// boxes, and the VM specialized per region (the cost of specialize included),
// on every paper scene and a union of 100 spheres. The same 1024 boxes for
// all three: 16 regions of 1/8 of the bounds, 64 boxes of 1/64 in each.
// Also the time one specialize() takes. docs/performance.md has the figures.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "compiler/eval/tape_field.hpp"
#include "compiler/ir/builder.hpp"
#include "compiler/ir/interpreter.hpp"

namespace {

using namespace csg;
using IF = ia::Interval<float>;

constexpr std::size_t kRegions = 16, kPerRegion = 64;

struct Workload {
  std::vector<render::Region> regions;
  std::vector<IF> x, y, z;  // kPerRegion boxes per region, region after region
};

Workload make_workload(const ir::Function& fn) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0, 1);
  Workload w;
  for (std::size_t r = 0; r < kRegions; ++r) {
    render::Region reg{};
    for (int a = 0; a < 3; ++a) {
      const double e = fn.bounds_hi[a] - fn.bounds_lo[a];
      reg.lo[a] = fn.bounds_lo[a] + unit(rng) * e * 7 / 8;
      reg.hi[a] = reg.lo[a] + e / 8;
    }
    w.regions.push_back(reg);
    for (std::size_t i = 0; i < kPerRegion; ++i) {
      IF* out[3] = {nullptr, nullptr, nullptr};
      w.x.emplace_back(), w.y.emplace_back(), w.z.emplace_back();
      out[0] = &w.x.back(), out[1] = &w.y.back(), out[2] = &w.z.back();
      for (int a = 0; a < 3; ++a) {
        const double e = (reg.hi[a] - reg.lo[a]) / 8;
        const double lo = reg.lo[a] + unit(rng) * 7 * e;
        *out[a] = eval::enclose<float>(lo, lo + e);
      }
    }
  }
  return w;
}

struct Case {
  std::string name;
  ir::Module module;
  ir::Function fn;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(CSG_SOURCE_DIR) + "/examples/paper"))
    if (e.path().extension() == ".csg") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) {
    auto c = driver::compile_file(f, {});
    if (!c->ok()) continue;
    const ir::Function* fn = driver::select_scene(*c, "");
    if (fn) out.push_back({std::filesystem::path(f).stem().string(), *c->module, *fn});
  }
  // 100 spheres of radius 0.1 on a 5 x 5 x 4 grid in [-1, 1]^3, a chain of mins.
  Case s{"union_100_spheres", {}, {}};
  s.fn.name = "spheres";
  ir::Builder b(s.fn);
  const ir::ValueId x = b.coord(ir::Op::X), y = b.coord(ir::Op::Y), z = b.coord(ir::Op::Z);
  ir::ValueId acc = 0;
  for (int i = 0; i < 100; ++i) {
    const double c[3] = {-0.8 + 0.4 * (i % 5), -0.8 + 0.4 * ((i / 5) % 5), -0.75 + 0.5 * (i / 25)};
    const ir::ValueId d = b.op(
        ir::Op::Add,
        b.op(ir::Op::Add, b.op(ir::Op::Sqr, b.op(ir::Op::Sub, x, b.constant(c[0]))),
             b.op(ir::Op::Sqr, b.op(ir::Op::Sub, y, b.constant(c[1])))),
        b.op(ir::Op::Sqr, b.op(ir::Op::Sub, z, b.constant(c[2]))));
    const ir::ValueId sphere = b.op(ir::Op::Sub, d, b.constant(0.01));
    acc = i == 0 ? sphere : b.op(ir::Op::Min, acc, sphere);
  }
  for (int a = 0; a < 3; ++a) s.fn.bounds_lo[a] = -1, s.fn.bounds_hi[a] = 1;
  s.fn.field = s.fn.surface = acc;
  s.fn.material = b.constant(0);
  out.push_back(std::move(s));
  return out;
}

void items(benchmark::State& st) {
  st.SetItemsProcessed(static_cast<long>(st.iterations()) * static_cast<long>(kRegions * kPerRegion));
}

void interpreter(benchmark::State& st, const Case& c) {
  const Workload w = make_workload(c.fn);
  ir::BoxEvaluator<float> ev(c.fn);
  const std::vector<double> params = ir::default_params(c.module);
  std::vector<IF> out(w.x.size());
  for (auto _ : st) {
    for (std::size_t i = 0; i < w.x.size(); ++i) out[i] = ev.eval(w.x[i], w.y[i], w.z[i], IF::point(0), params);
    benchmark::DoNotOptimize(out.data());
  }
  items(st);
}

void vm8(benchmark::State& st, const Case& c) {
  const Workload w = make_workload(c.fn);
  auto f = eval::tape_field(c.module, c.fn);
  std::vector<IF> out(w.x.size());
  for (auto _ : st) {
    f->boxes(render::BoxBatch<float>{w.x, w.y, w.z}, out);
    benchmark::DoNotOptimize(out.data());
  }
  items(st);
}

// The boxes of each region on the region's specialized tape; specializing
// is timed apart (specialize/...): a renderer reuses the tape down its subdivision.
void vm8_specialized(benchmark::State& st, const Case& c) {
  const Workload w = make_workload(c.fn);
  auto f = eval::tape_field(c.module, c.fn);
  std::vector<std::unique_ptr<eval::TapeField>> spec;
  std::size_t length = 0;
  for (const render::Region& r : w.regions) {
    spec.push_back(f->specialized(r));
    length += spec.back()->tape_length();
  }
  std::vector<IF> out(w.x.size());
  for (auto _ : st) {
    for (std::size_t r = 0; r < kRegions; ++r) {
      const std::size_t at = r * kPerRegion;
      const auto part = [&](const std::vector<IF>& v) { return std::span<const IF>(v).subspan(at, kPerRegion); };
      spec[r]->boxes(render::BoxBatch<float>{part(w.x), part(w.y), part(w.z)},
                     std::span<IF>(out).subspan(at, kPerRegion));
    }
    benchmark::DoNotOptimize(out.data());
  }
  items(st);
  st.counters["tape_full"] = static_cast<double>(f->tape_length());
  st.counters["tape_spec_mean"] = static_cast<double>(length) / kRegions;
}

void specialize_only(benchmark::State& st, const Case& c) {
  const Workload w = make_workload(c.fn);
  auto f = eval::tape_field(c.module, c.fn);
  std::size_t r = 0;
  for (auto _ : st) {
    auto s = f->specialized(w.regions[r++ % kRegions]);
    benchmark::DoNotOptimize(s.get());
  }
}

}  // namespace

int main(int argc, char** argv) {
  static const std::vector<Case> all = cases();
  for (const Case& c : all) {
    benchmark::RegisterBenchmark(("interpreter/" + c.name).c_str(), [&c](benchmark::State& st) { interpreter(st, c); });
    benchmark::RegisterBenchmark(("vm8/" + c.name).c_str(), [&c](benchmark::State& st) { vm8(st, c); });
    benchmark::RegisterBenchmark(("vm8_specialized/" + c.name).c_str(),
                                 [&c](benchmark::State& st) { vm8_specialized(st, c); });
    benchmark::RegisterBenchmark(("specialize/" + c.name).c_str(),
                                 [&c](benchmark::State& st) { specialize_only(st, c); });
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
