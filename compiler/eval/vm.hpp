#pragma once
// The tape VM: evaluates a Tape over batches (docs/eval.md). Points run in
// blocks of 8 lanes per instruction (one dispatch per 8 points), float boxes
// in Interval8f (AVX2 where the build has it), double boxes and gradients one
// element at a time. A Vm owns its scratch: not thread-safe (TapeField keeps
// one per thread).
// Results are bit-equal to the interpreter's (compiler/ir/interpreter.cpp):
// the same formulas in the same order.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <type_traits>
#include <vector>

#include "compiler/eval/tape.hpp"
#include "csg/interval.hpp"
#include "runtime/render/core/field.hpp"

namespace csg::eval {

struct Inputs {
  double t = 0;
  std::span<const double> params;  // covers Tape::num_params (checked by the caller)
};

// What one boxes8 call proved about the tape's choices, box by box: for each
// min, max and select (by tape position), the Choice of box 8p + l (the
// float-box rules of Vm::choices) as two bit planes, bit l of pass p's
// planes: plane 0 holds the Choice's bit 0, plane 1 its bit 1 (both clear:
// kBoth; every other instruction stays kBoth). The boxes are kept so that a
// later specialization can find its region among them.
struct LaneChoices {
  struct Box {
    ia::Interval<float> x, y, z;
  };
  const Tape* tape = nullptr;  // the tape recorded; null: nothing
  std::vector<Box> boxes;
  std::vector<std::array<std::uint8_t, 2>> planes;  // [pass * tape->instrs.size() + position]
  // Box e's choices: out[at[i]] for instruction i of `tape` (at: one position
  // per instruction, or empty for out[i]; out: sized by the caller, only
  // those positions written).
  void of_box(std::size_t e, std::span<const std::uint32_t> at, std::span<std::uint8_t> out) const;
};

struct Lanes8Scratch;  // vm_boxes8.cpp: Interval8f slots
struct Lanes8ScratchDelete {
  void operator()(Lanes8Scratch* p) const noexcept;
};

class Vm {
 public:
  // Root number `result` of the tape at each point.
  template <class T>
  void points(const Tape& tape, std::size_t result, render::PointBatch<T> p, std::span<T> out, const Inputs& in);
  // Root 0 over each box, one box at a time.
  template <class T>
  void boxes(const Tape& tape, render::BoxBatch<T> b, std::span<ia::Interval<T>> out, const Inputs& in);
  // For each min, max and select of the tape (choices: one per instruction;
  // size checked), the operand that gives its value over the region
  // (tape.hpp, Choice) in both the double box and the outward-rounded float
  // box, else kBoth: each box holds its own precision's point values, so
  // double and float points then take that operand everywhere in the region.
  // One pass over the tape computes both boxes.
  void choices(const Tape& tape, const render::Region& region, const Inputs& in, std::span<std::uint8_t> choices);
  // Root 0 over each box, 8 boxes per pass in Interval8f lanes; bit-equal to
  // boxes<float> lane by lane. With `record`, also each box's choices.
  void boxes8(const Tape& tape, render::BoxBatch<float> b, std::span<ia::Interval<float>> out, const Inputs& in,
              LaneChoices* record = nullptr);
  // Root 0 and its forward-mode derivatives at each point.
  template <class T>
  void gradients(const Tape& tape, render::PointBatch<T> p, std::span<render::FieldGradient<T>> out,
                 const Inputs& in);

 private:
  std::vector<double> points_d_;
  std::vector<float> points_f_;
  std::vector<ia::Interval<double>> boxes_d_;
  std::vector<ia::Interval<float>> boxes_f_;
  std::vector<ia::Tri> tri_, tri_f_;
  template <class T> struct Dual { T v, dx, dy, dz; };
  std::vector<Dual<double>> duals_d_;
  std::vector<Dual<float>> duals_f_;
  std::unique_ptr<Lanes8Scratch, Lanes8ScratchDelete> lanes8_;
};

// Whether boxes8 was built for AVX2 (else the portable lanes).
bool vm_uses_avx2();

// The T interval around the real numbers in [lo, hi] (the interpreter's
// enclose): outward to float, so a float box still holds the real value.
template <class T> ia::Interval<T> enclose(double lo, double hi) {
  if constexpr (std::is_same_v<T, double>) return ia::Interval<T>::of(lo, hi);
  else return ia::Interval<T>::of(ia::float_down(lo), ia::float_up(hi));
}

}  // namespace csg::eval
