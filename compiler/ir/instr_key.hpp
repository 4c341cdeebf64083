#pragma once
// Hash-consing, the one key: two instructions with the same op, operands and
// immediates compute the same value. Constants compare by bit pattern (value
// and enclosure), so 0.0 and -0.0 stay distinct, and so do two inexact
// constants that round to the same double but denote different reals. The builder (while emitting) and the cse pass
// (over a whole function) both intern through ValueTable.
#include <bit>
#include <cstdint>
#include <unordered_map>

#include "compiler/ir/ir.hpp"

namespace csg::ir {

struct InstrKey {
  Op op;
  ValueId a, b, c;
  std::uint64_t imm_bits, lo_bits, hi_bits;
  std::int64_t iimm;
  bool operator==(const InstrKey&) const = default;

  static InstrKey of(const Instr& in) {
    return {in.op,
            in.args[0],
            in.args[1],
            in.args[2],
            std::bit_cast<std::uint64_t>(in.imm),
            std::bit_cast<std::uint64_t>(in.lo),
            std::bit_cast<std::uint64_t>(in.hi),
            in.iimm};
  }
};

struct InstrKeyHash {
  std::size_t operator()(const InstrKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.op) * 0x9E3779B97F4A7C15ull;
    const auto mix = [&h](std::uint64_t v) { h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2); };
    mix(k.a);
    mix(k.b);
    mix(k.c);
    mix(k.imm_bits);
    mix(k.lo_bits);
    mix(k.hi_bits);
    mix(static_cast<std::uint64_t>(k.iimm));
    return static_cast<std::size_t>(h);
  }
};

// The first value computed by each distinct instruction.
using ValueTable = std::unordered_map<InstrKey, ValueId, InstrKeyHash>;

}  // namespace csg::ir
