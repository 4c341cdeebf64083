#pragma once
// Constant folding of one op in double, with the interpreter's point
// semantics (scalar_ops.hpp): shared by the const_fold pass and the
// lowering's emitter so both fold exactly alike.
#include <cstdint>
#include <optional>

#include "compiler/ir/ir.hpp"

namespace csg::ir {

// The value of a number op whose operands are the constants a (and b); iimm
// is the Pown exponent. nullopt for inputs and non-number ops. May be NaN or
// infinite: callers decide whether such a result may become a constant.
std::optional<double> fold_number(Op op, double a, double b, std::int64_t iimm);
// The value of a comparison of two constants; nullopt for other ops.
std::optional<bool> fold_compare(Op op, double a, double b);

}  // namespace csg::ir
