#pragma once
// AST -> source text that parses back to the same tree (spans aside): the
// fuzz targets check print -> parse -> print, and that both ASTs dump alike.
// Parentheses appear only where precedence needs them, so the printed text
// nests no deeper than the source it came from.
#include <string>

#include "compiler/frontend/ast.hpp"

namespace csg::fe {

// One item per line.
std::string print_source(const Module& module);
// An expression as `csgc eval --expr` reads it.
std::string print_source(const Expr& expr);

}  // namespace csg::fe
