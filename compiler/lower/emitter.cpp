#include "compiler/lower/emitter.hpp"

#include <cmath>

#include "compiler/support/internal_error.hpp"

namespace csg::lower {

using ir::Op;

ValueId Emitter::num(double v) { return builder_.constant(v); }
ValueId Emitter::num(const ir::ConstValue& v) { return builder_.constant(v.near, v.range.lo, v.range.hi); }
ValueId Emitter::boolean(bool v) { return builder_.bconst(v); }

std::optional<ir::ConstValue> Emitter::const_value(ValueId v) const {
  const ir::Instr& in = fn_.instrs.at(v);
  if (in.op == Op::Const) return ir::const_value(in);
  return std::nullopt;
}

std::optional<double> Emitter::constant(ValueId v) const {
  if (auto c = const_value(v)) return c->near;
  return std::nullopt;
}

std::optional<double> Emitter::exact_constant(ValueId v) const {
  if (auto c = const_value(v); c && c->exact()) return c->near;
  return std::nullopt;
}

std::optional<bool> Emitter::bool_constant(ValueId v) const {
  const ir::Instr& in = fn_.instrs.at(v);
  if (in.op == Op::BConst) return in.iimm != 0;
  return std::nullopt;
}

std::optional<std::int64_t> Emitter::param_of(ValueId v) const {
  const ir::Instr& in = fn_.instrs.at(v);
  if (in.op != ir::Op::Param) return std::nullopt;
  return in.iimm;
}

bool Emitter::is_constant(ValueId v, double value) const {
  auto c = exact_constant(v);
  return c && *c == value && std::signbit(*c) == std::signbit(value);
}

ValueId Emitter::unary(Op op, ValueId a) {
  if (op == Op::Not) {
    if (auto c = bool_constant(a)) return boolean(!*c);
    return builder_.op(op, a);
  }
  if (auto c = const_value(a)) {
    if (auto r = ir::fold_number(op, *c, ir::ConstValue::point(0), 0)) return num(*r);
  }
  return builder_.op(op, a);
}

ValueId Emitter::binary(Op op, ValueId a, ValueId b) {
  if (op == Op::And || op == Op::Or) {
    auto ca = bool_constant(a), cb = bool_constant(b);
    if (ca && cb) return boolean(op == Op::And ? (*ca && *cb) : (*ca || *cb));
    return builder_.op(op, a, b);
  }
  auto ca = const_value(a), cb = const_value(b);
  if (ca && cb) {
    if (auto r = ir::fold_compare(op, *ca, *cb)) return boolean(*r);
    if (auto r = ir::fold_number(op, *ca, *cb, 0)) return num(*r);
  }
  // Exact identities only (they hold for every double, -0 included).
  if ((op == Op::Sub && is_constant(b, 0.0)) || (op == Op::Add && is_constant(b, -0.0)) ||
      ((op == Op::Mul || op == Op::Div) && is_constant(b, 1.0)))
    return a;
  return builder_.op(op, a, b);
}

ValueId Emitter::select(ValueId cond, ValueId a, ValueId b) {
  if (a == b) return a;
  if (auto c = bool_constant(cond)) return *c ? a : b;
  return builder_.op(Op::Select, cond, a, b);
}

ValueId Emitter::ternary(Op op, ValueId a, ValueId b, ValueId c) {
  auto ca = const_value(a), cb = const_value(b), cc = const_value(c);
  if (ca && cb && cc) {
    if (auto r = ir::fold_number(op, *ca, *cb, 0, *cc)) return num(*r);
  }
  return builder_.op(op, a, b, c);
}

// With one scale s = |a1| = |a2| the blend is s * paskounion(a/s, b/s, a0/s)
// (r0 is homogeneous of degree 1, and so is the displacement in (a, b, a0)),
// and each scaled operand occurs once, so the op's enclosure stays its value
// at the bounds. Two scales need five operands: the formula is written out,
// its displacement then enclosed naively.
ValueId Emitter::pasko_union(ValueId a, ValueId b, ValueId a0, ValueId a1, ValueId a2) {
  if (a1 == a2) {
    if (is_constant(a1, 1) || is_constant(a1, -1)) return ternary(Op::PaskoUnion, a, b, a0);
    const ValueId s = unary(Op::Abs, a1);
    const ValueId p = ternary(Op::PaskoUnion, binary(Op::Div, a, s), binary(Op::Div, b, s), binary(Op::Div, a0, s));
    return binary(Op::Mul, s, p);
  }
  const ValueId u = unary(Op::Sqr, binary(Op::Div, a, a1)), v = unary(Op::Sqr, binary(Op::Div, b, a2));
  const ValueId d = binary(Op::Add, binary(Op::Add, num(1), u), v);
  return binary(Op::Sub, ternary(Op::RUnion, a, b, num(0)), binary(Op::Div, a0, d));
}

ValueId Emitter::pown(ValueId a, std::int64_t n) {
  if (n == 1) return a;
  if (n == 0) return num(1);  // pown(a, 0) = 1 for every a, NaN included
  if (auto c = const_value(a)) {
    if (auto r = ir::fold_number(Op::Pown, *c, ir::ConstValue::point(0), n)) return num(*r);
  }
  return builder_.pown(a, n);
}

// An inexact exponent (`x^(1 + 1e-20)`) is a real power, never an integer one.
ValueId Emitter::power(ValueId a, ValueId b) {
  if (auto e = exact_constant(b); e && std::trunc(*e) == *e && std::fabs(*e) <= 1e9)
    return pown(a, static_cast<std::int64_t>(*e));
  return binary(Op::Pow, a, b);
}

}  // namespace csg::lower
