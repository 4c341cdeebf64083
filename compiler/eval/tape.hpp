#pragma once
// The tape: a scene's live instructions flattened into one compact array
// with a small register file (slots reused after an operand's last use),
// and the specialization that prunes min/max/select decided over a region
// (docs/eval.md).
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "compiler/ir/ir.hpp"

namespace csg::eval {

// 64 bytes, one cache line: specialization copies the kept ones.
struct Instr {
  ir::Op op;
  std::uint8_t arity = 0;        // ir::op_info(op).arity, at hand for the tape sweeps
  std::uint32_t out = 0;         // slot written
  std::uint32_t a = 0, b = 0, c = 0;  // operand slots (arity of them)
  float flo = 0, fhi = 0;        // Const: the double enclosure rounded outward to float
  std::int64_t iimm = 0;         // Pown exponent, Param index, BConst value
  double imm = 0;                // Const: the double value
  double lo = 0, hi = 0;         // Const: the double enclosure of the real value
};
static_assert(sizeof(Instr) <= 64, "an Instr fits a cache line");

struct Tape {
  std::vector<Instr> instrs;
  // Per instruction, the tape positions of its operands (arity of them):
  // what specialization follows; the VM reads only the slots.
  std::vector<std::array<std::uint32_t, 3>> args;
  std::uint32_t num_slots = 0;
  std::array<std::uint32_t, 4> results{};     // the slot of each root, in the order given
  std::array<std::uint32_t, 4> result_pos{};  // the tape position of each root
  std::size_t num_results = 0;
  std::size_t num_params = 0;  // 1 + the highest param index read
};

// Buffers reused across tape builds and specializations, so that a
// specialization allocates nothing beyond the new tapes.
struct TapeScratch {
  std::vector<std::uint32_t> alias;  // build_tape: value id -> position
  // specialize_tape's per-position state: slot (kNone between calls), live
  // (a bit per position read, clear between calls), memo (a decided
  // position's resolved one, valid where stamp == epoch), position.
  std::vector<std::uint32_t> slot, position, memo, stamp;
  std::vector<std::uint64_t> live;
  std::uint32_t epoch = 0;
  bool clean = true;  // slot and live as above (false after a throw)
  std::vector<std::uint32_t> free_slots, kept_pos;
  std::vector<Instr> reversed;
  std::vector<std::array<std::uint32_t, 3>> reversed_args;
  std::vector<std::uint8_t> undecided;  // field_tape's choices, none decided
};

// The tape of the values `roots` (at most 4) use in fn (ir::live_values).
// Throws InternalError on a malformed fn.
Tape build_tape(const ir::Function& fn, std::span<const ir::ValueId> roots, TapeScratch& scratch);
Tape build_tape(const ir::Function& fn, std::span<const ir::ValueId> roots);

// What a box evaluation proved about a choice instruction, per tape
// position: kBoth (undecided), or which operand the instruction equals over
// the box.
enum Choice : std::uint8_t { kBoth = 0, kOperand0 = 1, kOperand1 = 2, kOperand2 = 3 };

// The tape of roots `roots` (positions into tape.results) of `tape`, equal to
// it wherever `choices` (one per instruction of tape) hold: a decided
// instruction's readers read its chosen operand instead. One backward sweep
// over the positions read keeps what the roots use, resolving decided
// operands as it meets them, and assigns slots (a value's slot is taken at
// its last use, seen first, and freed where it is written), so the working
// set is the peak number of values alive at once, and the cost follows the
// new tape's length. A choice is checked where a reader meets it (an
// impossible one throws InternalError). Only scratch's buffers and the
// result allocate.
// With `source`, also each new instruction's position in `tape`.
Tape specialize_tape(const Tape& tape, std::span<const std::uint8_t> choices, std::span<const std::size_t> roots,
                     TapeScratch& scratch, std::vector<std::uint32_t>* source = nullptr);

// A scene ready to evaluate: the tapes built from its function. Immutable
// and shared between the Fields that use it.
struct Scene {
  // The tape of root field: `all` itself where all's other roots are the
  // field's value or leaves (a .vm model's constant material and surface =
  // field: a leaf or two more per pass, no tape of its own), else own_field.
  const Tape& field() const { return field_is_all ? all : own_field; }
  Tape all;    // roots: field, material, surface
  Tape colour;  // roots: the colour result's r, g, b, specular (no results without one)
  std::size_t num_params = 0;
  bool field_is_all = false;
  Tape own_field;  // roots: field (empty where field_is_all)
  // Per instruction of field(), its position in `all` (empty where field_is_all: the same).
  std::vector<std::uint32_t> field_in_all;
  // Whether every op of `all` is exact or correctly rounded in double and
  // float points (point_ops.hpp) and enclosed by its float interval op, so
  // that a float box's enclosures hold the double point values too, and a
  // choice the float box proves alone holds for double and float points.
  bool float_box_decides = false;
};
enum : std::size_t { kAllField = 0, kAllMaterial = 1, kAllSurface = 2 };

std::shared_ptr<const Scene> make_scene(ir::Function fn);

// A scene equal to `scene` wherever `choices` (one per instruction of
// scene.all) hold. Null when no choice is decided (the caller keeps `scene`).
std::shared_ptr<const Scene> specialize_scene(const Scene& scene, std::span<const std::uint8_t> choices,
                                              TapeScratch& scratch);

}  // namespace csg::eval
