#pragma once
// Point semantics of the ops on IEEE numbers, shared by the interpreter,
// constant folding and the generated C++ kernels so all give the same answer:
// the definitions live in the runtime (csg/point_ops.hpp, docs/ir.md).
#include "csg/point_ops.hpp"

namespace csg::ir::scalar {
using namespace csg::point;
}  // namespace csg::ir::scalar
