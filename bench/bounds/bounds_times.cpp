// What proving a scene's bounds costs (ir::prove_bounds, docs/bounds.md):
// per file, the median over RUNS of the proof over the scene's declared
// bounds and over the default region [-1e3, 1e3]^3 (as for a scene without
// bounds), with the box evaluations each took, as a markdown table.
// Usage: bounds_times RUNS FILE.csg...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "compiler/ir/bounds.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Timed {
  double ms;
  std::size_t evals;
};

Timed time_proof(const csg::ir::Module& m, const csg::ir::Function& fn, const csg::ir::Box3& region, int runs) {
  std::vector<double> ms;
  std::size_t evals = 0;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const csg::ir::ProvenBounds p = csg::ir::prove_bounds(m, fn, csg::ia::Interval<double>::point(0), {}, region);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    evals = p.evaluations;
  }
  return {median(ms), evals};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bounds_times RUNS FILE.csg...\n");
    return 2;
  }
  const int runs = std::max(1, std::atoi(argv[1]));
  std::printf("| scene | IR instrs | declared bounds ms | evaluations | default region ms | evaluations |\n"
              "|---|---:|---:|---:|---:|---:|\n");
  for (int a = 2; a < argc; ++a) {
    auto c = csg::driver::compile_file(argv[a], csg::driver::CompileOptions{});
    if (!c->ok()) {
      std::fprintf(stderr, "%s: does not compile\n", argv[a]);
      return 1;
    }
    const csg::ir::Function* fn = csg::driver::select_scene(*c, "");
    if (!fn) return 1;
    csg::ir::Box3 declared{};
    for (int k = 0; k < 3; ++k) {
      declared.lo[k] = fn->bounds_lo[k];
      declared.hi[k] = fn->bounds_hi[k];
    }
    const Timed d = time_proof(*c->module, *fn, declared, runs);
    const Timed w = time_proof(*c->module, *fn, csg::ir::default_bounds_region(), runs);
    std::string name = argv[a];
    name = name.substr(name.find_last_of('/') + 1);
    std::printf("| %s | %zu | %.2f | %zu | %.2f | %zu |\n", name.c_str(), fn->instrs.size(), d.ms, d.evals, w.ms,
                w.evals);
  }
  return 0;
}
