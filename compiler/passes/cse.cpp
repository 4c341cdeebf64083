#include <bit>
#include <unordered_map>
#include <vector>

#include "compiler/passes/passes.hpp"
#include "compiler/passes/rewrite.hpp"

namespace csg::passes {
namespace {

// Exactly commutative in IEEE arithmetic and over intervals. min/max are not
// listed: at a tie they return their first operand, which matters for -0/+0.
bool commutative(ir::Op op) {
  return op == ir::Op::Add || op == ir::Op::Mul || op == ir::Op::Eq || op == ir::Op::Ne ||
         op == ir::Op::And || op == ir::Op::Or;
}

struct Key {
  ir::Op op;
  ir::ValueId a, b, c;
  std::uint64_t imm, lo, hi;
  std::int64_t iimm;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.op);
    for (std::uint64_t v : {std::uint64_t{k.a}, std::uint64_t{k.b}, std::uint64_t{k.c}, k.imm, k.lo, k.hi,
                            static_cast<std::uint64_t>(k.iimm)})
      h = (h ^ v) * 0x100000001B3ull + (h >> 29);
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

// A duplicate is replaced by its first occurrence; dce then drops it, so a
// second run finds nothing to do.
bool cse(ir::Function& fn) {
  Replacements repl(fn.instrs.size());
  std::unordered_map<Key, ir::ValueId, KeyHash> seen;
  bool changed = false;
  for (std::size_t i = 0; i < fn.instrs.size(); ++i) {
    ir::Instr& in = fn.instrs[i];
    changed |= repl.apply(in);
    if (commutative(in.op) && in.args[1] < in.args[0]) {
      std::swap(in.args[0], in.args[1]);
      changed = true;
    }
    const Key k{in.op, in.args[0], in.args[1], in.args[2], std::bit_cast<std::uint64_t>(in.imm),
                std::bit_cast<std::uint64_t>(in.lo), std::bit_cast<std::uint64_t>(in.hi), in.iimm};
    auto [it, fresh] = seen.emplace(k, static_cast<ir::ValueId>(i));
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
