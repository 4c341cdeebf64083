#pragma once
// One compilation from a file (or an expression) to optimized IR: the thin
// layer every tool calls. Stages run in order and stop at the first stage
// that reported a user error.
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/loader.hpp"
#include "compiler/frontend/source.hpp"
#include "compiler/ir/ir.hpp"

namespace csg::driver {

enum class Stage { Parse, Check, Lower, Optimize };

struct CompileOptions {
  Stage last_stage = Stage::Optimize;
  std::ostream* dump_after_each_pass = nullptr;  // `--dump-passes`
  // `--sandbox DIR`: every file read (the main file, imports, .csgir) must
  // resolve, symlinks followed, inside DIR; the embedded stdlib is always
  // allowed. Refused files are [outside-sandbox] errors. Empty: no sandbox.
  std::string sandbox_dir;
  // Larger source files are refused ([file-too-large]).
  std::uintmax_t max_file_bytes = fe::kDefaultMaxSourceBytes;
  // false: scenes of placed instances keep their flattened union as lowered
  // (passes::PipelineOptions::skip_scenes_of_instances), for a renderer that
  // walks the instances (Renderer::walks_instances).
  bool optimize_scenes_of_instances = true;
};

struct Compilation {
  fe::SourceManager sources;
  fe::DiagEngine diags{sources};
  std::optional<fe::Program> program;  // set after Parse (absent for .csgir and .vm input)
  std::optional<ir::Module> module;    // set after Lower (or reading .csgir or .vm)
  bool ok() const { return !diags.has_errors(); }
};

// A path ending in ".csgir" is read as IR text (parsed, verified, optimized),
// one ending in ".vm" as a fidget/libfive model (docs/vm.md: scene `main`).
std::unique_ptr<Compilation> compile_file(const std::string& path, const CompileOptions& options);
std::unique_ptr<Compilation> compile_text(const std::string& name, std::string text,
                                          const CompileOptions& options);
std::unique_ptr<Compilation> compile_expression(std::string text, const CompileOptions& options);

// Picks the scene: the named one; else "main"; else the only one. Reports
// unknown-scene / ambiguous-scene into c.diags (located at the file start).
const ir::Function* select_scene(Compilation& c, const std::string& name);
// For `--scene NAME` naming no scene of the module: a usage error message
// listing the scenes ("--scene 'c': no such scene (scenes: a, b)"); empty when
// NAME is empty or a scene. Commands check it before select_scene, exit 2.
std::string unknown_scene_message(const ir::Module& m, const std::string& name);

}  // namespace csg::driver
