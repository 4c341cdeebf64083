#pragma once
// Helpers shared by the in-place passes: a replacement map applied to
// operands as the pass walks the instructions in order.
#include <vector>

#include "compiler/ir/ir.hpp"

namespace csg::passes {

struct Replacements {
  std::vector<ir::ValueId> to;  // to[v]: the value that stands for v

  explicit Replacements(std::size_t n) : to(n) {
    for (std::size_t i = 0; i < n; ++i) to[i] = static_cast<ir::ValueId>(i);
  }
  // Point the operands of `in` at their replacements; true if any changed.
  bool apply(ir::Instr& in) const {
    bool changed = false;
    for (int k = 0; k < ir::op_info(in.op).arity; ++k) {
      const ir::ValueId r = to[in.args[k]];
      changed |= r != in.args[k];
      in.args[k] = r;
    }
    return changed;
  }
  void apply_results(ir::Function& fn) const {
    for (ir::ValueId* r : fn.results()) *r = to[*r];
  }
};

inline bool is_const(const ir::Function& fn, ir::ValueId v) { return fn.instrs[v].op == ir::Op::Const; }
// An exact constant equal to c (an inexact one only encloses its value).
inline bool is_const(const ir::Function& fn, ir::ValueId v, double c) {
  const ir::Instr& in = fn.instrs[v];
  return in.op == ir::Op::Const && !in.inexact() && in.imm == c;
}
inline bool is_bconst(const ir::Function& fn, ir::ValueId v) { return fn.instrs[v].op == ir::Op::BConst; }

inline void make_const(ir::Instr& in, double v) {
  in = ir::Instr{ir::Op::Const};
  in.imm = v;
}
inline void make_bconst(ir::Instr& in, bool v) {
  in = ir::Instr{ir::Op::BConst};
  in.iimm = v ? 1 : 0;
}

}  // namespace csg::passes
