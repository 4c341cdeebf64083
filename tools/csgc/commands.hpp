#pragma once
// The csgc subcommands. Each registers its options on the CLI11 app and runs
// with them; a run returns the process exit code.
#include <CLI/CLI.hpp>
#include <functional>

namespace csg::cli {

enum ExitCode : int { kOk = 0, kUserError = 1, kUsageError = 2, kInternalError = 3 };

using Runner = std::function<int()>;

Runner add_check_command(CLI::App& app);
Runner add_compile_command(CLI::App& app);
Runner add_eval_command(CLI::App& app);
Runner add_render_command(CLI::App& app);
Runner add_bench_command(CLI::App& app);
Runner add_build_command(CLI::App& app);
Runner add_mesh_command(CLI::App& app);
Runner add_view_command(CLI::App& app);

}  // namespace csg::cli
