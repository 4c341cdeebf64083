#pragma once
// The parser's round-trip check, shared by fuzz_parser and the front-end
// tests: a module that parsed without errors prints (print_source) to text
// that parses without errors, prints to the same text, and dumps to the same
// AST as the original once spans are dropped. Returns "" or what differed.
#include <string>

#include "compiler/frontend/ast_dump.hpp"
#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/parser.hpp"
#include "compiler/frontend/source_printer.hpp"

namespace csg::fuzz {

// The AST dump without its " @l:c-l:c" spans.
inline std::string strip_spans(const std::string& dump) {
  std::string out;
  for (std::size_t i = 0; i < dump.size(); ++i) {
    if (dump[i] == ' ' && i + 1 < dump.size() && dump[i + 1] == '@') {
      std::size_t j = i + 2;
      while (j < dump.size() && dump[j] != ')' && dump[j] != '\n') ++j;
      i = j - 1;
      continue;
    }
    out += dump[i];
  }
  return out;
}

// `expression`: the text is a `csgc eval --expr` expression, not a module.
inline std::string round_trip_problem(const fe::Module& module, const fe::SourceManager& sources,
                                      bool expression) {
  const fe::Expr* value = nullptr;
  if (expression) value = std::get<fe::SceneItem>(module.items.at(0)).value.get();
  const std::string printed = expression ? fe::print_source(*value) : fe::print_source(module);
  fe::SourceManager again_sources;
  fe::DiagEngine diags(again_sources);
  const fe::FileId file = again_sources.add("printed.csg", printed);
  const fe::Module again =
      expression ? fe::parse_expression_module(again_sources, file, diags) : fe::parse_module(again_sources, file, diags);
  if (diags.has_errors()) return "the printed source does not parse:\n" + printed;
  const fe::Expr* again_value = expression ? std::get<fe::SceneItem>(again.items.at(0)).value.get() : nullptr;
  const std::string reprinted = expression ? fe::print_source(*again_value) : fe::print_source(again);
  if (reprinted != printed) return "printing the reparsed source differs:\n" + printed + "\n---\n" + reprinted;
  const std::string before = expression ? fe::dump_expr(*value, sources) : fe::dump_ast(module, sources);
  const std::string after = expression ? fe::dump_expr(*again_value, again_sources) : fe::dump_ast(again, again_sources);
  // The dumps name their file; the round trip changes only spans and that name.
  std::string b = strip_spans(before), a = strip_spans(after);
  if (!expression) {
    b.erase(0, b.find('\n'));
    a.erase(0, a.find('\n'));
  }
  if (a != b) return "the reparsed AST differs:\n" + b + "\n---\n" + a;
  return "";
}

}  // namespace csg::fuzz
