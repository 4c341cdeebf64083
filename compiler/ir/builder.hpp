#pragma once
// Builds a Function in SSA order with hash-consing: asking twice for the same
// op on the same operands returns the same ValueId (CSE at construction).
// It does no folding; the passes do (see compiler/passes/pipeline.hpp).
#include <unordered_map>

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
  struct Key {
    Op op; std::uint32_t a0, a1, a2; std::uint64_t imm_bits, lo_bits, hi_bits; std::int64_t iimm;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash { std::size_t operator()(const Key& k) const; };
  static Key key_of(const Instr& in);
  Function& fn_;
  std::unordered_map<Key, ValueId, KeyHash> memo_;
};

}  // namespace csg::ir
