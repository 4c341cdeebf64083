// csgc compile FILE --emit ast|ir|glsl|cpp [-o OUT]: show what a file becomes.
#include <fstream>
#include <iostream>
#include <string>

#include "compiler/backend/cpp/cpp_backend.hpp"
#include "compiler/backend/glsl/glsl_backend.hpp"
#include "compiler/driver/driver.hpp"
#include "compiler/driver/renderers.hpp"
#include "compiler/frontend/ast_dump.hpp"
#include "compiler/ir/printer.hpp"
#include "tools/csgc/commands.hpp"
#include "tools/csgc/depfile.hpp"
#include "tools/csgc/option_checks.hpp"
#include "tools/csgc/output.hpp"
#include "tools/csgc/sandbox_option.hpp"

namespace csg::cli {
namespace {

struct CompileArgs {
  std::string file;
  std::string emit = "ir";
  std::string output;
  std::string scene;
  std::string sandbox;
  bool no_opt = false;
  bool dump_passes = false;
  // --emit glsl: what the shader compiles in (the counts are uniforms).
  bool shadows = false;
  int reflections = 0;
  double transparency = 0;
  bool reflections_given = false, transparency_given = false;
  bool no_outward_rounding = false;
  std::string prefix;  // --emit cpp: the kernel symbol's suffix
  std::string depfile;  // --depfile: the files read, for build systems
};

// One scene (driver::select_scene: the named one, else main, else the only
// one) as a GLSL program: the fragment shader, or with -o X the files
// X (fragment) and X.vert.
int emit_glsl(driver::Compilation& c, const CompileArgs& a) {
  const ir::Function* f = driver::select_scene(c, a.scene);
  if (!f) {
    c.diags.print(std::cerr);
    return kUserError;
  }
  backend::glsl::GlslOptions o;
  o.shadows = a.shadows;
  o.reflections = a.reflections_given;
  o.transparency = a.transparency_given;
  o.outward_rounding = !a.no_outward_rounding;
  const render::ShaderProgram prog = driver::glsl_program(*c.module, *f, o);
  OutputFile out(a.output);
  if (!out.ok()) return kUserError;
  out.stream() << prog.fragment;
  if (!out.close()) return kUserError;
  if (!a.output.empty()) {
    OutputFile vert(a.output + ".vert");
    if (!vert.ok()) return kUserError;
    vert.stream() << prog.vertex;
    if (!vert.close()) return kUserError;
  }
  if (!a.depfile.empty() && !write_depfile(a.depfile, a.output, c)) return kUserError;
  return kOk;
}

// --emit cpp: -o OUT writes OUT.hpp and OUT.cpp (OUT may end in .hpp or
// .cpp: the same pair). Both are written before either is moved into place.
int emit_cpp(driver::Compilation& c, const CompileArgs& a) {
  const ir::Function* f = driver::select_scene(c, a.scene);
  if (!f) {
    c.diags.print(std::cerr);
    return kUserError;
  }
  std::string base = a.output;
  for (const char* ext : {".hpp", ".cpp"})
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ext) == 0) base.resize(base.size() - 4);
  const std::string header_path = base + ".hpp", source_path = base + ".cpp";
  const std::size_t slash = header_path.find_last_of('/');
  const std::string header_name = slash == std::string::npos ? header_path : header_path.substr(slash + 1);
  backend::cpp::CppOptions o;
  o.prefix = a.prefix;
  const backend::cpp::CppSources src = backend::cpp::emit_cpp(*c.module, *f, o, header_name);
  OutputFile header(header_path), source(source_path);
  if (!header.ok() || !source.ok()) return kUserError;
  header.stream() << src.header;
  source.stream() << src.source;
  if (!header.close() || !source.close()) return kUserError;
  if (!a.depfile.empty() && !write_depfile(a.depfile, source_path, c)) return kUserError;
  return kOk;
}

int run_compile(const CompileArgs& a) {
  driver::CompileOptions opts;
  opts.sandbox_dir = a.sandbox;
  if (a.emit == "ast") opts.last_stage = driver::Stage::Check;
  if (a.no_opt) opts.last_stage = driver::Stage::Lower;
  if (a.dump_passes) opts.dump_after_each_pass = &std::cerr;
  auto c = driver::compile_file(a.file, opts);
  if (!c->ok()) {
    c->diags.print(std::cerr);
    return kUserError;
  }
  if (std::string bad = c->module ? driver::unknown_scene_message(*c->module, a.scene) : ""; !bad.empty()) {
    std::cerr << "csgc: error: " << bad << "\n";
    return kUsageError;
  }
  if (a.emit == "glsl") return emit_glsl(*c, a);
  if (a.emit == "ast" && !c->program) {  // .csgir and .vm files have no AST
    std::cerr << "csgc: --emit ast needs a .csg file; " << a.file << " is read straight into IR\n";
    return kUserError;
  }
  if (a.emit == "cpp") return emit_cpp(*c, a);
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
  if (!out.close()) return kUserError;
  if (!a.depfile.empty() && !write_depfile(a.depfile, a.output, *c)) return kUserError;
  return kOk;
}

}  // namespace

Runner add_compile_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("compile", "Compile a .csg file and print its AST, IR or GLSL program");
  auto a = std::make_shared<CompileArgs>();
  cmd->add_option("file", a->file, "The .csg file (or .csgir)")->required();
  cmd->add_option("--emit", a->emit,
                  "What to print: ast, ir, or glsl (the ray-casting fragment shader of one scene; "
                  "with -o OUT the vertex shader goes to OUT.vert), or cpp (the C++ kernel of one scene: "
                  "-o OUT writes OUT.hpp and OUT.cpp)")
      ->check(CLI::IsMember({"ast", "ir", "glsl", "cpp"}))->capture_default_str();
  cmd->add_option("-o,--output", a->output, "Write to this file instead of standard output");
  cmd->add_option("--scene", a->scene,
                  "Only this scene (ir), or the scene to compile (glsl; default: main, else the only one)");
  cmd->add_flag("--shadows", a->shadows, "glsl: compile in shadow rays (uniform u_shadow_eps)");
  cmd->add_option("--reflections", a->reflections,
                  "glsl: compile in traced reflections; N, the chain length, is the uniform u_reflections")
      ->check(CLI::Range(0, 16));
  cmd->add_option("--transparency", a->transparency,
                  "glsl: compile in up to 8 transparency layers; A, the default transparency, is the "
                  "uniform u_transparency")
      ->check(finite_number_check() & CLI::Range(0.0, 1.0));
  cmd->add_flag("--no-outward-rounding", a->no_outward_rounding,
                "glsl: drop the interval widening (unsound; only to measure the cost of soundness)");
  cmd->add_option("--prefix", a->prefix,
                  "cpp: the kernel's symbol is csg_kernel_PREFIX (default: the scene name, sanitized)")
      ->check(CLI::Validator(
          [](std::string& v) {
            const bool ok = !v.empty() && v.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                              "0123456789_") == std::string::npos;
            return ok ? std::string() : "the prefix must be letters, digits and _";
          },
          "[A-Za-z0-9_]+", "prefix"));
  cmd->add_flag("--no-opt", a->no_opt, "Print the IR as lowered, before the passes");
  cmd->add_flag("--dump-passes", a->dump_passes, "Print the IR after each pass to standard error");
  cmd->add_option("--depfile", a->depfile,
                  "Also write a Make-style depfile: the output depends on the main file and every imported "
                  "file (for CMake's DEPFILE; needs -o)");
  add_sandbox_option(*cmd, a->sandbox);
  return [a, cmd] {
    if (!a->depfile.empty() && a->output.empty()) {
      std::cerr << "csgc: error: --depfile names the output's dependencies: give -o OUT\n";
      return static_cast<int>(kUsageError);
    }
    if (a->emit == "cpp" && a->output.empty()) {
      std::cerr << "csgc: error: --emit cpp writes two files: give -o OUT (OUT.hpp and OUT.cpp)\n";
      return static_cast<int>(kUsageError);
    }
    if (a->emit != "cpp" && !a->prefix.empty()) {
      std::cerr << "csgc: error: --prefix is for --emit cpp\n";
      return static_cast<int>(kUsageError);
    }
    a->reflections_given = cmd->count("--reflections") > 0;
    a->transparency_given = cmd->count("--transparency") > 0;
    return run_compile(*a);
  };
}

}  // namespace csg::cli
