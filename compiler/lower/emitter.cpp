#include "compiler/lower/emitter.hpp"

#include <cmath>

#include "compiler/ir/scalar_ops.hpp"
#include "compiler/support/internal_error.hpp"

namespace csg::lower {
namespace {

using ir::Op;

// The value of a numeric op on constants; nullopt for the boolean ops and
// those without a constant form here.
std::optional<double> fold_number(Op op, double a, double b) {
  namespace s = ir::scalar;
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Neg: return -a;
    case Op::Recip: return 1 / a;
    case Op::Sqr: return a * a;
    case Op::Pow: return s::pow(a, b);
    case Op::Sqrt: return std::sqrt(a);
    case Op::Cbrt: return std::cbrt(a);
    case Op::Exp: return std::exp(a);
    case Op::Log: return std::log(a);
    case Op::Sin: return std::sin(a);
    case Op::Cos: return std::cos(a);
    case Op::Tan: return std::tan(a);
    case Op::Atan2: return std::atan2(a, b);
    case Op::Abs: return std::fabs(a);
    case Op::Sign: return s::sign(a);
    case Op::Min: return s::min(a, b);
    case Op::Max: return s::max(a, b);
    case Op::Floor: return std::floor(a);
    case Op::Fract: return s::fract(a);
    case Op::Mod: return s::mod(a, b);
    case Op::Const:
    case Op::X:
    case Op::Y:
    case Op::Z:
    case Op::T:
    case Op::Param:
    case Op::Pown:
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
    case Op::Eq:
    case Op::Ne:
    case Op::BConst:
    case Op::And:
    case Op::Or:
    case Op::Not:
    case Op::Select: return std::nullopt;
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
    case Op::BConst: case Op::And: case Op::Or: case Op::Not: case Op::Select: return std::nullopt;
  }
  return std::nullopt;
}

bool foldable(double v) { return std::isfinite(v); }

}  // namespace

ValueId Emitter::num(double v) { return builder_.constant(v); }
ValueId Emitter::boolean(bool v) { return builder_.bconst(v); }

std::optional<double> Emitter::constant(ValueId v) const {
  const ir::Instr& in = fn_.instrs.at(v);
  if (in.op == Op::Const) return in.imm;
  return std::nullopt;
}

std::optional<bool> Emitter::bool_constant(ValueId v) const {
  const ir::Instr& in = fn_.instrs.at(v);
  if (in.op == Op::BConst) return in.iimm != 0;
  return std::nullopt;
}

bool Emitter::is_constant(ValueId v, double value) const {
  auto c = constant(v);
  return c && *c == value && std::signbit(*c) == std::signbit(value);
}

ValueId Emitter::unary(Op op, ValueId a) {
  if (op == Op::Not) {
    if (auto c = bool_constant(a)) return boolean(!*c);
    return builder_.op(op, a);
  }
  if (auto c = constant(a)) {
    if (auto r = fold_number(op, *c, 0); r && foldable(*r)) return num(*r);
  }
  return builder_.op(op, a);
}

ValueId Emitter::binary(Op op, ValueId a, ValueId b) {
  if (op == Op::And || op == Op::Or) {
    auto ca = bool_constant(a), cb = bool_constant(b);
    if (ca && cb) return boolean(op == Op::And ? (*ca && *cb) : (*ca || *cb));
    return builder_.op(op, a, b);
  }
  auto ca = constant(a), cb = constant(b);
  if (ca && cb) {
    if (auto r = fold_compare(op, *ca, *cb)) return boolean(*r);
    if (auto r = fold_number(op, *ca, *cb); r && foldable(*r)) return num(*r);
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

ValueId Emitter::pown(ValueId a, std::int64_t n) {
  if (n == 1) return a;
  if (n == 0) return num(1);  // pown(a, 0) = 1 for every a, NaN included
  if (auto c = constant(a)) {
    double r = ir::scalar::pown(*c, n);
    if (foldable(r)) return num(r);
  }
  return builder_.pown(a, n);
}

ValueId Emitter::power(ValueId a, ValueId b) {
  if (auto e = constant(b); e && std::trunc(*e) == *e && std::fabs(*e) <= 1e9)
    return pown(a, static_cast<std::int64_t>(*e));
  return binary(Op::Pow, a, b);
}

}  // namespace csg::lower
