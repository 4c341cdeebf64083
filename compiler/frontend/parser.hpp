#pragma once
// Recursive-descent parser for docs/language.md's grammar. Errors go to diags;
// after one, the parser skips to the next `;`, `}` or item keyword, so one run
// reports several independent errors. With errors the Module is partial.
#include <cstdint>

#include "compiler/frontend/ast.hpp"
#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/source.hpp"

namespace csg::fe {

// Syntactic nesting (parentheses, blocks, `if`, the right side of `^`) beyond
// this is reported as nesting-too-deep: it bounds the parser's recursion.
inline constexpr std::uint32_t kMaxNesting = 200;
// No expression tree is taller than this (a chain `a + b + ...` counts one
// level per operator), so later passes may recurse over the AST safely.
inline constexpr std::uint32_t kMaxExprHeight = 1000;

// Lexes and parses the whole file.
Module parse_module(const SourceManager& sources, FileId file, DiagEngine& diags);

// The file holds one expression (`csgc eval --expr`): the Module has one
// SceneItem named "main" whose value is it (its spans are the expression's).
Module parse_expression_module(const SourceManager& sources, FileId file, DiagEngine& diags);

}  // namespace csg::fe
