#pragma once
// The C-like SSA printer shared by the source backends (GLSL now, C++ later),
// in the style of Halide's CodeGen_C: one `T vN = EXPR;` statement per live
// instruction, in IR order (operands precede users). A target supplies only
// the spelling: type names and one expression pattern per op and mode.
#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "compiler/ir/ir.hpp"
#include "compiler/ir/liveness.hpp"

namespace csg::backend::c_like {

// Point: plain numbers at a point. Interval: enclosures over a box.
enum class Mode { Point, Interval };

class Target {
 public:
  virtual ~Target() = default;
  virtual std::string type_name(ir::ValueType type, Mode mode) const = 0;
  // The expression of `in`. Placeholders: $0 $1 $2 the operands, $c the
  // constant (imm), $b the boolean constant, $n the integer immediate, $p the
  // param (iimm). Taking the instruction lets a spelling depend on it (pown's sign).
  virtual std::string pattern(const ir::Instr& in, Mode mode) const = 0;
  // The value of a Const (imm, or the enclosure [lo, hi] of an inexact one).
  virtual std::string constant(const ir::Instr& in, Mode mode) const = 0;
  virtual std::string bool_constant(bool value, Mode mode) const = 0;
  virtual std::string param(std::int64_t index, Mode mode) const = 0;
};

// The C spelling of the infix and ternary ops in point mode (add, lt, and,
// select, ...), for targets whose point arithmetic is C's; empty for ops
// that are calls in every C-like language.
std::string c_point_infix(ir::Op op);

// live[v]: value v is needed by one of `roots` (roots included); the IR's one
// liveness analysis (compiler/ir/liveness.hpp).
using ir::live_values;

// Which ops occur among the live values; reads_time / params_read from the same set.
std::vector<bool> ops_used(const ir::Function& fn, const std::vector<bool>& live);
bool reads_time(const ir::Function& fn, const std::vector<bool>& live);
std::vector<std::int64_t> params_read(const ir::Function& fn, const std::vector<bool>& live);

std::string value_name(ir::ValueId id);  // "v<id>"

// Expands a pattern for one instruction.
std::string expand(const ir::Function& fn, ir::ValueId id, const Target& target, Mode mode);

// One statement per live value, each line starting with `indent`.
void print_statements(std::ostream& os, const ir::Function& fn, const std::vector<bool>& live,
                      const Target& target, Mode mode, const std::string& indent);

}  // namespace csg::backend::c_like
