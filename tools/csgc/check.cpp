// csgc check FILE...: parse, typecheck and lower each file; report every error.
// With --bounds, also print each scene's proven box (docs/bounds.md).
#include <iostream>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "compiler/driver/scene_bounds.hpp"
#include "compiler/ir/printer.hpp"
#include "tools/csgc/commands.hpp"
#include "tools/csgc/sandbox_option.hpp"

namespace csg::cli {
namespace {

// NAME X0 X1 Y0 Y1 Z0 Z1, shortest round-trip numbers; an empty shape prints
// the empty box (inf -inf on each axis).
void print_bounds_line(const std::string& name, const ir::ProvenBounds& p) {
  std::cout << name;
  for (int k = 0; k < 3; ++k) std::cout << ' ' << ir::format_number(p.box.lo[k]) << ' ' << ir::format_number(p.box.hi[k]);
  std::cout << '\n';
}

}  // namespace

Runner add_check_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Check .csg files for errors (parse, types, lowering)");
  auto files = std::make_shared<std::vector<std::string>>();
  auto sandbox = std::make_shared<std::string>();
  auto bounds = std::make_shared<bool>(false);
  auto scene = std::make_shared<std::string>();
  cmd->add_option("files", *files, "The .csg (or .csgir) files")->required();
  add_sandbox_option(*cmd, *sandbox);
  auto* bounds_flag = cmd->add_flag("--bounds", *bounds,
                                    "Print each scene's proven box: NAME X0 X1 Y0 Y1 Z0 Z1 (t = 0, default params)");
  cmd->add_option("--scene", *scene, "With --bounds: only this scene")->needs(bounds_flag);
  return [files, sandbox, bounds, scene] {
    int rc = kOk;
    for (const std::string& f : *files) {
      driver::CompileOptions opts;
      opts.last_stage = *bounds ? driver::Stage::Optimize : driver::Stage::Lower;
      opts.sandbox_dir = *sandbox;
      auto c = driver::compile_file(f, opts);
      if (!c->ok()) {
        c->diags.print(std::cerr);
        rc = kUserError;
        continue;
      }
      if (!*bounds) continue;
      if (std::string bad = driver::unknown_scene_message(*c->module, *scene); !bad.empty()) {
        std::cerr << "csgc: error: " << bad << "\n";
        return static_cast<int>(kUsageError);
      }
      for (const ir::Function& fn : c->module->scenes) {
        if (!scene->empty() && fn.name != *scene) continue;
        print_bounds_line(fn.name, driver::prove_scene_bounds(*c, fn, 0, {}));
      }
      c->diags.print_warnings(std::cerr);
    }
    return rc;
  };
}

}  // namespace csg::cli
