// csgc build FILE -o OUT.{so,o,a}: one scene compiled to C++ and through the
// system compiler, cached (docs/kernel-abi.md, "Building and loading").
#include <iostream>
#include <string>

#include "compiler/driver/driver.hpp"
#include "compiler/kernel_build/scene_kernel.hpp"
#include "tools/csgc/commands.hpp"
#include "tools/csgc/sandbox_option.hpp"

namespace csg::cli {
namespace {

struct BuildArgs {
  std::string file;
  std::string scene;
  std::string prefix;
  std::string output;
  std::string header;  // --header: also write the generated header there
  std::string sandbox;
};

bool identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

int run_build(const BuildArgs& a) {
  const auto kind = kbuild::output_kind(a.output);
  if (!kind) {
    std::cerr << "csgc: error: -o " << a.output << ": the output must end in .so, .o or .a\n";
    return kUsageError;
  }
  if (!a.prefix.empty() && !identifier(a.prefix)) {
    std::cerr << "csgc: error: --prefix " << a.prefix << ": want a C identifier ([A-Za-z_][A-Za-z0-9_]*)\n";
    return kUsageError;
  }
  driver::CompileOptions opts;
  opts.sandbox_dir = a.sandbox;
  auto c = driver::compile_file(a.file, opts);
  if (!c->ok()) {
    c->diags.print(std::cerr);
    return kUserError;
  }
  if (std::string bad = driver::unknown_scene_message(*c->module, a.scene); !bad.empty()) {
    std::cerr << "csgc: error: " << bad << "\n";  // a usage error, as in every command
    return kUsageError;
  }
  const ir::Function* scene = driver::select_scene(*c, a.scene);
  if (!scene) {
    c->diags.print(std::cerr);
    return kUserError;
  }
  try {
    const kbuild::CachedKernel k = kbuild::build_scene(*c->module, *scene, a.prefix, *kind);
    if (!a.header.empty()) kbuild::copy_atomically(k.header_path, a.header);
    kbuild::copy_atomically(k.path, a.output);
  } catch (const kbuild::BuildError& e) {
    std::cerr << "csgc: error: " << e.what() << "\n";
    return kUserError;
  }
  return kOk;
}

}  // namespace

Runner add_build_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("build", "Compile one scene to a kernel: a .so, .o or .a (the C ABI of csg/kernel.h)");
  auto a = std::make_shared<BuildArgs>();
  cmd->add_option("file", a->file, "The .csg file (or .csgir)")->required();
  cmd->add_option("--scene", a->scene, "The scene to build (default: main, else the only one)");
  cmd->add_option("--prefix", a->prefix, "Name the descriptor function csg_kernel_PREFIX (default: the scene name)");
  cmd->add_option("-o,--output", a->output, "The kernel to write: OUT.so, OUT.o or OUT.a")->required();
  cmd->add_option("--header", a->header,
                  "Also write the header declaring csg_kernel_PREFIX (C and C++) to this path");
  add_sandbox_option(*cmd, a->sandbox);
  return [a] { return run_build(*a); };
}

}  // namespace csg::cli
