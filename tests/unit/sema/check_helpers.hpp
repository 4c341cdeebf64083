#pragma once
// Test helpers: parse + check a program given as text, and describe its
// diagnostics as "kind line:col message" so failures print what happened.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/loader.hpp"
#include "compiler/frontend/source.hpp"
#include "compiler/sema/sema.hpp"

namespace csg::test {

struct Checked {
  fe::SourceManager sources;
  fe::DiagEngine diags{sources};
  std::optional<fe::Program> program;
  bool parsed = false;  // loaded without errors
  bool checked = false; // check_program returned true
};

inline std::unique_ptr<Checked> check_text(const std::string& text) {
  auto c = std::make_unique<Checked>();
  c->program = fe::load_program_text("test.csg", text, c->sources, c->diags);
  c->parsed = c->program.has_value() && !c->diags.has_errors();
  if (c->parsed) c->checked = fe::check_program(*c->program, c->diags);
  return c;
}

struct Located {
  std::string kind;
  std::uint32_t line = 0, col = 0;
  std::string message;
};

inline std::vector<Located> located(const Checked& c) {
  std::vector<Located> out;
  for (const fe::Diagnostic& d : c.diags.diagnostics()) {
    fe::LineCol lc = c.sources.file(d.span.file).line_col(d.span.begin);
    out.push_back({fe::diag_kind_name(d.kind), lc.line, lc.col, d.message});
  }
  return out;
}

inline std::string describe(const Checked& c) {
  std::string s;
  for (const Located& l : located(c))
    s += l.kind + " " + std::to_string(l.line) + ":" + std::to_string(l.col) + " " + l.message + "\n";
  return s.empty() ? "(no diagnostics)\n" : s;
}

}  // namespace csg::test
