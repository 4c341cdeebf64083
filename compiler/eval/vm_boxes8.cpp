// Float boxes, 8 per pass in Interval8f lanes (csg/interval_simd.hpp: AVX2
// when this file is built with it, CSG_EVAL_AVX2). Interval8f is bit-exact
// with Intervalf lane by lane, and the ops go through the same dispatch
// (compiler/ir/op_step.hpp), so this equals Vm::boxes<float>.
#include <algorithm>
#include <vector>

#include "compiler/eval/vm.hpp"
#include "compiler/support/internal_error.hpp"
#include "csg/interval/simd_blend.hpp"
#include "csg/interval_simd.hpp"
// After the Interval8f overloads: the dispatch names them qualified (csg::ia::f).
#include "compiler/ir/op_step.hpp"

namespace csg::eval {

struct Lanes8Scratch {
  std::vector<ia::Interval8f> num;
  std::vector<ia::Tri8> tri;
};
void Lanes8ScratchDelete::operator()(Lanes8Scratch* p) const noexcept { delete p; }

namespace {
constexpr int kLanes = ia::lanes::kLanes;

ia::Tri8 tri_const(bool b) {
  const ia::lanes::F8 z = ia::lanes::set1(0.0f);
  const ia::lanes::M8 yes = ia::lanes::eq(z, z), no = ia::lanes::lt(z, z);
  return b ? ia::Tri8{yes, no} : ia::Tri8{no, yes};
}

ia::Interval8f gather(std::span<const ia::Interval<float>> v, std::size_t start, std::size_t count) {
  float lo[kLanes], hi[kLanes];
  for (std::size_t l = 0; l < static_cast<std::size_t>(kLanes); ++l) {
    const ia::Interval<float> e = v[start + std::min(l, count - 1)];  // short passes repeat the last box
    lo[l] = e.lo;
    hi[l] = e.hi;
  }
  return ia::Interval8f::load(lo, hi);
}

// The leaves of 8 boxes: constants and params broadcast to every lane.
struct BoxLeaves8 {
  ia::Interval8f px, py, pz, pt;
  std::span<const double> params;
  ia::Tri8 yes, no;
  ia::Interval8f constant(const Instr& s) const { return ia::Interval8f::broadcast({s.flo, s.fhi}); }
  ia::Interval8f x(const Instr&) const { return px; }
  ia::Interval8f y(const Instr&) const { return py; }
  ia::Interval8f z(const Instr&) const { return pz; }
  ia::Interval8f t(const Instr&) const { return pt; }
  ia::Interval8f param(const Instr& s) const {
    const double value = params[static_cast<std::size_t>(s.iimm)];
    return ia::Interval8f::broadcast(enclose<float>(value, value));
  }
  ia::Tri8 bconst(const Instr& s) const { return s.iimm != 0 ? yes : no; }
};

// Whether Interval8f computes the op lane by lane with the scalar Intervalf
// code (csg/interval_simd.hpp: the libm-based functions; pown, sign, fract,
// trunc and mod are 8-lane code).
constexpr bool lane_by_lane(ir::Op op) {
  switch (op) {
    case ir::Op::Pow: case ir::Op::Cbrt: case ir::Op::Exp: case ir::Op::Log:
    case ir::Op::Sin: case ir::Op::Cos: case ir::Op::Tan: case ir::Op::Atan2:
    case ir::Op::Asin: case ir::Op::Acos: case ir::Op::Atan:
    case ir::Op::Sinh: case ir::Op::Cosh: case ir::Op::Tanh: case ir::Op::Log10:
      return true;
    case ir::Op::Const: case ir::Op::X: case ir::Op::Y: case ir::Op::Z: case ir::Op::T: case ir::Op::Param:
    case ir::Op::Add: case ir::Op::Sub: case ir::Op::Mul: case ir::Op::Div: case ir::Op::Neg:
    case ir::Op::Recip: case ir::Op::Sqr: case ir::Op::Sqrt: case ir::Op::Abs: case ir::Op::Min:
    case ir::Op::Max: case ir::Op::Floor: case ir::Op::Ceil: case ir::Op::Lt: case ir::Op::Le:
    case ir::Op::Gt: case ir::Op::Ge: case ir::Op::Eq: case ir::Op::Ne: case ir::Op::BConst:
    case ir::Op::And: case ir::Op::Or: case ir::Op::Not: case ir::Op::Select: case ir::Op::RUnion:
    case ir::Op::SmoothUnion: case ir::Op::PaskoUnion: case ir::Op::Pown: case ir::Op::Sign: case ir::Op::Fract:
    case ir::Op::Trunc: case ir::Op::Mod:
      return false;
  }
  return false;
}

// The leaves of a scalar step: lane_by_lane ops have operands, never leaves.
struct NoLeaves {
  [[noreturn]] static void reached() { throw InternalError("vm boxes8: a leaf in a lane-by-lane step"); }
  ia::Intervalf constant(const Instr&) const { reached(); }
  ia::Intervalf x(const Instr&) const { reached(); }
  ia::Intervalf y(const Instr&) const { reached(); }
  ia::Intervalf z(const Instr&) const { reached(); }
  ia::Intervalf t(const Instr&) const { reached(); }
  ia::Intervalf param(const Instr&) const { reached(); }
  ia::Tri bconst(const Instr&) const { reached(); }
};

// A lane-by-lane op on a short pass: only the first `count` lanes are
// computed; the rest repeat the last one, as every value of the pass does
// (its lanes past count repeat the last box). The same bits as the full op at
// a fraction of the cost (a renderer's packets are often part full, its
// region boxes one box).
ia::Interval8f short_pass(const Instr& in, std::size_t count, ia::Interval8f x, ia::Interval8f y) {
  float l[kLanes], h[kLanes], m[kLanes], n[kLanes];
  x.store(l, h);
  y.store(m, n);
  for (std::size_t i = 0; i < static_cast<std::size_t>(kLanes); ++i) {
    if (i < count) {
      const ia::Intervalf a{l[i], h[i]}, b{m[i], n[i]};
      ia::Intervalf r = ia::Intervalf::empty();
      ia::Tri rb = ia::Tri::False;
      ir::interval_step(in, a, b, a, rb, rb, NoLeaves{}, r, rb);
      l[i] = r.lo;
      h[i] = r.hi;
    } else {
      l[i] = l[count - 1];
      h[i] = h[count - 1];
    }
  }
  return ia::Interval8f::load(l, h);
}

// The lanes of m as bits (lane l: bit l).
std::uint8_t lane_bits(ia::lanes::M8 m) {
  unsigned bits = 0;
  for (int l = 0; l < kLanes; ++l) bits |= static_cast<unsigned>(ia::lanes::lane(m, l)) << l;
  return static_cast<std::uint8_t>(bits);
}

// The lanes where a min, max or select takes each side (vm_boxes.cpp's
// min_choice, max_choice, select_choice, lane by lane) as LaneChoices' bit
// planes: read before the result is written, which may share an operand's
// slot.
void record_choice(const Instr& in, const ia::Interval8f& a, const ia::Interval8f& b, const ia::Tri8& p,
                   std::array<std::uint8_t, 2>& planes) {
  using namespace ia::lanes;
  static_assert(kOperand0 == 1 && kOperand1 == 2 && kOperand2 == 3, "the planes are a Choice's two bits");
  if (in.op == ir::Op::Select) {  // true: operand 1 (plane 1), false: operand 2 (both)
    const std::uint8_t t = lane_bits(p.t), f = lane_bits(p.f);
    planes = {f, static_cast<std::uint8_t>(t | f)};
    return;
  }
  const M8 defined = le(a.lo, a.hi) & le(b.lo, b.hi);  // false for empty and NaN bounds
  const bool min = in.op == ir::Op::Min;
  const M8 first = defined & (min ? le(a.hi, b.lo) : le(b.hi, a.lo));
  const M8 second = defined & (min ? lt(b.hi, a.lo) : lt(a.hi, b.lo));
  planes = {lane_bits(first), lane_bits(second)};  // operand 0: plane 0, operand 1: plane 1
}

bool is_choice(ir::Op op) { return op == ir::Op::Min || op == ir::Op::Max || op == ir::Op::Select; }

// One pass of up to 8 boxes over the tape; with kRecord, the choices into
// planes (a pair per instruction).
template <bool kRecord>
void run_pass(const Tape& tape, ia::Interval8f* v, ia::Tri8* bv, const BoxLeaves8& leaf, std::size_t count,
              std::array<std::uint8_t, 2>* planes) {
  using I8 = ia::Interval8f;
  const bool full = count == static_cast<std::size_t>(kLanes);
  const std::size_t n = tape.instrs.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Instr& in = tape.instrs[i];
    if constexpr (kRecord) {
      if (is_choice(in.op)) record_choice(in, v[in.a], v[in.b], bv[in.a], planes[i]);
    }
    I8 r = I8::empty();
    ia::Tri8 rb = leaf.no;
    if (!full && lane_by_lane(in.op)) r = short_pass(in, count, v[in.a], v[in.b]);
    else ir::interval_step(in, v[in.a], v[in.b], v[in.c], bv[in.a], bv[in.b], leaf, r, rb);
    v[in.out] = r;
    bv[in.out] = rb;
  }
}
}  // namespace

void Vm::boxes8(const Tape& tape, render::BoxBatch<float> bb, std::span<ia::Interval<float>> out,
                const Inputs& inputs, LaneChoices* record) {
  using I8 = ia::Interval8f;
  if (!lanes8_) lanes8_.reset(new Lanes8Scratch);
  const std::size_t slots = std::max<std::size_t>(tape.num_slots, 1);
  lanes8_->num.resize(slots);
  lanes8_->tri.resize(slots, tri_const(false));
  I8* v = lanes8_->num.data();
  ia::Tri8* bv = lanes8_->tri.data();
  const I8 t = I8::broadcast(enclose<float>(inputs.t, inputs.t));
  const ia::Tri8 yes = tri_const(true), no = tri_const(false);
  const std::size_t n = out.size(), length = tape.instrs.size();
  if (record) {
    const std::size_t passes = (n + kLanes - 1) / kLanes;
    record->tape = &tape;
    record->boxes.resize(n);
    for (std::size_t e = 0; e < n; ++e) record->boxes[e] = {bb.x[e], bb.y[e], bb.z[e]};
    record->planes.assign(passes * length, {});
  }
  for (std::size_t start = 0; start < n; start += kLanes) {
    const std::size_t count = std::min<std::size_t>(kLanes, n - start);
    const I8 x = gather(bb.x, start, count), y = gather(bb.y, start, count), z = gather(bb.z, start, count);
    const BoxLeaves8 leaf{x, y, z, t, inputs.params, yes, no};
    if (record) {
      const std::size_t at = start / kLanes * length;
      run_pass<true>(tape, v, bv, leaf, count, record->planes.data() + at);
    } else {
      run_pass<false>(tape, v, bv, leaf, count, nullptr);
    }
    float lo[kLanes], hi[kLanes];
    v[tape.results[0]].store(lo, hi);
    for (std::size_t l = 0; l < count; ++l) out[start + l] = {lo[l], hi[l]};
  }
}

void LaneChoices::of_box(std::size_t e, std::span<const std::uint32_t> at, std::span<std::uint8_t> out) const {
  const std::size_t length = tape ? tape->instrs.size() : 0;
  CSG_CHECK(tape && e < boxes.size() && (at.empty() || at.size() == length) && out.size() >= length,
            "no recorded box to read choices from");
  const std::array<std::uint8_t, 2>* p = planes.data() + e / kLanes * length;
  const unsigned lane = e % kLanes;
  const auto choice = [&](std::size_t i) {
    const unsigned low = p[i][0], high = p[i][1];
    return static_cast<std::uint8_t>(((low >> lane) & 1u) | (((high >> lane) & 1u) << 1));
  };
  if (at.empty()) {
    for (std::size_t i = 0; i < length; ++i) out[i] = choice(i);
  } else {
    for (std::size_t i = 0; i < length; ++i) out[at[i]] = choice(i);
  }
}

bool vm_uses_avx2() { return CSG_IA_SIMD_AVX2 != 0; }

}  // namespace csg::eval
