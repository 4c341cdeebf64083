#pragma once
// What each name in the program refers to, as sema resolved it. The constant
// evaluator walks the AST with this table instead of re-resolving names.
#include <unordered_map>

#include "compiler/frontend/ast.hpp"
#include "compiler/sema/builtins.hpp"
#include "compiler/sema/scope.hpp"

namespace csg::sema {

struct NameBinding {
  enum class Kind : unsigned char { Point, TopParam, TopLet, TopFn, Builtin, BlockLet, FnParam };
  Kind kind = Kind::Point;
  PointName point = PointName::X;
  TopLevelRef top;                     // TopParam, TopLet, TopFn
  Builtin builtin = Builtin::Sqrt;     // Builtin
  const fe::LetDecl* let = nullptr;    // BlockLet
};

// Keyed by the NameExpr (also the callee NameExpr of a call). Unresolved
// names (already reported) have no entry.
using BindingTable = std::unordered_map<const fe::NameExpr*, NameBinding>;

}  // namespace csg::sema
