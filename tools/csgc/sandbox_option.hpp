#pragma once
// `--sandbox DIR`, the same on every command that reads a .csg file: every
// file csgc reads must resolve inside DIR (docs/cli.md).
#include <CLI/CLI.hpp>
#include <fstream>
#include <string>

namespace csg::cli {

void add_sandbox_option(CLI::App& cmd, std::string& dir);

// Opens a --points/--boxes file; with a sandbox only a regular file inside
// it. Prints the error and returns false when it cannot.
bool open_batch_file(const std::string& path, const std::string& sandbox_dir, std::ifstream& in);

}  // namespace csg::cli
