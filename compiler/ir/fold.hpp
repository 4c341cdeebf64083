#pragma once
// Constant folding of one op, shared by the const_fold pass and the
// lowering's emitter so both fold exactly alike. A constant denotes a real
// number (docs/ir.md, "Constants"): folding computes an enclosure of the
// real result, a point only where the double result is exact, and a
// comparison folds only when the enclosures decide it.
#include <cstdint>
#include <optional>

#include "compiler/ir/ir.hpp"
#include "csg/interval.hpp"

namespace csg::ir {

// The value of a constant: `range` encloses the real number, `near` is a
// double in it (the value point evaluation uses).
struct ConstValue {
  ia::Intervald range;
  double near;
  bool exact() const { return range.lo == range.hi; }
  static ConstValue point(double v) { return {{v, v}, v}; }
};

// The value of a Const instruction.
ConstValue const_value(const Instr& in);
// Turns in into a Const holding v (exact when v.range is a point).
void set_const(Instr& in, const ConstValue& v);

// The value of a number op whose operands are the constants a (and b, c); iimm
// is the Pown exponent. nullopt for inputs and non-number ops, and where the
// result is not a finite constant (NaN, infinite, or empty: a domain error),
// so the op stays and the backends see the undefined operation.
std::optional<ConstValue> fold_number(Op op, const ConstValue& a, const ConstValue& b, std::int64_t iimm,
                                      const ConstValue& c = ConstValue::point(0));
// The value of a comparison of two constants, when their enclosures decide
// it; nullopt when they overlap (undecided) and for other ops.
std::optional<bool> fold_compare(Op op, const ConstValue& a, const ConstValue& b);

}  // namespace csg::ir
