#pragma once
// The system C++ compiler as csgc build runs it (docs/kernel-abi.md,
// "Building and loading"): found from $CXX, else c++ on PATH; run by
// posix_spawn with an argument vector, never through a shell.
#include <stdexcept>
#include <string>
#include <vector>

namespace csg::kbuild {

// A problem of the user's setup (no compiler, an unwritable output): exit 1.
class BuildError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Toolchain {
  std::string cxx;       // absolute path of the compiler
  std::string ar;        // absolute path of ar (empty until an .a needs it)
  std::string identity;  // the path and `cxx --version` output: part of the cache key
};

// `name` as given ($CXX, or "c++"): a path is taken as is, a bare name is
// looked up on PATH. Empty when not found (or not executable).
std::string find_program(const std::string& name);

// $CXX (when set and non-empty), else c++ on PATH. BuildError naming what it
// looked for when there is none. Found once per process for each value of
// $CXX and PATH (a compiler replaced while csgc runs keeps its old identity).
Toolchain find_toolchain();
// $AR, else ar on PATH; BuildError when there is none.
std::string find_ar();

// Runs argv[0] with argv, stdout and stderr appended to `log_path` (or
// captured into `captured` when log_path is empty). Returns the exit status
// (-1 when it could not be started, 128 + N when killed by signal N).
int run_program(const std::vector<std::string>& argv, const std::string& log_path, std::string* captured = nullptr);

// The runtime headers the generated source includes: <dir of csgc>/../include
// when it holds csg/kernel.h (an installed csgc), else the source tree's
// runtime/include baked in at build time.
std::string runtime_include_dir();

}  // namespace csg::kbuild
