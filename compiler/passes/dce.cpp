#include "compiler/ir/liveness.hpp"
#include "compiler/passes/passes.hpp"

namespace csg::passes {

bool dce(ir::Function& fn) { return ir::remove_dead(fn); }

}  // namespace csg::passes
