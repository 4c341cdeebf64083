#pragma once
// Builds a Function in SSA order with hash-consing: asking twice for the same
// op on the same operands returns the same ValueId (CSE at construction).
// It does no folding; the passes do (see compiler/passes/pipeline.hpp).

#include "compiler/ir/instr_key.hpp"
#include "compiler/ir/ir.hpp"

namespace csg::ir {

class Builder {
 public:
  explicit Builder(Function& fn);

  ValueId constant(double v);
  // A constant whose real value lies in [lo, hi] (exact when lo == hi == v).
  ValueId constant(double v, double lo, double hi);
  ValueId bconst(bool v);
  ValueId param(std::int64_t index);
  ValueId coord(Op which);  // X, Y, Z or T
  ValueId pown(ValueId a, std::int64_t n);
  // Any other op; operand count must match the op's arity (checked).
  ValueId op(Op o, ValueId a);
  ValueId op(Op o, ValueId a, ValueId b);
  ValueId op(Op o, ValueId a, ValueId b, ValueId c);

  const Instr& instr(ValueId v) const { return fn_.instrs[v]; }
  Function& function() { return fn_; }

 private:
  ValueId emit(const Instr& in);
  Function& fn_;
  ValueTable memo_;
};

}  // namespace csg::ir
