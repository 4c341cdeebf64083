#pragma once
// Name resolution and typechecking over a loaded Program: fills Expr::type,
// reports unknown names, arity and argument errors, recursion, type
// mismatches, non-constant params/bounds. Returns true when no error was found.
#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/loader.hpp"

namespace csg::fe {

bool check_program(Program& program, DiagEngine& diags);

}  // namespace csg::fe
