#include <cmath>
#include <optional>

#include "compiler/ir/scalar_ops.hpp"
#include "compiler/passes/passes.hpp"
#include "compiler/passes/rewrite.hpp"

namespace csg::passes {
namespace {

using ir::Op;

// The value of a number op whose operands are constants, with the
// interpreter's semantics; nullopt for non-number ops.
std::optional<double> fold_number(Op op, double a, double b, std::int64_t iimm) {
  namespace s = ir::scalar;
  switch (op) {
    case Op::Const: case Op::X: case Op::Y: case Op::Z: case Op::T: case Op::Param:
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne:
    case Op::BConst: case Op::And: case Op::Or: case Op::Not: case Op::Select:
      return std::nullopt;
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Neg: return -a;
    case Op::Recip: return 1.0 / a;
    case Op::Sqr: return a * a;
    case Op::Pown: return s::pown(a, iimm);
    case Op::Pow: return s::pow(a, b);
    case Op::Sqrt: return std::sqrt(a);
    case Op::Cbrt: return std::cbrt(a);
    case Op::Exp: return std::exp(a);
    case Op::Log: return std::log(a);
    case Op::Sin: return std::sin(a);
    case Op::Cos: return std::cos(a);
    case Op::Tan: return std::tan(a);
    case Op::Atan2: return s::atan2(a, b);
    case Op::Abs: return std::abs(a);
    case Op::Sign: return s::sign(a);
    case Op::Min: return s::min(a, b);
    case Op::Max: return s::max(a, b);
    case Op::Floor: return std::floor(a);
    case Op::Fract: return s::fract(a);
    case Op::Mod: return s::mod(a, b);
  }
  return std::nullopt;
}

std::optional<bool> fold_compare(Op op, double a, double b) {
  switch (op) {
    case Op::Lt: return a < b;
    case Op::Le: return a <= b;
    case Op::Gt: return a > b;
    case Op::Ge: return a >= b;
    case Op::Eq: return a == b;
    case Op::Ne: return a != b;
    case Op::Const: case Op::X: case Op::Y: case Op::Z: case Op::T: case Op::Param:
    case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: case Op::Neg: case Op::Recip:
    case Op::Sqr: case Op::Pown: case Op::Pow: case Op::Sqrt: case Op::Cbrt: case Op::Exp:
    case Op::Log: case Op::Sin: case Op::Cos: case Op::Tan: case Op::Atan2: case Op::Abs:
    case Op::Sign: case Op::Min: case Op::Max: case Op::Floor: case Op::Fract: case Op::Mod:
    case Op::BConst: case Op::And: case Op::Or: case Op::Not: case Op::Select:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

// Folds in double. A fold that would give NaN is left alone: the op stays
// and the backends (and the interval evaluator) see the undefined operation.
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
      const double a = arg(0).imm, b = info.arity > 1 ? arg(1).imm : 0.0;
      if (auto c = fold_compare(in.op, a, b)) {
        make_bconst(in, *c);
        changed = true;
      } else if (auto v = fold_number(in.op, a, b, in.iimm); v && !std::isnan(*v)) {
        make_const(in, *v);
        changed = true;
      }
    }
  }
  repl.apply_results(fn);
  if (changed) dce(fn);
  return changed;
}

}  // namespace csg::passes
