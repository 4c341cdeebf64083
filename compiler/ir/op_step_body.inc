// The body of interval_step and dual_step (op_step.hpp): a switch over every
// op of Ops.def, calling its function in the namespace CSG_STEP_LIB names;
// a leaf row's interval is empty and falls to leaf_step (for the other rows
// that call is never reached and instantiates to nothing).
#define IA_NUM1(f) r = CSG_STEP_LIB::f(a); return
#define IA_NUM2(f) r = CSG_STEP_LIB::f(a, b); return
#define IA_NUM3(f) r = CSG_STEP_LIB::f(a, b, c); return
#define IA_POWN(f) r = CSG_STEP_LIB::f(a, static_cast<long>(s.iimm)); return
#define IA_CMP(f) rb = CSG_STEP_LIB::f(a, b); return
#define IA_TRI1(f) rb = CSG_STEP_LIB::f(p); return
#define IA_TRI2(f) rb = CSG_STEP_LIB::f(p, q); return
#define IA_SELECT(f) r = CSG_STEP_LIB::f(p, b, c); return
#define IA_LEAF
#define OP(id, name, arity, result, operands, commutes, infix, interval, meaning) \
  case Op::id:                                                                  \
    interval;                                                                   \
    leaf_step<Op::id>(s, leaf, r, rb);                                          \
    return;
switch (s.op) {
#include "compiler/ir/Ops.def"
}
#include "compiler/ir/ia_dispatch_undef.inc"
