#pragma once
// The `csgc compile --emit ast` text: an indented S-expression per item, with
// spans as line:col. Deterministic; the format is documented in docs/ast-dump.md.
#include <iosfwd>
#include <string>

#include "compiler/frontend/ast.hpp"
#include "compiler/frontend/source.hpp"

namespace csg::fe {

void dump_ast(std::ostream& out, const Module& module, const SourceManager& sources);
std::string dump_ast(const Module& module, const SourceManager& sources);
// One expression, starting at the given indentation (two spaces per level).
std::string dump_expr(const Expr& expr, const SourceManager& sources, int indent = 0);

}  // namespace csg::fe
