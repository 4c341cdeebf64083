// Forward-mode gradients, one point at a time: csg::dual's formulas through
// the interpreter's dispatch (compiler/ir/op_step.hpp), so bit-equal to it.
#include <algorithm>
#include <bit>

#include "compiler/eval/vm.hpp"
#include "compiler/ir/op_step.hpp"

namespace csg::eval {
namespace {

// x, y, z vary; t and params are constants.
template <class T> struct DualLeaves {
  T px, py, pz, pt;
  std::span<const double> params;
  dual::Dual<T> constant(const Instr& s) const { return dual::konst(static_cast<T>(s.imm)); }
  dual::Dual<T> x(const Instr&) const { return dual::var_x(px); }
  dual::Dual<T> y(const Instr&) const { return dual::var_y(py); }
  dual::Dual<T> z(const Instr&) const { return dual::var_z(pz); }
  dual::Dual<T> t(const Instr&) const { return dual::konst(pt); }
  dual::Dual<T> param(const Instr& s) const {
    return dual::konst(static_cast<T>(params[static_cast<std::size_t>(s.iimm)]));
  }
  bool bconst(const Instr& s) const { return s.iimm != 0; }
};

}  // namespace

template <class T>
void Vm::gradients(const Tape& tape, render::PointBatch<T> pb, std::span<render::FieldGradient<T>> out,
                   const Inputs& in) {
  using D = dual::Dual<T>;  // the slots' Dual has its layout; booleans are 0/1 values there
  std::vector<Dual<T>>& slots = [this]() -> std::vector<Dual<T>>& {
    if constexpr (std::is_same_v<T, double>) return duals_d_;
    else return duals_f_;
  }();
  slots.resize(std::max<std::size_t>(tape.num_slots, 1));
  Dual<T>* v = slots.data();
  const T t = static_cast<T>(in.t);
  for (std::size_t e = 0; e < out.size(); ++e) {
    const DualLeaves<T> leaf{pb.x[e], pb.y[e], pb.z[e], t, in.params};
    for (const Instr& st : tape.instrs) {
      D r = dual::konst(T(0));
      bool rb = false;
      ir::dual_step(st, std::bit_cast<D>(v[st.a]), std::bit_cast<D>(v[st.b]), std::bit_cast<D>(v[st.c]),
                    v[st.a].v != 0, v[st.b].v != 0, leaf, r, rb);
      if (rb) r = dual::konst(T(1));  // a truth: true is 1; false, the 0 r starts as
      v[st.out] = std::bit_cast<Dual<T>>(r);
    }
    const Dual<T>& f = v[tape.results[0]];
    out[e] = {f.v, f.dx, f.dy, f.dz};
  }
}

template void Vm::gradients<double>(const Tape&, render::PointBatch<double>,
                                    std::span<render::FieldGradient<double>>, const Inputs&);
template void Vm::gradients<float>(const Tape&, render::PointBatch<float>, std::span<render::FieldGradient<float>>,
                                   const Inputs&);

}  // namespace csg::eval
