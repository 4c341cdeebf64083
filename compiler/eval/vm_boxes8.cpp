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

// The per-lane (libm-based) ops on a short pass: only the first `count`
// lanes are computed; the rest repeat the last one, as every value of the
// pass does (its lanes past count repeat the last box). The same bits as the
// full 8-lane op at a fraction of the cost (a renderer's packets are often
// part full, its region boxes one box).
template <class F> ia::Interval8f per_lane(std::size_t count, ia::Interval8f x, ia::Interval8f y, F f) {
  float l[kLanes], h[kLanes], m[kLanes], n[kLanes];
  x.store(l, h);
  y.store(m, n);
  for (std::size_t i = 0; i < static_cast<std::size_t>(kLanes); ++i) {
    if (i < count) {
      const ia::Intervalf r = f(ia::Intervalf{l[i], h[i]}, ia::Intervalf{m[i], n[i]});
      l[i] = r.lo;
      h[i] = r.hi;
    } else {
      l[i] = l[count - 1];
      h[i] = h[count - 1];
    }
  }
  return ia::Interval8f::load(l, h);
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
    const bool full = count == static_cast<std::size_t>(kLanes);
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
        case ir::Op::Pown: {
          const long e = static_cast<long>(in.iimm);
          r = full ? ia::pown(a, e) : per_lane(count, a, a, [e](ia::Intervalf u, ia::Intervalf) { return ia::pown(u, e); });
          break;
        }
        case ir::Op::Pow: r = full ? ia::pow(a, b) : per_lane(count, a, b, [](ia::Intervalf u, ia::Intervalf w) { return ia::pow(u, w); }); break;
        case ir::Op::Sqrt: r = ia::sqrt(a); break;
        case ir::Op::Cbrt: r = full ? ia::cbrt(a) : per_lane(count, a, a, [](ia::Intervalf u, ia::Intervalf) { return ia::cbrt(u); }); break;
        case ir::Op::Exp: r = full ? ia::exp(a) : per_lane(count, a, a, [](ia::Intervalf u, ia::Intervalf) { return ia::exp(u); }); break;
        case ir::Op::Log: r = full ? ia::log(a) : per_lane(count, a, a, [](ia::Intervalf u, ia::Intervalf) { return ia::log(u); }); break;
        case ir::Op::Sin: r = full ? ia::sin(a) : per_lane(count, a, a, [](ia::Intervalf u, ia::Intervalf) { return ia::sin(u); }); break;
        case ir::Op::Cos: r = full ? ia::cos(a) : per_lane(count, a, a, [](ia::Intervalf u, ia::Intervalf) { return ia::cos(u); }); break;
        case ir::Op::Tan: r = full ? ia::tan(a) : per_lane(count, a, a, [](ia::Intervalf u, ia::Intervalf) { return ia::tan(u); }); break;
        case ir::Op::Atan2: r = full ? ia::atan2(a, b) : per_lane(count, a, b, [](ia::Intervalf u, ia::Intervalf w) { return ia::atan2(u, w); }); break;
        case ir::Op::Abs: r = ia::abs(a); break;
        case ir::Op::Sign: r = full ? ia::sign(a) : per_lane(count, a, a, [](ia::Intervalf u, ia::Intervalf) { return ia::sign(u); }); break;
        case ir::Op::Min: r = ia::min(a, b); break;
        case ir::Op::Max: r = ia::max(a, b); break;
        case ir::Op::Floor: r = ia::floor(a); break;
        case ir::Op::Fract: r = full ? ia::fract(a) : per_lane(count, a, a, [](ia::Intervalf u, ia::Intervalf) { return ia::fract(u); }); break;
        case ir::Op::Mod: r = full ? ia::mod(a, b) : per_lane(count, a, b, [](ia::Intervalf u, ia::Intervalf w) { return ia::mod(u, w); }); break;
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
