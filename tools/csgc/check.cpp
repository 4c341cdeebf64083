// csgc check FILE...: parse, typecheck and lower each file; report every error.
#include <iostream>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "tools/csgc/commands.hpp"
#include "tools/csgc/sandbox_option.hpp"

namespace csg::cli {

Runner add_check_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Check .csg files for errors (parse, types, lowering)");
  auto files = std::make_shared<std::vector<std::string>>();
  auto sandbox = std::make_shared<std::string>();
  cmd->add_option("files", *files, "The .csg (or .csgir) files")->required();
  add_sandbox_option(*cmd, *sandbox);
  return [files, sandbox] {
    int rc = kOk;
    for (const std::string& f : *files) {
      driver::CompileOptions opts;
      opts.last_stage = driver::Stage::Lower;
      opts.sandbox_dir = *sandbox;
      auto c = driver::compile_file(f, opts);
      if (!c->ok()) {
        c->diags.print(std::cerr);
        rc = kUserError;
      }
    }
    return rc;
  };
}

}  // namespace csg::cli
