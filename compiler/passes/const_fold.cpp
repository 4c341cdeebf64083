#include <cmath>
#include <optional>

#include "compiler/ir/fold.hpp"
#include "compiler/passes/passes.hpp"
#include "compiler/passes/rewrite.hpp"

namespace csg::passes {

using ir::Op;

// Folds to enclosures of the real results (ir/fold). A fold that would give
// NaN, inf or nothing is left alone: the op stays and the backends (and the
// interval evaluator) see the undefined operation. A comparison the
// enclosures do not decide stays, and so does its select (the hull).
bool const_fold(ir::Function& fn) {
  Replacements repl(fn.instrs.size());
  bool changed = false;
  for (std::size_t i = 0; i < fn.instrs.size(); ++i) {
    ir::Instr& in = fn.instrs[i];
    changed |= repl.apply(in);
    const ir::OpInfo& info = ir::op_info(in.op);
    if (info.arity == 0) continue;
    const auto arg = [&](int k) -> const ir::Instr& { return fn.instrs[in.args[k]]; };
    bool all_const = true;
    for (int k = 0; k < info.arity; ++k)
      all_const &= arg(k).op == Op::Const || arg(k).op == Op::BConst;
    if (in.op == Op::Select) {
      if (arg(0).op == Op::BConst) {
        repl.to[i] = arg(0).iimm != 0 ? in.args[1] : in.args[2];
        changed = true;
      }
    } else if (in.op == Op::And || in.op == Op::Or) {
      // and(false, x) = false, and(true, x) = x; or is the dual.
      const bool absorbing = in.op == Op::Or;
      for (int k = 0; k < 2; ++k) {
        if (arg(k).op != Op::BConst) continue;
        if ((arg(k).iimm != 0) == absorbing) make_bconst(in, absorbing);
        else repl.to[i] = in.args[1 - k];
        changed = true;
        break;
      }
    } else if (in.op == Op::Not) {
      if (all_const) {
        make_bconst(in, arg(0).iimm == 0);
        changed = true;
      }
    } else if (all_const) {
      const ir::ConstValue a = ir::const_value(arg(0));
      const ir::ConstValue b = info.arity > 1 ? ir::const_value(arg(1)) : ir::ConstValue::point(0);
      const ir::ConstValue third = info.arity > 2 ? ir::const_value(arg(2)) : ir::ConstValue::point(0);
      if (auto c = ir::fold_compare(in.op, a, b)) {
        make_bconst(in, *c);
        changed = true;
      } else if (auto v = ir::fold_number(in.op, a, b, in.iimm, third)) {
        ir::set_const(in, *v);
        changed = true;
      }
    }
  }
  repl.apply_results(fn);
  if (changed) dce(fn);
  return changed;
}

}  // namespace csg::passes
