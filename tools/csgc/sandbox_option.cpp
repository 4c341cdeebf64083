#include "tools/csgc/sandbox_option.hpp"

#include <filesystem>
#include <iostream>

#include "compiler/frontend/source_reader.hpp"

namespace csg::cli {

void add_sandbox_option(CLI::App& cmd, std::string& dir) {
  cmd.add_option("--sandbox", dir,
                 "Read only files inside DIR (symlinks resolved) or the stdlib: for files from others")
      ->check(CLI::ExistingDirectory);
}

bool open_batch_file(const std::string& path, const std::string& sandbox_dir, std::ifstream& in) {
  std::filesystem::path target = path;
  if (!sandbox_dir.empty()) {
    fe::ReadError error;
    auto resolved = fe::resolve_in_sandbox(path, sandbox_dir, &error);
    std::error_code ec;
    if (resolved && !std::filesystem::is_regular_file(*resolved, ec)) {
      error.why = std::filesystem::exists(*resolved, ec) ? "it is not a regular file" : "no such file";
      resolved.reset();
    }
    if (!resolved) {
      std::cerr << "csgc: error: cannot open '" << path << "': " << error.why << "\n";
      return false;
    }
    target = *resolved;
  }
  in.open(target, std::ios::binary);
  if (!in) {
    std::cerr << "csgc: error: cannot open '" << path << "'\n";
    return false;
  }
  return true;
}

}  // namespace csg::cli
