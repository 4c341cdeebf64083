#pragma once
// Helpers shared by the front-end tests: parse a string, get the diagnostics
// as printed text and the AST dump.
#include <sstream>
#include <string>
#include <vector>

#include "compiler/frontend/ast_dump.hpp"
#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/lexer.hpp"
#include "compiler/frontend/parser.hpp"

namespace csg::fe::test {

// The diagnostics as `csgc check` prints them, and their kinds in order.
inline std::string printed(const DiagEngine& diags) {
  std::ostringstream out;
  diags.print(out);
  return out.str();
}
inline std::vector<DiagKind> kinds_of(const DiagEngine& diags) {
  std::vector<DiagKind> k;
  for (const Diagnostic& d : diags.diagnostics()) k.push_back(d.kind);
  return k;
}

struct Parsed {
  explicit Parsed(std::string text, std::string name = "t.csg") : file(sources.add(std::move(name), std::move(text))) {
    module = parse_module(sources, file, diags);
  }
  std::string errors() const { return printed(diags); }
  std::string dump() const { return dump_ast(module, sources); }
  std::vector<DiagKind> kinds() const { return kinds_of(diags); }

  SourceManager sources;
  DiagEngine diags{sources};
  FileId file;
  Module module;
};

// The dump of the single scene's value in `scene s = <expr>;`, without spans.
inline std::string expr_sexpr(const std::string& expr_text) {
  Parsed p("scene s = " + expr_text + ";");
  if (p.diags.has_errors()) return "ERROR: " + p.errors();
  const auto& scene = std::get<SceneItem>(p.module.items.at(0));
  std::string d = dump_expr(*scene.value, p.sources);
  // Drop " @l:c-l:c" and the newlines/indentation: "(binary + (name a) (name b))".
  std::string out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] == ' ' && i + 1 < d.size() && d[i + 1] == '@') {
      while (i < d.size() && d[i] != ')' && d[i] != '\n') ++i;
      --i;
      continue;
    }
    if (d[i] == '\n') {
      out += ' ';
      while (i + 1 < d.size() && d[i + 1] == ' ') ++i;
      continue;
    }
    out += d[i];
  }
  return out;
}

}  // namespace csg::fe::test
