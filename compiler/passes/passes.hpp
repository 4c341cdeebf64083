#pragma once
// The optimization passes, one file each. Each returns true when it changed
// the function. Contract (docs/ir.md "Pass semantics"): a pass never turns a
// number into NaN or into a different number (pown merging aside, which is
// exact in real arithmetic); it may turn NaN (an undefined value) into a number.
#include "compiler/ir/ir.hpp"

namespace csg::passes {

bool const_fold(ir::Function& fn);  // ops on constants, constant conditions
bool simplify(ir::Function& fn);    // local algebraic identities
bool cse(ir::Function& fn);         // hash-consing, commutative operands ordered
bool dce(ir::Function& fn);         // drop what the results do not use; renumber densely

}  // namespace csg::passes
