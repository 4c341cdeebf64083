#pragma once
// Shared by the IR and pass tests: parsing helpers, bitwise module equality
// and a deterministic random DAG generator over every op of Ops.def, with
// the check that a point evaluation stayed in the reals.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/ir/builder.hpp"
#include "compiler/ir/interpreter.hpp"
#include "compiler/ir/ir.hpp"
#include "compiler/ir/parser.hpp"
#include "compiler/ir/printer.hpp"

namespace csg::ir::test {

inline Module parse_ok(std::string_view text) {
  ParseResult r = parse_module(text);
  std::string errs;
  for (const ParseError& e : r.errors) errs += format_parse_error(e) + "\n";
  EXPECT_TRUE(r.module.has_value()) << errs << "in:\n" << text;
  return r.module ? *r.module : Module{};
}

inline bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

inline bool same_module(const Module& a, const Module& b) {
  if (a.params.size() != b.params.size() || a.materials.size() != b.materials.size() ||
      a.scenes.size() != b.scenes.size())
    return false;
  for (std::size_t i = 0; i < a.params.size(); ++i) {
    const ParamInfo &p = a.params[i], &q = b.params[i];
    if (p.name != q.name || !same_bits(p.default_value, q.default_value) || !same_bits(p.lo, q.lo) ||
        !same_bits(p.hi, q.hi))
      return false;
  }
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    const MaterialInfo &p = a.materials[i], &q = b.materials[i];
    if (p.name != q.name || !same_bits(p.specular, q.specular) || !same_bits(p.shininess, q.shininess) ||
        !same_bits(p.reflect, q.reflect) || !same_bits(p.transparency, q.transparency))
      return false;
    for (int k = 0; k < 3; ++k)
      if (!same_bits(p.color[k], q.color[k])) return false;
  }
  for (std::size_t s = 0; s < a.scenes.size(); ++s) {
    const Function &f = a.scenes[s], &g = b.scenes[s];
    if (f.name != g.name || f.field != g.field || f.material != g.material ||
        f.instrs.size() != g.instrs.size() || f.bounds_declared != g.bounds_declared)
      return false;
    for (int k = 0; k < 3; ++k)
      if (!same_bits(f.bounds_lo[k], g.bounds_lo[k]) || !same_bits(f.bounds_hi[k], g.bounds_hi[k])) return false;
    for (std::size_t i = 0; i < f.instrs.size(); ++i) {
      const Instr &x = f.instrs[i], &y = g.instrs[i];
      if (x.op != y.op || !same_bits(x.imm, y.imm) || !same_bits(x.lo, y.lo) || !same_bits(x.hi, y.hi) ||
          x.iimm != y.iimm ||
          std::memcmp(x.args, y.args, sizeof x.args) != 0)
        return false;
    }
  }
  return true;
}

struct DagOptions {
  int size = 24;
  bool booleans = true;       // comparisons, logic, select
  bool smooth_only = false;   // only OpDomain::Smooth ops: differentiable almost everywhere, no domain edges
  bool allow_pow = true;
  // Percent of binary-op operands that are a fresh constant the rewrite rules
  // look for (0, -0, 1, -1, 2, 0.5), on either side.
  int rule_constant_percent = 0;
};

// How the random DAGs draw an op. Exhaustive (no default): a new op in
// Ops.def does not compile here until it is classified, and the generator
// then draws it by its Ops.def arity and operand types.
enum class OpDomain : unsigned char {
  Leaf,     // no operands: drawn as constants, coordinates, params, bconst
  Smooth,   // defined on all reals, differentiable almost everywhere
  Edged,    // a restricted domain or a pole: NaN or inf past an edge
  Stepped,  // jumps: piecewise constant parts
  Logic,    // comparisons, connectives and select
};

inline OpDomain op_domain(Op op) {
  switch (op) {
    case Op::Const: case Op::X: case Op::Y: case Op::Z: case Op::T: case Op::Param: case Op::BConst:
      return OpDomain::Leaf;
    case Op::Add: case Op::Sub: case Op::Mul: case Op::Neg: case Op::Sqr: case Op::Pown: case Op::Cbrt:
    case Op::Exp: case Op::Sin: case Op::Cos: case Op::Atan2: case Op::Abs: case Op::Min: case Op::Max:
    case Op::Atan: case Op::Sinh: case Op::Cosh: case Op::Tanh: case Op::PaskoUnion:
      return OpDomain::Smooth;
    case Op::Div: case Op::Recip: case Op::Pow: case Op::Sqrt: case Op::Log: case Op::Log10: case Op::Tan:
    case Op::Asin: case Op::Acos:
    case Op::RUnion:       // a pole at c = -1
    case Op::SmoothUnion:  // divides by c
      return OpDomain::Edged;
    case Op::Sign: case Op::Floor: case Op::Fract: case Op::Mod: case Op::Ceil: case Op::Trunc:
      return OpDomain::Stepped;
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne: case Op::And: case Op::Or:
    case Op::Not: case Op::Select:
      return OpDomain::Logic;
  }
  return OpDomain::Leaf;
}

// The ops random_module draws from, by shape, in Ops.def order.
struct OpPools {
  std::vector<Op> unary;        // F -> F (pown with a random exponent)
  std::vector<Op> multi;        // FF or FFF -> F
  std::vector<Op> compare;      // FF -> B
  std::vector<Op> connective;   // BB -> B
  std::vector<Op> negation;     // B -> B
  std::vector<Op> select;       // BFF -> F
  std::vector<Op> undrawable;   // an operand signature the generator has no case for
};

inline OpPools op_pools(const DagOptions& opt) {
  OpPools pools;
  for (int k = 0; k < kOpCount; ++k) {
    const Op op = static_cast<Op>(k);
    const OpInfo& info = op_info(op);
    const std::string operands = info.operands;
    const bool numeric = info.result == ValueType::F && operands.find('B') == std::string::npos;
    switch (op_domain(op)) {
      case OpDomain::Leaf: continue;
      case OpDomain::Edged:
      case OpDomain::Stepped:
        if (opt.smooth_only || (op == Op::Pow && !opt.allow_pow)) continue;
        break;
      case OpDomain::Smooth: break;
      case OpDomain::Logic:
        if (info.result == ValueType::B && operands == "FF") pools.compare.push_back(op);
        else if (info.result == ValueType::B && operands == "BB") pools.connective.push_back(op);
        else if (info.result == ValueType::B && operands == "B") pools.negation.push_back(op);
        else if (info.result == ValueType::F && operands == "BFF") pools.select.push_back(op);
        else pools.undrawable.push_back(op);
        continue;
    }
    if (numeric && info.arity == 1) pools.unary.push_back(op);
    else if (numeric && (info.arity == 2 || info.arity == 3)) pools.multi.push_back(op);
    else pools.undrawable.push_back(op);
  }
  return pools;
}

// Whether the point evaluation `f` last made stayed in the reals, where an
// enclosure claims to hold the value: every step finite, and no smoothunion
// at k = 0, whose division by k is inside the op (IEEE arithmetic gives
// min(a, b) at +0, max at -0; the reals give nothing, and its enclosure is
// empty there).
template <class T> bool stayed_real(const PointEvaluator<T>& f) {
  const auto v = f.values();
  for (std::size_t i = 0; i < f.tape().steps.size(); ++i) {
    if (!std::isfinite(v[i])) return false;
    const Tape::Step& s = f.tape().steps[i];
    if (s.op == Op::SmoothUnion && v[s.c] == 0) return false;
  }
  return true;
}

// A module with two params, two materials and one scene of about `size`
// instructions in a valid topological order. Deterministic in `seed`.
inline Module random_module(std::uint32_t seed, const DagOptions& opt = {}) {
  std::mt19937 rng(seed);
  auto pick = [&rng](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const OpPools pools = op_pools(opt);
  EXPECT_TRUE(pools.undrawable.empty()) << "random_module cannot draw '" << op_info(pools.undrawable[0]).name
                                        << "': give its operand types a case in op_pools";
  Module m;
  m.params = {{"a", 0.5, -1, 1}, {"b", 2, 1, 3}};
  m.materials.resize(2);
  m.materials[0].name = "default";
  m.materials[1].name = "red";
  m.materials[1].color[1] = 0.1;
  Function fn;
  fn.name = "main";
  Builder b(fn);
  std::vector<ValueId> nums = {b.coord(Op::X), b.coord(Op::Y), b.coord(Op::Z)};
  std::vector<ValueId> bools;
  const double consts[] = {0.0, -0.0, 1.0, -1.0, 2.0, 0.5, 3.25, -1.5, 1e-3, 10.0};
  auto operand = [&]() { return nums[nums.size() - 1 - pick(std::min<std::size_t>(nums.size(), 6))]; };
  const double rule_consts[] = {0.0, -0.0, 1.0, -1.0, 2.0, 0.5};
  auto binary_operand = [&]() {
    if (opt.rule_constant_percent > 0 && static_cast<int>(pick(100)) < opt.rule_constant_percent)
      return b.constant(rule_consts[pick(std::size(rule_consts))]);
    return operand();
  };
  auto draw = [&](const std::vector<Op>& pool) { return pool[pick(pool.size())]; };
  while (fn.instrs.size() < static_cast<std::size_t>(opt.size)) {
    const std::size_t kind = pick(10);
    if (kind == 0) {
      nums.push_back(b.constant(consts[pick(std::size(consts))]));
    } else if (kind == 1) {
      nums.push_back(pick(3) == 0 ? b.coord(Op::T) : b.param(static_cast<std::int64_t>(pick(2))));
    } else if (kind <= 4) {
      const Op o = draw(pools.unary);
      const ValueId a = operand();
      nums.push_back(o == Op::Pown ? b.pown(a, static_cast<std::int64_t>(pick(9)) - 3) : b.op(o, a));
    } else if (kind <= 7 || !opt.booleans) {
      const Op o = draw(pools.multi);
      const ValueId lhs = binary_operand();
      const ValueId rhs = binary_operand();
      if (op_info(o).arity == 2) {
        nums.push_back(b.op(o, lhs, rhs));
      } else {
        // The blends' third operand (their k or alpha): a constant half the
        // time, so the fixed-parameter cases of their enclosures are drawn too.
        const ValueId third = pick(2) == 0 ? b.constant(consts[pick(std::size(consts))]) : operand();
        nums.push_back(b.op(o, lhs, rhs, third));
      }
    } else if (kind == 8) {
      const Op cmp = draw(pools.compare);
      const ValueId lhs = operand();
      bools.push_back(b.op(cmp, lhs, operand()));
      if (bools.size() > 1 && pick(2) == 0) {
        const Op lg = draw(pools.connective);
        const ValueId other = bools[pick(bools.size())];
        bools.push_back(b.op(lg, other, bools.back()));
      }
      if (pick(3) == 0) bools.push_back(b.op(draw(pools.negation), bools.back()));
      if (pick(4) == 0) bools.push_back(b.bconst(pick(2) == 1));
    } else if (!bools.empty()) {
      const ValueId cond = bools[pick(bools.size())];
      const ValueId a = operand();
      nums.push_back(b.op(draw(pools.select), cond, a, operand()));
    }
  }
  fn.field = nums.back();
  if (!bools.empty() && pick(2) == 0)
    fn.material = b.op(Op::Select, bools.back(), b.constant(0), b.constant(1));
  else
    fn.material = b.constant(static_cast<double>(pick(2)));
  m.scenes.push_back(std::move(fn));
  return m;
}

}  // namespace csg::ir::test
