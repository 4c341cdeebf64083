#include <utility>
#include <vector>

#include "compiler/passes/passes.hpp"

namespace csg::passes {

bool dce(ir::Function& fn) {
  const std::size_t n = fn.instrs.size();
  if (n == 0) return false;
  std::vector<bool> live(n, false);
  for (ir::ValueId r : std::as_const(fn).results()) live[r] = true;
  for (std::size_t i = n; i-- > 0;) {
    if (!live[i]) continue;
    const ir::Instr& in = fn.instrs[i];
    for (int k = 0; k < ir::op_info(in.op).arity; ++k) live[in.args[k]] = true;
  }
  std::vector<ir::ValueId> id(n, 0);
  std::vector<ir::Instr> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!live[i]) continue;
    ir::Instr in = fn.instrs[i];
    for (int k = 0; k < ir::op_info(in.op).arity; ++k) in.args[k] = id[in.args[k]];
    id[i] = static_cast<ir::ValueId>(out.size());
    out.push_back(in);
  }
  const bool changed = out.size() != n;
  fn.instrs = std::move(out);
  for (ir::ValueId* r : fn.results()) *r = id[*r];
  return changed;
}

}  // namespace csg::passes
