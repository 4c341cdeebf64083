#include <utility>
#include <vector>

#include "compiler/ir/instr_key.hpp"

#include "compiler/passes/passes.hpp"
#include "compiler/passes/rewrite.hpp"

namespace csg::passes {

// A duplicate is replaced by its first occurrence; dce then drops it, so a
// second run finds nothing to do.
bool cse(ir::Function& fn) {
  Replacements repl(fn.instrs.size());
  ir::ValueTable seen;
  bool changed = false;
  for (std::size_t i = 0; i < fn.instrs.size(); ++i) {
    ir::Instr& in = fn.instrs[i];
    changed |= repl.apply(in);
    // Commuting ops put the lower operand first, so a + b and b + a meet.
    if (ir::op_info(in.op).commutes && in.args[1] < in.args[0]) {
      std::swap(in.args[0], in.args[1]);
      changed = true;
    }
    auto [it, fresh] = seen.emplace(ir::InstrKey::of(in), static_cast<ir::ValueId>(i));
    if (!fresh) {
      repl.to[i] = it->second;
      changed = true;
    }
  }
  repl.apply_results(fn);
  if (changed) dce(fn);
  return changed;
}

}  // namespace csg::passes
