#pragma once
// Liveness, the one copy: which values some roots use, and dropping the rest.
// The dce pass, the interpreter's tape, the C-like printers and lowering all
// call these.
#include <span>
#include <vector>

#include "compiler/ir/ir.hpp"

namespace csg::ir {

// live[i]: value i is a root or an operand of a live value. One backward
// sweep (operands precede users). Throws InternalError on a root out of
// range, an unknown op or an operand not defined before its use.
std::vector<bool> live_values(const Function& fn, std::span<const ValueId> roots);

// Keeps only the values the results use (all three), renumbered in order;
// whether anything was dropped.
bool remove_dead(Function& fn);

}  // namespace csg::ir
