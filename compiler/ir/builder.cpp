#include "compiler/ir/builder.hpp"

#include <cmath>
#include <string>

#include "compiler/support/internal_error.hpp"

namespace csg::ir {

Builder::Builder(Function& fn) : fn_(fn) {
  // Seed the memo with what fn already holds so that building on top of an
  // existing function still shares values.
  for (std::size_t i = 0; i < fn_.instrs.size(); ++i) {
    const Instr& in = fn_.instrs[i];
    memo_.emplace(InstrKey::of(in), static_cast<ValueId>(i));
  }
}

ValueId Builder::emit(const Instr& in) {
  const OpInfo& info = op_info(in.op);
  for (int i = 0; i < info.arity; ++i) {
    const auto u = static_cast<std::size_t>(i);
    CSG_CHECK(in.args[u] < fn_.instrs.size(), "operand defined before use");
    const ValueType want = info.operands[u] == 'B' ? ValueType::B : ValueType::F;
    CSG_CHECK(op_info(fn_.instrs[in.args[u]].op).result == want,
              std::string("operand ") + std::to_string(i) + " of '" + info.name + "' has the wrong type");
  }
  const InstrKey k = InstrKey::of(in);
  auto it = memo_.find(k);
  if (it != memo_.end()) return it->second;
  const auto id = static_cast<ValueId>(fn_.instrs.size());
  fn_.instrs.push_back(in);
  memo_.emplace(k, id);
  return id;
}

ValueId Builder::constant(double v) {
  CSG_CHECK(!std::isnan(v), "NaN constant");
  Instr in{Op::Const};
  in.imm = v;  // keyed by bit pattern: 0.0 and -0.0 stay distinct
  return emit(in);
}

ValueId Builder::constant(double v, double lo, double hi) {
  CSG_CHECK(lo <= v && v <= hi && std::isfinite(lo) && std::isfinite(hi), "constant outside its enclosure");
  if (lo == hi) return constant(v);
  Instr in{Op::Const};
  in.imm = v;
  in.lo = lo;
  in.hi = hi;
  return emit(in);
}

ValueId Builder::bconst(bool v) {
  Instr in{Op::BConst};
  in.iimm = v ? 1 : 0;
  return emit(in);
}

ValueId Builder::param(std::int64_t index) {
  CSG_CHECK(index >= 0, "negative param index");
  Instr in{Op::Param};
  in.iimm = index;
  return emit(in);
}

ValueId Builder::coord(Op which) {
  CSG_CHECK(which == Op::X || which == Op::Y || which == Op::Z || which == Op::T,
            "coord() takes X, Y, Z or T");
  return emit(Instr{which});
}

ValueId Builder::pown(ValueId a, std::int64_t n) {
  Instr in{Op::Pown};
  in.args[0] = a;
  in.iimm = n;
  return emit(in);
}

namespace {
void check_arity(Op o, int n) {
  CSG_CHECK(op_info(o).arity == n, std::string("op '") + op_info(o).name + "' takes " +
                                       std::to_string(op_info(o).arity) + " operands, got " +
                                       std::to_string(n));
  CSG_CHECK(o != Op::Pown, "use Builder::pown for pown (it needs the exponent)");
}
}  // namespace

ValueId Builder::op(Op o, ValueId a) {
  check_arity(o, 1);
  Instr in{o};
  in.args[0] = a;
  return emit(in);
}

ValueId Builder::op(Op o, ValueId a, ValueId b) {
  check_arity(o, 2);
  Instr in{o};
  in.args[0] = a;
  in.args[1] = b;
  return emit(in);
}

ValueId Builder::op(Op o, ValueId a, ValueId b, ValueId c) {
  check_arity(o, 3);
  Instr in{o};
  in.args[0] = a;
  in.args[1] = b;
  in.args[2] = c;
  return emit(in);
}

}  // namespace csg::ir
