// Interval boxes one at a time, in float or double: the interpreter's
// BoxEvaluator formulas (compiler/ir/interpreter.cpp), plus the record of
// which side each min, max and select took over the box.
#include <algorithm>

#include "compiler/eval/vm.hpp"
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
  const auto tri = [](bool b) { return b ? ia::Tri::True : ia::Tri::False; };
  I* v = num.data();
  ia::Tri* bv = tri_.data();
  for (std::size_t e = 0; e < out.size(); ++e) {
    const I x = bb.x[e], y = bb.y[e], z = bb.z[e];
    for (const Instr& in : tape.instrs) {
      const I a = v[in.a], b = v[in.b], c = v[in.c];
      const ia::Tri p = bv[in.a], q = bv[in.b];
      I r = I::empty();
      ia::Tri rb = ia::Tri::False;
      switch (in.op) {
        case ir::Op::Const:
          if constexpr (std::is_same_v<T, double>) r = I::of(in.lo, in.hi);
          else r = {in.flo, in.fhi};
          break;
        case ir::Op::X: r = x; break;
        case ir::Op::Y: r = y; break;
        case ir::Op::Z: r = z; break;
        case ir::Op::T: r = t; break;
        case ir::Op::Param: {
          const double value = inputs.params[static_cast<std::size_t>(in.iimm)];
          r = enclose<T>(value, value);
          break;
        }
        case ir::Op::Add: r = ia::add(a, b); break;
        case ir::Op::Sub: r = ia::sub(a, b); break;
        case ir::Op::Mul: r = ia::mul(a, b); break;
        case ir::Op::Div: r = ia::div(a, b); break;
        case ir::Op::Neg: r = ia::neg(a); break;
        case ir::Op::Recip: r = ia::recip(a); break;
        case ir::Op::Sqr: r = ia::sqr(a); break;
        case ir::Op::Pown: r = ia::pown(a, static_cast<long>(in.iimm)); break;
        case ir::Op::Pow: r = ia::pow(a, b); break;
        case ir::Op::Sqrt: r = ia::sqrt(a); break;
        case ir::Op::Cbrt: r = ia::cbrt(a); break;
        case ir::Op::Exp: r = ia::exp(a); break;
        case ir::Op::Log: r = ia::log(a); break;
        case ir::Op::Sin: r = ia::sin(a); break;
        case ir::Op::Cos: r = ia::cos(a); break;
        case ir::Op::Tan: r = ia::tan(a); break;
        case ir::Op::Atan2: r = ia::atan2(a, b); break;
        case ir::Op::Abs: r = ia::abs(a); break;
        case ir::Op::Sign: r = ia::sign(a); break;
        case ir::Op::Min:
          r = ia::min(a, b);
          if (record) choices[in.ssa] = min_choice(a, b);
          break;
        case ir::Op::Max:
          r = ia::max(a, b);
          if (record) choices[in.ssa] = max_choice(a, b);
          break;
        case ir::Op::Floor: r = ia::floor(a); break;
        case ir::Op::Fract: r = ia::fract(a); break;
        case ir::Op::Mod: r = ia::mod(a, b); break;
        case ir::Op::RUnion: r = ia::r_union(a, b, c); break;
        case ir::Op::SmoothUnion: r = ia::smooth_union(a, b, c); break;
        case ir::Op::Asin: r = ia::asin(a); break;
        case ir::Op::Acos: r = ia::acos(a); break;
        case ir::Op::Atan: r = ia::atan(a); break;
        case ir::Op::Sinh: r = ia::sinh(a); break;
        case ir::Op::Cosh: r = ia::cosh(a); break;
        case ir::Op::Tanh: r = ia::tanh(a); break;
        case ir::Op::Ceil: r = ia::ceil(a); break;
        case ir::Op::Trunc: r = ia::trunc(a); break;
        case ir::Op::Log10: r = ia::log10(a); break;
        case ir::Op::Lt: rb = ia::lt(a, b); break;
        case ir::Op::Le: rb = ia::le(a, b); break;
        case ir::Op::Gt: rb = ia::gt(a, b); break;
        case ir::Op::Ge: rb = ia::ge(a, b); break;
        case ir::Op::Eq: rb = ia::eq(a, b); break;
        case ir::Op::Ne: rb = ia::ne(a, b); break;
        case ir::Op::BConst: rb = tri(in.iimm != 0); break;
        case ir::Op::And: rb = ia::tri_and(p, q); break;
        case ir::Op::Or: rb = ia::tri_or(p, q); break;
        case ir::Op::Not: rb = ia::tri_not(p); break;
        case ir::Op::Select:
          r = ia::select(p, b, c);
          if (record) choices[in.ssa] = select_choice(p);
          break;
      }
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
