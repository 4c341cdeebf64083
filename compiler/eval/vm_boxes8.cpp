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
    const BoxLeaves8 leaf{x, y, z, t, inputs.params, yes, no};
    for (const Instr& in : tape.instrs) {
      I8 r = I8::empty();
      ia::Tri8 rb = no;
      ir::interval_step(in, v[in.a], v[in.b], v[in.c], bv[in.a], bv[in.b], leaf, r, rb);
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
