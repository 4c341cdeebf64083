// Point values, 8 lanes per instruction (32 for batches that fill them: one
// dispatch per 32 points, as a 2D renderer's pixel rows do): the
// interpreter's point dispatch (ir::point_step, csg::point's formulas), lane
// by lane.
#include <algorithm>
#include <cmath>

#include "compiler/eval/vm.hpp"
#include "compiler/ir/op_step.hpp"
#include "compiler/support/internal_error.hpp"

namespace csg::eval {
namespace {

constexpr std::size_t kLanes = 8, kWideLanes = 32;

// Lane l's leaves.
template <class T> struct LaneLeaves {
  const T* px;
  const T* py;
  const T* pz;
  T pt;
  std::span<const double> params;
  std::size_t l;
  T constant(const Instr& in) const { return static_cast<T>(in.imm); }
  T x(const Instr&) const { return px[l]; }
  T y(const Instr&) const { return py[l]; }
  T z(const Instr&) const { return pz[l]; }
  T t(const Instr&) const { return pt; }
  T param(const Instr& in) const { return static_cast<T>(params[static_cast<std::size_t>(in.iimm)]); }
  bool bconst(const Instr& in) const { return in.iimm != 0; }
};

// An instruction whose op is a compile-time constant, so that point_step's
// switch folds away and each op's lane loop is straight code.
template <ir::Op kOp> struct FixedInstr : Instr {
  static constexpr ir::Op op = kOp;
};

template <std::size_t W, class T>
void run_block(const Tape& tape, T* slots, const T* x, const T* y, const T* z, T t, std::span<const double> params) {
  for (const Instr& in : tape.instrs) {
    const T* a = slots + in.a * W;
    const T* b = slots + in.b * W;
    const T* c = slots + in.c * W;
    T* r = slots + in.out * W;
    ir::visit_op(in.op, [&](auto op) {
      FixedInstr<op.value> fixed;
      static_cast<Instr&>(fixed) = in;
      // Each lane reads its operands before writing: out may share a slot with an operand.
      for (std::size_t l = 0; l < W; ++l) {
        T v = T(0);
        bool truth = false;
        ir::point_step(fixed, a[l], b[l], c[l], a[l] != 0, b[l] != 0, LaneLeaves<T>{x, y, z, t, params, l}, v,
                       truth);
        if constexpr (ir::gives_truth(op.value)) r[l] = truth ? T(1) : T(0);  // truths are 1 and 0 in the slots
        else r[l] = v;
      }
    });
  }
}

}  // namespace

template <class T>
void Vm::points(const Tape& tape, std::size_t result, render::PointBatch<T> p, std::span<T> out, const Inputs& in) {
  CSG_CHECK(result < tape.num_results, "tape result out of range");
  std::vector<T>& slots = [this]() -> std::vector<T>& {
    if constexpr (std::is_same_v<T, double>) return points_d_;
    else return points_f_;
  }();
  const std::size_t n = out.size();
  // Wide blocks while a whole one is left, then blocks of 8 (a short last
  // one repeats its last point): a batch of 8 costs what it did.
  slots.resize(std::max<std::size_t>(tape.num_slots, 1) * (n >= kWideLanes ? kWideLanes : kLanes));
  const std::uint32_t root = tape.results[result];
  const T t = static_cast<T>(in.t);
  std::size_t start = 0;
  for (; n - start >= kWideLanes; start += kWideLanes) {
    run_block<kWideLanes>(tape, slots.data(), p.x.data() + start, p.y.data() + start, p.z.data() + start, t,
                          in.params);
    std::copy_n(slots.data() + root * kWideLanes, kWideLanes, out.begin() + static_cast<std::ptrdiff_t>(start));
  }
  for (; start < n; start += kLanes) {
    T x[kLanes], y[kLanes], z[kLanes];
    const std::size_t count = std::min(kLanes, n - start);
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::size_t i = start + std::min(l, count - 1);  // short blocks repeat the last point
      x[l] = p.x[i];
      y[l] = p.y[i];
      z[l] = p.z[i];
    }
    run_block<kLanes>(tape, slots.data(), x, y, z, t, in.params);
    std::copy_n(slots.data() + root * kLanes, count, out.begin() + static_cast<std::ptrdiff_t>(start));
  }
}

template void Vm::points<double>(const Tape&, std::size_t, render::PointBatch<double>, std::span<double>,
                                 const Inputs&);
template void Vm::points<float>(const Tape&, std::size_t, render::PointBatch<float>, std::span<float>,
                                const Inputs&);

}  // namespace csg::eval
