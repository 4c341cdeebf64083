#include "compiler/ir/fold.hpp"

#include <cmath>

#include "compiler/ir/scalar_ops.hpp"

namespace csg::ir {

std::optional<double> fold_number(Op op, double a, double b, std::int64_t iimm) {
  namespace s = scalar;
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

}  // namespace csg::ir
