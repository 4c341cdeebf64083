#pragma once
// The IR builder plus constant folding: lowering folds operations on
// constants as it emits them, so `x^(1 + 1)` becomes an integer power, a
// material field computed by a function is seen to be constant, and default
// arguments like `r^2` with r = 1 leave no instructions behind. Folding
// (ir/fold) encloses the real result and never produces NaN or infinity.
#include <optional>

#include "compiler/ir/builder.hpp"
#include "compiler/ir/fold.hpp"

namespace csg::lower {

using ir::ValueId;

class Emitter {
 public:
  explicit Emitter(ir::Function& fn) : fn_(fn), builder_(fn) {}

  ValueId num(double v);
  ValueId num(const ir::ConstValue& v);
  ValueId boolean(bool v);
  ValueId param(std::int64_t index) { return builder_.param(index); }
  ValueId coord(ir::Op which) { return builder_.coord(which); }
  ValueId unary(ir::Op op, ValueId a);
  ValueId binary(ir::Op op, ValueId a, ValueId b);
  ValueId select(ValueId cond, ValueId a, ValueId b);
  // A three-operand number op (the monotone blends), folded when all are constants.
  ValueId ternary(ir::Op op, ValueId a, ValueId b, ValueId c);
  // Pasko's blending union r0(a, b) - a0 / (1 + (a/a1)^2 + (b/a2)^2): the
  // paskounion op where a1 and a2 are one value (docs/ir.md, "Pasko blends").
  ValueId pasko_union(ValueId a, ValueId b, ValueId a0, ValueId a1, ValueId a2);
  ValueId pown(ValueId a, std::int64_t n);
  // a ^ b: an integer power when b is a constant integer, else the real power.
  ValueId power(ValueId a, ValueId b);

  // A constant's representative double (ir::ConstValue::near), for what
  // takes one number: material fields, param defaults and ranges.
  std::optional<double> constant(ValueId v) const;
  std::optional<ir::ConstValue> const_value(ValueId v) const;
  // Only an exact constant has a value that identities and exponents may use.
  std::optional<double> exact_constant(ValueId v) const;
  std::optional<bool> bool_constant(ValueId v) const;
  bool is_constant(ValueId v, double value) const;
  // The param index when v is a param itself (not an expression of one).
  std::optional<std::int64_t> param_of(ValueId v) const;

 private:
  ir::Function& fn_;
  ir::Builder builder_;
};

}  // namespace csg::lower
