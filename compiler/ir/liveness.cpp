#include "compiler/ir/liveness.hpp"

#include <string>
#include <utility>

#include "compiler/support/internal_error.hpp"

namespace csg::ir {

std::vector<bool> live_values(const Function& fn, std::span<const ValueId> roots) {
  const std::size_t n = fn.instrs.size();
  std::vector<bool> live(n, false);
  for (ValueId r : roots) {
    CSG_CHECK(r < n, "result out of range in scene " + fn.name);
    live[r] = true;
  }
  for (std::size_t i = n; i-- > 0;) {
    if (!live[i]) continue;
    const Instr& in = fn.instrs[i];
    CSG_CHECK(static_cast<int>(in.op) < kOpCount, "bad op in scene " + fn.name);
    for (int k = 0; k < op_info(in.op).arity; ++k) {
      const ValueId a = in.args[k];
      CSG_CHECK(a < i, "operand not defined before use in scene " + fn.name);
      live[a] = true;
    }
  }
  return live;
}

bool remove_dead(Function& fn) {
  const std::size_t n = fn.instrs.size();
  if (n == 0) return false;
  const std::vector<bool> live = live_values(fn, std::as_const(fn).results());
  std::vector<ValueId> id(n, 0);
  std::vector<Instr> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!live[i]) continue;
    Instr in = fn.instrs[i];
    for (int k = 0; k < op_info(in.op).arity; ++k) in.args[k] = id[in.args[k]];
    id[i] = static_cast<ValueId>(out.size());
    out.push_back(in);
  }
  const bool changed = out.size() != n;
  fn.instrs = std::move(out);
  for (ValueId* r : fn.results()) *r = id[*r];
  return changed;
}

}  // namespace csg::ir
