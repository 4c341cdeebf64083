#pragma once
// One op of a tape, dispatched from Ops.def's interval column: the function
// it names is called in csg::ia (intervals: the box interpreter, the tape
// VM's double, float and 8-lane boxes) or in csg::dual (forward-mode
// gradients: the interpreter's and the tape VM's). The formulas live once, in
// the runtime (csg/interval.hpp, csg/dual.hpp, which the generated kernels
// include too), and an op added to Ops.def needs no case here.
//
// Step has op and iimm. Leaf has one member function per IA_LEAF / IA_TRI0
// name (constant, x, y, z, t, param, bconst), given the step: the evaluator's
// inputs. The result goes to r (numbers) or rb (truths); the other is left.
#include "compiler/ir/ir.hpp"
#include "csg/dual.hpp"
#include "csg/interval.hpp"

namespace csg::ir {

// I: ia::Interval<T> or ia::Interval8f; Tri: ia::Tri or ia::Tri8.
template <class I, class Tri, class Step, class Leaf>
[[gnu::always_inline]] inline void interval_step(const Step& s, const I& a, const I& b, const I& c, const Tri& p,
                                                 const Tri& q, const Leaf& leaf, I& r, Tri& rb) {
#define CSG_STEP_LIB ia
#include "compiler/ir/op_step_body.inc"
#undef CSG_STEP_LIB
}

// Booleans are plain bools over the values.
template <class T, class Step, class Leaf>
[[gnu::always_inline]] inline void dual_step(const Step& s, const dual::Dual<T>& a, const dual::Dual<T>& b,
                                             const dual::Dual<T>& c, bool p, bool q, const Leaf& leaf,
                                             dual::Dual<T>& r, bool& rb) {
#define CSG_STEP_LIB dual
#include "compiler/ir/op_step_body.inc"
#undef CSG_STEP_LIB
}

}  // namespace csg::ir
