// Float boxes, 8 per pass in Interval8f lanes (csg/interval_simd.hpp: AVX2
// when this file is built with it, CSG_EVAL_AVX2). Interval8f is bit-exact
// with Intervalf lane by lane, so this equals Vm::boxes<float>.
#include <algorithm>
#include <vector>

#include "compiler/eval/vm.hpp"
#include "compiler/support/internal_error.hpp"
#include "csg/interval/simd_blend.hpp"
#include "csg/interval_simd.hpp"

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
}  // namespace

void Vm::boxes8(const Tape& tape, render::BoxBatch<float> bb, std::span<ia::Interval<float>> out,
                const Inputs& inputs) {
  using I8 = ia::Interval8f;
  if (!lanes8_) lanes8_.reset(new Lanes8Scratch);
  const std::size_t slots = std::max<std::size_t>(tape.num_slots, 1);
  lanes8_->num.resize(slots);
  lanes8_->tri.resize(slots, tri_const(false));
  I8* v = lanes8_->num.data();
  ia::Tri8* bv = lanes8_->tri.data();
  const I8 t = I8::broadcast(enclose<float>(inputs.t, inputs.t));
  const ia::Tri8 yes = tri_const(true), no = tri_const(false);
  const std::size_t n = out.size();
  for (std::size_t start = 0; start < n; start += kLanes) {
    const std::size_t count = std::min<std::size_t>(kLanes, n - start);
    const I8 x = gather(bb.x, start, count), y = gather(bb.y, start, count), z = gather(bb.z, start, count);
    for (const Instr& in : tape.instrs) {
      const I8& a = v[in.a];
      const I8& b = v[in.b];
      const I8& c = v[in.c];
      const ia::Tri8& p = bv[in.a];
      const ia::Tri8& q = bv[in.b];
      I8 r = I8::empty();
      ia::Tri8 rb = no;
      switch (in.op) {
        case ir::Op::Const: r = I8::broadcast({in.flo, in.fhi}); break;
        case ir::Op::X: r = x; break;
        case ir::Op::Y: r = y; break;
        case ir::Op::Z: r = z; break;
        case ir::Op::T: r = t; break;
        case ir::Op::Param: {
          const double value = inputs.params[static_cast<std::size_t>(in.iimm)];
          r = I8::broadcast(enclose<float>(value, value));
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
        case ir::Op::Min: r = ia::min(a, b); break;
        case ir::Op::Max: r = ia::max(a, b); break;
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
        case ir::Op::BConst: rb = in.iimm != 0 ? yes : no; break;
        case ir::Op::And: rb = ia::tri_and(p, q); break;
        case ir::Op::Or: rb = ia::tri_or(p, q); break;
        case ir::Op::Not: rb = ia::tri_not(p); break;
        case ir::Op::Select: r = ia::select(p, b, c); break;
      }
      v[in.out] = r;
      bv[in.out] = rb;
    }
    float lo[kLanes], hi[kLanes];
    v[tape.results[0]].store(lo, hi);
    for (std::size_t l = 0; l < count; ++l) out[start + l] = {lo[l], hi[l]};
  }
}

bool vm_uses_avx2() { return CSG_IA_SIMD_AVX2 != 0; }

}  // namespace csg::eval
