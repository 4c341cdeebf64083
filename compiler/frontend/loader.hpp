#pragma once
// Reads a main file and, transitively, what it imports. Stdlib modules
// (`import primitives;`) come from the copies embedded at build time from
// stdlib/*.csg; `import "file.csg";` is relative to the importing file.
#include <optional>
#include <string>
#include <vector>

#include "compiler/frontend/ast.hpp"
#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/source_reader.hpp"

namespace csg::fe {

struct Program {
  // Every module once, imports before their importers; the main one is last.
  std::vector<Module> modules;
  // For each module, the indexes (into modules) of the modules it imports directly.
  std::vector<std::vector<std::size_t>> imports;
};

// Errors go to diags; the result is nullopt only when nothing usable was read
// (missing main file). With errors, callers must stop after checking diags.
std::optional<Program> load_program(const std::string& path, SourceManager& sources, DiagEngine& diags,
                                    const ReadOptions& options = {});
// The same for a main module given as text (tests, stdin); its imports are
// read with options, relative to name's directory.
std::optional<Program> load_program_text(const std::string& name, std::string text,
                                         SourceManager& sources, DiagEngine& diags,
                                         const ReadOptions& options = {});
// For `csgc eval --expr`: the text is one expression; the result's main
// module is a single `scene main = EXPR;` that imports every stdlib module.
std::optional<Program> load_expression(std::string text, SourceManager& sources, DiagEngine& diags);

// The names of the embedded stdlib modules ("primitives", ...), sorted.
std::vector<std::string> stdlib_module_names();
// The stdlib modules whose top level defines `name` (for "add 'import X;'" hints), sorted.
std::vector<std::string> stdlib_modules_defining(const std::string& name);

}  // namespace csg::fe
