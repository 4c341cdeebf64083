// Interval boxes one at a time, in float or double: the interpreter's
// dispatch (compiler/ir/op_step.hpp), plus the record of which side each
// min, max and select took over the box.
#include <algorithm>

#include "compiler/eval/vm.hpp"
#include "compiler/ir/op_step.hpp"
#include "compiler/support/internal_error.hpp"

namespace csg::eval {
namespace {

template <class T> bool nonempty(ia::Interval<T> v) { return v.lo <= v.hi; }  // false for empty and NaN

// min(a, b) is a (b < a never holds) where every a <= every b, and b where
// every b < every a; an empty or NaN enclosure decides nothing.
template <class T> std::uint8_t min_choice(ia::Interval<T> a, ia::Interval<T> b) {
  if (!nonempty(a) || !nonempty(b)) return kBoth;
  if (a.hi <= b.lo) return kOperand0;
  if (b.hi < a.lo) return kOperand1;
  return kBoth;
}
// max(a, b) is a (b > a never holds) where every a >= every b.
template <class T> std::uint8_t max_choice(ia::Interval<T> a, ia::Interval<T> b) {
  if (!nonempty(a) || !nonempty(b)) return kBoth;
  if (a.lo >= b.hi) return kOperand0;
  if (b.lo > a.hi) return kOperand1;
  return kBoth;
}
std::uint8_t select_choice(ia::Tri p) {
  return p == ia::Tri::True ? kOperand1 : (p == ia::Tri::False ? kOperand2 : kBoth);
}

// The leaves of one box: constants as the tape's enclosures (rounded outward
// to float for float boxes), params as the T interval around their value.
template <class T> struct BoxLeaves {
  using I = ia::Interval<T>;
  I px, py, pz, pt;
  std::span<const double> params;
  I constant(const Instr& s) const {
    if constexpr (std::is_same_v<T, double>) return I::of(s.lo, s.hi);
    else return {s.flo, s.fhi};
  }
  I x(const Instr&) const { return px; }
  I y(const Instr&) const { return py; }
  I z(const Instr&) const { return pz; }
  I t(const Instr&) const { return pt; }
  I param(const Instr& s) const {
    const double value = params[static_cast<std::size_t>(s.iimm)];
    return enclose<T>(value, value);
  }
  ia::Tri bconst(const Instr& s) const { return s.iimm != 0 ? ia::Tri::True : ia::Tri::False; }
};

// Which side the choice instructions took over the box (before `out` is written:
// it may share a slot with an operand).
template <class T>
void record_choice(const Instr& in, ia::Interval<T> a, ia::Interval<T> b, ia::Tri p, std::span<std::uint8_t> choices) {
  if (in.op == ir::Op::Min) choices[in.ssa] = min_choice(a, b);
  else if (in.op == ir::Op::Max) choices[in.ssa] = max_choice(a, b);
  else if (in.op == ir::Op::Select) choices[in.ssa] = select_choice(p);
}

}  // namespace

template <class T>
void Vm::boxes(const Tape& tape, render::BoxBatch<T> bb, std::span<ia::Interval<T>> out, const Inputs& inputs,
               std::span<std::uint8_t> choices) {
  using I = ia::Interval<T>;
  std::vector<I>& num = [this]() -> std::vector<I>& {
    if constexpr (std::is_same_v<T, double>) return boxes_d_;
    else return boxes_f_;
  }();
  const std::size_t slots = std::max<std::size_t>(tape.num_slots, 1);
  num.resize(slots);
  tri_.resize(slots);
  const bool record = !choices.empty();
  if (record) CSG_CHECK(std::all_of(tape.instrs.begin(), tape.instrs.end(),
                                    [&](const Instr& i) { return i.ssa < choices.size(); }),
                        "choices do not cover the tape");
  // Time rounded outward to float for float boxes, as the interpreter's Field does.
  const I t = enclose<T>(inputs.t, inputs.t);
  I* v = num.data();
  ia::Tri* bv = tri_.data();
  for (std::size_t e = 0; e < out.size(); ++e) {
    const BoxLeaves<T> leaf{bb.x[e], bb.y[e], bb.z[e], t, inputs.params};
    for (const Instr& in : tape.instrs) {
      I r = I::empty();
      ia::Tri rb = ia::Tri::False;
      ir::interval_step(in, v[in.a], v[in.b], v[in.c], bv[in.a], bv[in.b], leaf, r, rb);
      if (record) record_choice(in, v[in.a], v[in.b], bv[in.a], choices);
      v[in.out] = r;
      bv[in.out] = rb;
    }
    out[e] = v[tape.results[0]];
  }
}

template void Vm::boxes<double>(const Tape&, render::BoxBatch<double>, std::span<ia::Interval<double>>,
                                const Inputs&, std::span<std::uint8_t>);
template void Vm::boxes<float>(const Tape&, render::BoxBatch<float>, std::span<ia::Interval<float>>,
                               const Inputs&, std::span<std::uint8_t>);

}  // namespace csg::eval
