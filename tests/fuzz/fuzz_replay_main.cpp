// Runs the fuzz entry point over the files named on the command line (the
// corpus, tests/malformed), so any compiler can replay them without libFuzzer.
#include <chrono>
#include <cstdint>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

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
    auto t0 = std::chrono::steady_clock::now();
    try {
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      std::cerr << argv[i] << ": internal error: " << e.what() << '\n';
      ++failures;
      continue;
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (secs > 1.0) {
      std::cerr << argv[i] << ": too slow (" << secs << " s)\n";
      ++failures;
    }
  }
  std::cout << (argc - 1) << " inputs, " << failures << " failures\n";
  return failures == 0 ? 0 : 1;
}
