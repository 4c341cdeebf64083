// The C++ replay (fuzz_compile_cpp_replay): the system compiler checks a
// bounded sample of the generated kernels, one translation unit per input,
// with the documented flags and -fsyntax-only -Werror. A kernel is sampled
// when it uses an op no sampled kernel used before (inputs in command-line
// order), at most kMaxSyntaxChecks in a run: the replay stays cheap and
// every op the inputs reach is compiled at least once. CSG_FUZZ_CXX names
// the compiler; a failure throws with its output.
#pragma once

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "compiler/backend/c_like/c_like_printer.hpp"
#include "compiler/backend/cpp/cpp_backend.hpp"
#include "compiler/ir/liveness.hpp"

namespace csg_fuzz {

constexpr int kMaxSyntaxChecks = 24;

// Shell-quoted for popen (the paths come from CMake and the temp directory).
inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline void syntax_check(const csg::backend::cpp::CppSources& cpp) {
  namespace fs = std::filesystem;
  static int serial = 0;
  const fs::path dir = fs::temp_directory_path() / ("csg_fuzz_cpp_" + std::to_string(::getpid()) + "_" +
                                                    std::to_string(serial++));
  fs::create_directories(dir);
  std::ofstream(dir / "kernel.hpp") << cpp.header;
  std::ofstream(dir / "kernel.cpp") << cpp.source;
  const std::string cmd = quoted(CSG_FUZZ_CXX) +
                          " -std=c++17 -fsyntax-only -mavx2 -mfma -ffp-contract=off -Wall -Wextra -Werror -I " +
                          quoted(CSG_FUZZ_RUNTIME_INCLUDE) + " " + quoted((dir / "kernel.cpp").string()) + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) throw std::runtime_error("cannot run " + std::string(CSG_FUZZ_CXX));
  std::string log;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p) != nullptr) log += buf.data();
  const int rc = ::pclose(p);
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (rc != 0) throw std::runtime_error("the C++ compiler rejects the generated kernel:\n" + log);
}

inline void maybe_syntax_check(const csg::ir::Function& scene,
                               const csg::backend::cpp::CppSources& cpp) {
  static std::vector<bool> seen(static_cast<std::size_t>(csg::ir::kOpCount), false);
  static int checks = 0;
  if (checks >= kMaxSyntaxChecks) return;
  const auto roots = scene.results();
  const std::vector<bool> ops = csg::backend::c_like::ops_used(scene, csg::ir::live_values(scene, roots));
  bool fresh = false;
  for (std::size_t i = 0; i < ops.size(); ++i)
    if (ops[i] && !seen[i]) fresh = seen[i] = true;
  if (!fresh) return;
  ++checks;
  std::printf("C++ syntax check %d of at most %d: scene %s\n", checks, kMaxSyntaxChecks, scene.name.c_str());
  syntax_check(cpp);
}

}  // namespace csg_fuzz
