// csgc check FILE...: parse, typecheck and lower each file; report every error.
#include <iostream>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "tools/csgc/commands.hpp"

namespace csg::cli {

Runner add_check_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Check .csg files for errors (parse, types, lowering)");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "The .csg (or .csgir) files")->required();
  return [files] {
    int rc = kOk;
    for (const std::string& f : *files) {
      driver::CompileOptions opts;
      opts.last_stage = driver::Stage::Lower;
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
