// What `csgc compile FILE --emit cpp` costs in process, without the process
// start (csgc used to link OSMesa and LLVM, whose loading dominated a short run):
// per file, the median over RUNS of the front end and passes
// (driver::compile_file) and of the C++ emission (backend::cpp::emit_cpp),
// as a markdown table. Usage: emit_cpp_times RUNS FILE.csg...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "compiler/backend/cpp/cpp_backend.hpp"
#include "compiler/driver/driver.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: emit_cpp_times RUNS FILE.csg...\n");
    return 2;
  }
  const int runs = std::max(1, std::atoi(argv[1]));
  std::printf("| scene | front end + passes ms | emit cpp ms | total ms | .cpp bytes |\n|---|---:|---:|---:|---:|\n");
  for (int a = 2; a < argc; ++a) {
    std::vector<double> front, emit, total;
    std::size_t bytes = 0;
    for (int r = 0; r < runs; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      auto c = csg::driver::compile_file(argv[a], csg::driver::CompileOptions{});
      const double f = ms_since(t0);
      if (!c->ok()) {
        std::fprintf(stderr, "%s: does not compile\n", argv[a]);
        return 1;
      }
      const csg::ir::Function* fn = csg::driver::select_scene(*c, "");
      if (!fn) return 1;
      const auto t1 = std::chrono::steady_clock::now();
      const csg::backend::cpp::CppSources s = csg::backend::cpp::emit_cpp(*c->module, *fn, {}, "k.hpp");
      const double e = ms_since(t1);
      bytes = s.source.size();
      front.push_back(f);
      emit.push_back(e);
      total.push_back(f + e);
    }
    std::string name = argv[a];
    name = name.substr(name.find_last_of('/') + 1);
    std::printf("| %s | %.2f | %.2f | %.2f | %zu |\n", name.c_str(), median(front), median(emit), median(total), bytes);
  }
  return 0;
}
