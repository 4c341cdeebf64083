#include "compiler/eval/tape.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <utility>

#include "compiler/ir/liveness.hpp"
#include "compiler/support/internal_error.hpp"
#include "csg/interval.hpp"

namespace csg::eval {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

Instr make_instr(const ir::Instr& in) {
  Instr r;
  r.op = in.op;
  r.arity = static_cast<std::uint8_t>(ir::op_info(in.op).arity);
  r.iimm = in.iimm;
  r.imm = in.imm;
  r.lo = in.inexact() ? in.lo : in.imm;
  r.hi = in.inexact() ? in.hi : in.imm;
  // The interpreter's float enclosure of a constant (interpreter.cpp, enclose).
  const auto f = ia::Interval<float>::of(ia::float_down(r.lo), ia::float_up(r.hi));
  r.flo = f.lo;
  r.fhi = f.hi;
  return r;
}

std::size_t arity(const Instr& in) { return in.arity; }

// A free slot, or a new one.
std::uint32_t take_slot(TapeScratch& s, std::uint32_t& num_slots) {
  if (s.free_slots.empty()) return num_slots++;
  const std::uint32_t slot = s.free_slots.back();
  s.free_slots.pop_back();
  return slot;
}

// The position whose value equals p's over the region: p itself when
// undecided, else its chosen operand's, resolved (chains of decided mins
// through their operands). Resolved chains are remembered for this call
// (memo valid where stamp == epoch), so a chain is walked once.
std::uint32_t resolve(const Tape& tape, std::span<const std::uint8_t> choices, TapeScratch& s, std::uint32_t p) {
  if (choices[p] == kBoth) return p;
  std::uint32_t q = p;
  while (choices[q] != kBoth && s.stamp[q] != s.epoch) {
    const std::uint8_t c = choices[q];
    const ir::Op op = tape.instrs[q].op;
    const bool binary = op == ir::Op::Min || op == ir::Op::Max;
    CSG_CHECK((binary && (c == kOperand0 || c == kOperand1)) ||
                  (op == ir::Op::Select && (c == kOperand1 || c == kOperand2)),
              "a choice on an instruction that has none");
    q = tape.args[q][c - 1];
  }
  const std::uint32_t to = choices[q] == kBoth ? q : s.memo[q];
  for (std::uint32_t r = p; r != q; r = tape.args[r][choices[r] - 1]) {
    s.memo[r] = to;
    s.stamp[r] = s.epoch;
  }
  return to;
}

// The scratch's per-position state for a tape of n positions: slot all kNone
// and live all clear (each call leaves them so, clearing only what it set,
// unless it threw), a fresh epoch for the memo.
void prepare(TapeScratch& s, std::size_t n) {
  if (!s.clean) {
    std::fill(s.slot.begin(), s.slot.end(), kNone);
    std::fill(s.live.begin(), s.live.end(), 0);
  }
  s.clean = false;
  if (s.slot.size() < n) s.slot.resize(n, kNone);
  if (s.live.size() < (n + 63) / 64) s.live.resize((n + 63) / 64, 0);
  if (s.position.size() < n) s.position.resize(n);
  if (s.memo.size() < n) {
    s.memo.resize(n);
    s.stamp.resize(n, 0);
  }
  if (++s.epoch == 0) {  // wrapped: no stamp may look current
    std::fill(s.stamp.begin(), s.stamp.end(), 0);
    s.epoch = 1;
  }
}

}  // namespace

Tape specialize_tape(const Tape& tape, std::span<const std::uint8_t> choices, std::span<const std::size_t> roots,
                     TapeScratch& s, std::vector<std::uint32_t>* source) {
  const std::size_t n = tape.instrs.size();
  CSG_CHECK(choices.size() == n, "choices do not match the tape");
  CSG_CHECK(roots.size() <= 4, "a tape has at most 4 results");
  prepare(s, n);
  // Backward from the roots over the positions read only (a bit in `live`
  // each, the highest taken next: operands precede their readers), so the
  // cost follows the kept part, not the parent's length. slot[p] is the new
  // slot of position p's value once a later kept instruction (or a root)
  // reads it; kNone while nothing does. A reader reads a decided
  // instruction's resolved position instead (resolve).
  s.free_slots.clear();
  s.reversed.clear();
  s.reversed_args.clear();
  s.kept_pos.clear();
  Tape out;
  const auto read = [&](std::uint32_t p) {
    if (s.slot[p] == kNone) {
      s.slot[p] = take_slot(s, out.num_slots);
      s.live[p / 64] |= std::uint64_t{1} << (p % 64);
    }
    return s.slot[p];
  };
  for (std::size_t r = 0; r < roots.size(); ++r) {
    CSG_CHECK(roots[r] < tape.num_results, "tape result out of range");
    const std::uint32_t p = resolve(tape, choices, s, tape.result_pos[roots[r]]);
    out.results[r] = read(p);
    out.result_pos[r] = p;  // an old position until the renumbering below
  }
  out.num_results = roots.size();
  for (std::size_t w = (n + 63) / 64; w-- > 0;) {
    while (s.live[w] != 0) {
      const int bit = 63 - std::countl_zero(s.live[w]);
      s.live[w] &= ~(std::uint64_t{1} << bit);
      const std::uint32_t i = static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(bit));
      s.position[i] = static_cast<std::uint32_t>(s.reversed.size());  // counted from the end
      s.kept_pos.push_back(i);
      Instr& in = s.reversed.emplace_back(tape.instrs[i]);  // one copy, edited in place
      in.out = s.slot[i];
      // Above its definition the value is gone: its slot is free there, and
      // may be an operand's (every VM reads operands before writing).
      s.free_slots.push_back(in.out);
      std::array<std::uint32_t, 3> args{};
      std::uint32_t* operand[3] = {&in.a, &in.b, &in.c};
      for (std::size_t k = 0; k < arity(in); ++k) {
        const std::uint32_t p = resolve(tape, choices, s, tape.args[i][k]);
        *operand[k] = read(p);
        args[k] = p;
      }
      if (in.op == ir::Op::Param) out.num_params = std::max(out.num_params, static_cast<std::size_t>(in.iimm) + 1);
      s.reversed_args.push_back(args);
    }
  }
  // Forward order, operand and root positions renumbered to the new tape.
  const std::uint32_t kept = static_cast<std::uint32_t>(s.reversed.size());
  const auto renumber = [&](std::uint32_t old) { return kept - 1 - s.position[old]; };
  out.instrs.resize(kept);
  out.args.resize(kept);
  for (std::uint32_t k = 0; k < kept; ++k) {
    const std::uint32_t i = kept - 1 - k;
    out.instrs[i] = s.reversed[k];
    for (std::size_t a = 0; a < arity(out.instrs[i]); ++a) out.args[i][a] = renumber(s.reversed_args[k][a]);
  }
  if (source) {
    source->resize(kept);
    for (std::uint32_t k = 0; k < kept; ++k) (*source)[kept - 1 - k] = s.kept_pos[k];
  }
  for (std::size_t r = 0; r < out.num_results; ++r) out.result_pos[r] = renumber(out.result_pos[r]);
  for (const std::uint32_t p : s.kept_pos) s.slot[p] = kNone;  // live is clear: each bit was taken
  s.clean = true;
  return out;
}

Tape build_tape(const ir::Function& fn, std::span<const ir::ValueId> roots) {
  TapeScratch scratch;
  return build_tape(fn, roots, scratch);
}

Tape build_tape(const ir::Function& fn, std::span<const ir::ValueId> roots, TapeScratch& scratch) {
  CSG_CHECK(roots.size() <= 4, "a tape has at most 4 results");
  const std::vector<bool> live = ir::live_values(fn, roots);  // also checks fn
  // The live values in order, undecided, then the one slot assignment.
  Tape whole;
  std::vector<std::uint32_t>& position = scratch.alias;  // value id -> position in `whole`
  position.assign(fn.instrs.size(), kNone);
  for (std::size_t i = 0; i < fn.instrs.size(); ++i) {
    if (!live[i]) continue;
    const ir::Instr& in = fn.instrs[i];
    std::array<std::uint32_t, 3> args{};
    for (std::size_t k = 0; k < static_cast<std::size_t>(ir::op_info(in.op).arity); ++k)
      args[k] = position[in.args[k]];
    if (in.op == ir::Op::Param) CSG_CHECK(in.iimm >= 0, "negative param index");
    position[i] = static_cast<std::uint32_t>(whole.instrs.size());
    whole.instrs.push_back(make_instr(in));
    whole.args.push_back(args);
  }
  std::vector<std::size_t> all(roots.size());
  for (std::size_t r = 0; r < roots.size(); ++r) {
    whole.result_pos[r] = position[roots[r]];
    all[r] = r;
  }
  whole.num_results = roots.size();
  const std::vector<std::uint8_t> none(whole.instrs.size(), kBoth);
  return specialize_tape(whole, none, all, scratch);
}

namespace {
constexpr std::size_t kFieldRoot[] = {kAllField};
constexpr std::size_t kAllRoots[] = {kAllField, kAllMaterial, kAllSurface};

// The field's tape of scene.all (from the all tape already pruned: shorter),
// or the all tape itself where its other roots are the field's value or
// leaves: no second sweep per specialization.
void cut_field(Scene& scene, TapeScratch& scratch) {
  const Tape& all = scene.all;
  const auto free_root = [&](std::size_t r) {
    const std::uint32_t p = all.result_pos[r];
    return p == all.result_pos[kAllField] || all.instrs[p].arity == 0;
  };
  scene.field_is_all = free_root(kAllMaterial) && free_root(kAllSurface);
  if (scene.field_is_all) return;
  scratch.undecided.assign(all.instrs.size(), kBoth);  // specialize_tape's sweeps leave it alone
  scene.own_field = specialize_tape(all, scratch.undecided, kFieldRoot, scratch, &scene.field_in_all);
}

// Scene::float_box_decides for one op: the double point value is the real
// result of its operands correctly rounded (or exact), and the float interval
// op encloses that real result, so it lies in the float enclosure whose
// bounds are floats; libm functions, pown's products, fract, mod and the
// blends round more than once.
bool float_box_decides(ir::Op op) {
  switch (op) {
    case ir::Op::Const: case ir::Op::X: case ir::Op::Y: case ir::Op::Z: case ir::Op::T: case ir::Op::Param:
    case ir::Op::Add: case ir::Op::Sub: case ir::Op::Mul: case ir::Op::Div: case ir::Op::Neg:
    case ir::Op::Recip: case ir::Op::Sqr: case ir::Op::Sqrt: case ir::Op::Abs: case ir::Op::Sign:
    case ir::Op::Min: case ir::Op::Max: case ir::Op::Floor: case ir::Op::Ceil: case ir::Op::Trunc:
    case ir::Op::Lt: case ir::Op::Le: case ir::Op::Gt: case ir::Op::Ge: case ir::Op::Eq: case ir::Op::Ne:
    case ir::Op::BConst: case ir::Op::And: case ir::Op::Or: case ir::Op::Not: case ir::Op::Select:
      return true;
    case ir::Op::Pown: case ir::Op::Pow: case ir::Op::Cbrt: case ir::Op::Exp: case ir::Op::Log:
    case ir::Op::Sin: case ir::Op::Cos: case ir::Op::Tan: case ir::Op::Atan2: case ir::Op::Fract:
    case ir::Op::Mod: case ir::Op::RUnion: case ir::Op::SmoothUnion: case ir::Op::PaskoUnion:
    case ir::Op::Asin: case ir::Op::Acos: case ir::Op::Atan: case ir::Op::Sinh: case ir::Op::Cosh:
    case ir::Op::Tanh: case ir::Op::Log10:
      return false;
  }
  return false;
}
}  // namespace

std::shared_ptr<const Scene> make_scene(ir::Function fn) {
  ir::remove_dead(fn);
  TapeScratch scratch;
  auto s = std::make_shared<Scene>();
  const ir::ValueId roots[] = {fn.field, fn.material, fn.surface};
  s->all = build_tape(fn, roots, scratch);
  cut_field(*s, scratch);
  s->num_params = s->all.num_params;
  s->float_box_decides = std::all_of(s->all.instrs.begin(), s->all.instrs.end(),
                                     [](const Instr& in) { return float_box_decides(in.op); });
  if (fn.colour) {
    s->colour = build_tape(fn, *fn.colour, scratch);
    s->num_params = std::max(s->num_params, s->colour.num_params);
  }
  return s;
}

std::shared_ptr<const Scene> specialize_scene(const Scene& scene, std::span<const std::uint8_t> choices,
                                              TapeScratch& scratch) {
  CSG_CHECK(choices.size() == scene.all.instrs.size(), "choices do not match the scene");
  if (std::none_of(choices.begin(), choices.end(), [](std::uint8_t c) { return c != kBoth; })) return nullptr;
  auto s = std::make_shared<Scene>();
  s->all = specialize_tape(scene.all, choices, kAllRoots, scratch);
  cut_field(*s, scratch);
  s->colour = scene.colour;  // evaluated only at hits: kept whole
  s->num_params = std::max(s->all.num_params, s->colour.num_params);
  s->float_box_decides = scene.float_box_decides;  // its ops are some of the parent's
  return s;
}

}  // namespace csg::eval
