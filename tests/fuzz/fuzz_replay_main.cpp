// Runs the fuzz entry point over the files named on the command line (the
// corpus, tests/malformed), so any compiler can replay them without libFuzzer.
// Each input gets CSG_REPLAY_CPU_LIMIT_S seconds of CPU time (tests/CMakeLists.txt
// sets it, larger under the sanitizers; CPU, not wall time: a loaded machine
// must not fail it).
#include <cstdint>
#include <ctime>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "compiler/support/internal_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

#ifndef CSG_REPLAY_CPU_LIMIT_S
#define CSG_REPLAY_CPU_LIMIT_S 2.0
#endif

int main(int argc, char** argv) {
  int failures = 0;
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::cerr << argv[i] << ": cannot open\n";
      ++failures;
      continue;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    std::string bytes = std::move(ss).str();
    const std::clock_t t0 = std::clock();
    try {
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const csg::InternalError& e) {
      std::cerr << argv[i] << ": internal error: " << e.what() << '\n';
      ++failures;
      continue;
    } catch (const std::exception& e) {
      std::cerr << argv[i] << ": check failed: " << e.what() << '\n';
      ++failures;
      continue;
    }
    const double secs = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    if (secs > CSG_REPLAY_CPU_LIMIT_S) {
      std::cerr << argv[i] << ": too slow (" << secs << " s of CPU time, limit " << CSG_REPLAY_CPU_LIMIT_S << " s)\n";
      ++failures;
    }
  }
  std::cout << (argc - 1) << " inputs, " << failures << " failures\n";
  return failures == 0 ? 0 : 1;
}
