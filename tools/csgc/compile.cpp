// csgc compile FILE --emit ast|ir [-o OUT]: show what a file becomes.
#include <fstream>
#include <iostream>
#include <string>

#include "compiler/driver/driver.hpp"
#include "compiler/frontend/ast_dump.hpp"
#include "compiler/ir/printer.hpp"
#include "tools/csgc/commands.hpp"
#include "tools/csgc/output.hpp"

namespace csg::cli {
namespace {

struct CompileArgs {
  std::string file;
  std::string emit = "ir";
  std::string output;
  std::string scene;
  bool no_opt = false;
  bool dump_passes = false;
};

int run_compile(const CompileArgs& a) {
  driver::CompileOptions opts;
  if (a.emit == "ast") opts.last_stage = driver::Stage::Check;
  if (a.no_opt) opts.last_stage = driver::Stage::Lower;
  if (a.dump_passes) opts.dump_after_each_pass = &std::cerr;
  auto c = driver::compile_file(a.file, opts);
  if (!c->ok()) {
    c->diags.print(std::cerr);
    return kUserError;
  }
  OutputFile out(a.output);
  if (!out.ok()) return kUserError;
  if (a.emit == "ast") {
    // The main module only: imported modules have files of their own.
    fe::dump_ast(out.stream(), c->program->modules.back(), c->sources);
  } else {
    ir::Module m = *c->module;
    if (!a.scene.empty()) {
      const ir::Function* f = driver::select_scene(*c, a.scene);
      if (!f) {
        c->diags.print(std::cerr);
        return kUserError;
      }
      ir::Function keep = *f;
      m.scenes = {keep};
    }
    ir::print_module(out.stream(), m);
  }
  return out.close() ? kOk : kUserError;
}

}  // namespace

Runner add_compile_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("compile", "Compile a .csg file and print its AST or IR");
  auto a = std::make_shared<CompileArgs>();
  cmd->add_option("file", a->file, "The .csg file (or .csgir)")->required();
  cmd->add_option("--emit", a->emit, "What to print: ast or ir")
      ->check(CLI::IsMember({"ast", "ir"}))->capture_default_str();
  cmd->add_option("-o,--output", a->output, "Write to this file instead of standard output");
  cmd->add_option("--scene", a->scene, "Only this scene (IR only)");
  cmd->add_flag("--no-opt", a->no_opt, "Print the IR as lowered, before the passes");
  cmd->add_flag("--dump-passes", a->dump_passes, "Print the IR after each pass to standard error");
  return [a] { return run_compile(*a); };
}

}  // namespace csg::cli
