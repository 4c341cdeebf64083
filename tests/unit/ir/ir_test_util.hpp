#pragma once
// Shared by the IR and pass tests: parsing helpers, bitwise module equality
// and a deterministic random DAG generator.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/ir/builder.hpp"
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
  bool smooth_only = false;   // only differentiable-almost-everywhere, no pow/log domain edges
  bool allow_pow = true;
  // Percent of binary-op operands that are a fresh constant the rewrite rules
  // look for (0, -0, 1, -1, 2, 0.5), on either side.
  int rule_constant_percent = 0;
};

// A module with two params, two materials and one scene of about `size`
// instructions in a valid topological order. Deterministic in `seed`.
inline Module random_module(std::uint32_t seed, const DagOptions& opt = {}) {
  std::mt19937 rng(seed);
  auto pick = [&rng](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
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
  std::vector<Op> unary = {Op::Neg, Op::Sqr, Op::Abs, Op::Sin, Op::Cos, Op::Exp, Op::Cbrt, Op::Pown};
  std::vector<Op> binary = {Op::Add, Op::Sub, Op::Mul, Op::Min, Op::Max};
  if (!opt.smooth_only) {
    for (Op o : {Op::Recip, Op::Sqrt, Op::Log, Op::Tan, Op::Sign, Op::Floor, Op::Fract}) unary.push_back(o);
    for (Op o : {Op::Div, Op::Atan2, Op::Mod}) binary.push_back(o);
    if (opt.allow_pow) binary.push_back(Op::Pow);
  } else {
    binary.push_back(Op::Atan2);
  }
  auto operand = [&]() { return nums[nums.size() - 1 - pick(std::min<std::size_t>(nums.size(), 6))]; };
  const double rule_consts[] = {0.0, -0.0, 1.0, -1.0, 2.0, 0.5};
  auto binary_operand = [&]() {
    if (opt.rule_constant_percent > 0 && static_cast<int>(pick(100)) < opt.rule_constant_percent)
      return b.constant(rule_consts[pick(std::size(rule_consts))]);
    return operand();
  };
  while (fn.instrs.size() < static_cast<std::size_t>(opt.size)) {
    const std::size_t kind = pick(10);
    if (kind == 0) {
      nums.push_back(b.constant(consts[pick(std::size(consts))]));
    } else if (kind == 1) {
      nums.push_back(pick(3) == 0 ? b.coord(Op::T) : b.param(static_cast<std::int64_t>(pick(2))));
    } else if (kind <= 4) {
      const Op o = unary[pick(unary.size())];
      const ValueId a = operand();
      nums.push_back(o == Op::Pown ? b.pown(a, static_cast<std::int64_t>(pick(9)) - 3) : b.op(o, a));
    } else if (kind <= 7 || !opt.booleans) {
      if (opt.rule_constant_percent == 0) {  // the DAGs of the seeds other tests pin down
        nums.push_back(b.op(binary[pick(binary.size())], operand(), operand()));
      } else {
        const Op o = binary[pick(binary.size())];
        const ValueId lhs = binary_operand();
        nums.push_back(b.op(o, lhs, binary_operand()));
      }
    } else if (kind == 8) {
      const Op cmp[] = {Op::Lt, Op::Le, Op::Gt, Op::Ge, Op::Eq, Op::Ne};
      bools.push_back(b.op(cmp[pick(6)], operand(), operand()));
      if (bools.size() > 1 && pick(2) == 0) {
        const Op lg[] = {Op::And, Op::Or};
        bools.push_back(b.op(lg[pick(2)], bools[pick(bools.size())], bools.back()));
      }
      if (pick(3) == 0) bools.push_back(b.op(Op::Not, bools.back()));
      if (pick(4) == 0) bools.push_back(b.bconst(pick(2) == 1));
    } else if (!bools.empty()) {
      nums.push_back(b.op(Op::Select, bools[pick(bools.size())], operand(), operand()));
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
