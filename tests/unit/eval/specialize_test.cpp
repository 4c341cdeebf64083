// Tape specialization: over random boxes of every paper scene, the
// specialized field equals the full one exactly at points inside (double and
// float points, surface values, materials, gradients), and its enclosures
// over the box and sub-boxes are inside the full field's and still hold the
// point values, also where the choices come from a float box batch the
// field evaluated. A deep union specialized over a small box costs one sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "compiler/eval/tape_field.hpp"
#include "compiler/ir/builder.hpp"
#include "compiler/ir/interpreter.hpp"
#include "compiler/support/internal_error.hpp"
#include "tests/unit/eval/eval_test_util.hpp"
#include "tests/unit/eval/paper_scenes.hpp"

namespace csg::eval {
namespace {

using test::Box;
using test::same;

render::Region region_of(const Box& b) { return {{b.lo[0], b.lo[1], b.lo[2]}, {b.hi[0], b.hi[1], b.hi[2]}}; }

template <class T> ia::Interval<T> box_of(render::Field& f, const Box& b) {
  return f.box<T>(enclose<T>(b.lo[0], b.hi[0]), enclose<T>(b.lo[1], b.hi[1]), enclose<T>(b.lo[2], b.hi[2]));
}
template <class T> bool inside(ia::Interval<T> inner, ia::Interval<T> outer) {
  return inner.is_empty() || (outer.lo <= inner.lo && inner.hi <= outer.hi);
}
template <class T> bool holds(ia::Interval<T> box, T v) { return std::isnan(v) || (box.lo <= v && v <= box.hi); }

// Every way the specialized field may differ from the full one, checked over
// `b` and sub-boxes of it; the number of failures.
int check_region(TapeField& full, TapeField& spec, const Box& b, std::mt19937_64& rng, const std::string& where) {
  int failures = 0;
  const auto fail = [&](const std::string& what) {
    ++failures;
    ADD_FAILURE() << where << ": " << what << " over [" << b.lo[0] << ", " << b.hi[0] << "] x [" << b.lo[1] << ", "
                  << b.hi[1] << "] x [" << b.lo[2] << ", " << b.hi[2] << "]";
  };
  for (int s = 0; s < 24 && failures == 0; ++s) {
    double q[3];
    test::point_in(b, s, rng, q);
    const float qf[3] = {static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2])};
    if (!same(spec.point(q[0], q[1], q[2]), full.point(q[0], q[1], q[2]))) fail("point");
    if (!same(spec.surface_point(q[0], q[1], q[2]), full.surface_point(q[0], q[1], q[2]))) fail("surface");
    if (!same(spec.material(q[0], q[1], q[2]), full.material(q[0], q[1], q[2]))) fail("material");
    const auto gs = spec.gradient<double>(q[0], q[1], q[2]), gf = full.gradient<double>(q[0], q[1], q[2]);
    if (!same(gs.value, gf.value) || !same(gs.dx, gf.dx) || !same(gs.dy, gf.dy) || !same(gs.dz, gf.dz))
      fail("gradient");
    float ps = 0, pf = 0;
    spec.points(render::PointBatch<float>{{&qf[0], 1}, {&qf[1], 1}, {&qf[2], 1}}, {&ps, 1});
    full.points(render::PointBatch<float>{{&qf[0], 1}, {&qf[1], 1}, {&qf[2], 1}}, {&pf, 1});
    if (!same(ps, pf)) fail("float point");
  }
  for (int k = 0; k < 9 && failures == 0; ++k) {
    const Box sb = k == 0 ? b : test::sub_box(b, rng);
    const auto sd = box_of<double>(spec, sb), fd = box_of<double>(full, sb);
    const auto sf = box_of<float>(spec, sb), ff = box_of<float>(full, sb);
    if (!inside(sd, fd)) fail("double box wider than the full field's");
    if (!inside(sf, ff)) fail("float box wider than the full field's");
    for (int s = 0; s < 12 && failures == 0; ++s) {
      double q[3];
      test::point_in(sb, s, rng, q);
      const float qf[3] = {static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2])};
      float pf = 0;
      full.points(render::PointBatch<float>{{&qf[0], 1}, {&qf[1], 1}, {&qf[2], 1}}, {&pf, 1});
      if (!holds(sd, full.point(q[0], q[1], q[2]))) fail("double box misses a point value");
      if (!holds(sf, pf)) fail("float box misses a point value");
    }
  }
  return failures;
}

// Float boxes of `n` sub-boxes of b, evaluated in one batch by `f` (which
// records their choices), and each box as a double Box.
std::vector<Box> evaluate_sub_boxes(TapeField& f, const Box& b, int n, std::mt19937_64& rng) {
  std::vector<ia::Interval<float>> x, y, z, out(static_cast<std::size_t>(n));
  std::vector<Box> boxes;
  for (int k = 0; k < n; ++k) {
    const Box s = test::sub_box(b, rng);
    x.push_back(enclose<float>(s.lo[0], s.hi[0]));
    y.push_back(enclose<float>(s.lo[1], s.hi[1]));
    z.push_back(enclose<float>(s.lo[2], s.hi[2]));
    const auto d = [](float v) { return static_cast<double>(v); };
    boxes.push_back({{d(x.back().lo), d(y.back().lo), d(z.back().lo)}, {d(x.back().hi), d(y.back().hi), d(z.back().hi)}});
  }
  f.boxes(render::BoxBatch<float>{x, y, z}, out);
  return boxes;
}

class SpecializePaper : public ::testing::TestWithParam<std::string> {};

TEST_P(SpecializePaper, EqualsTheFullFieldInsideTheRegion) {
  const test::Compiled c = test::compile_paper(GetParam());
  ASSERT_NE(c.fn, nullptr);
  auto full = tape_field(c.module(), *c.fn, 0.25);
  std::mt19937_64 rng(23);
  int failures = 0;
  for (int i = 0; i < 60 && failures == 0; ++i) {
    const Box b = test::random_box(*c.fn, rng);
    auto spec = full->specialized(region_of(b));
    EXPECT_LE(spec->tape_length(), full->tape_length());
    failures += check_region(*full, *spec, b, rng, "once");
    // Carried down: a sub-box of the region, specialized from the specialization.
    const Box sb = test::sub_box(b, rng);
    auto deeper = spec->specialized(region_of(sb));
    EXPECT_LE(deeper->tape_length(), spec->tape_length());
    failures += check_region(*full, *deeper, sb, rng, "twice");
    if (i >= 20) continue;
    // From the box pass: sub-boxes the specialization evaluated in one batch
    // (two passes of lanes), each specialized from it, which takes the
    // batch's choices where the scene's float boxes decide alone.
    const std::vector<Box> boxes = evaluate_sub_boxes(*spec, b, 10, rng);
    for (const Box& lb : boxes) failures += check_region(*full, *spec->specialized(region_of(lb)), lb, rng, "lanes");
    EXPECT_EQ(spec->specializations_from_boxes(), full->scene().float_box_decides ? boxes.size() : 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, SpecializePaper, ::testing::ValuesIn(test::paper_scenes()),
                         [](const auto& p) { return p.param; });

TEST(Specialize, PrunesThePaperScenes) {
  // The unions and intersections of the paper shrink over small boxes.
  std::size_t full_total = 0, spec_total = 0;
  for (const std::string& s : test::paper_scenes()) {
    const test::Compiled c = test::compile_paper(s);
    ASSERT_NE(c.fn, nullptr);
    auto full = tape_field(c.module(), *c.fn);
    std::mt19937_64 rng(5);
    for (int i = 0; i < 20; ++i) {
      Box b = test::random_box(*c.fn, rng);
      for (int a = 0; a < 3; ++a) b.hi[a] = b.lo[a] + (b.hi[a] - b.lo[a]) * 1e-2;
      full_total += full->tape_length();
      spec_total += full->specialized(region_of(b))->tape_length();
    }
  }
  EXPECT_LT(spec_total, full_total * 9 / 10);
}

// min over n spheres of radius 0.25 at (2i, 0, 0), as a chain of mins.
ir::Module spheres(int n) {
  ir::Module m;
  ir::Function fn;
  fn.name = "spheres";
  ir::Builder b(fn);
  const ir::ValueId x = b.coord(ir::Op::X), y = b.coord(ir::Op::Y), z = b.coord(ir::Op::Z);
  ir::ValueId acc = 0;
  for (int i = 0; i < n; ++i) {
    const ir::ValueId dx = b.op(ir::Op::Sub, x, b.constant(2.0 * i));
    const ir::ValueId d = b.op(ir::Op::Add, b.op(ir::Op::Add, b.op(ir::Op::Sqr, dx), b.op(ir::Op::Sqr, y)),
                               b.op(ir::Op::Sqr, z));
    const ir::ValueId s = b.op(ir::Op::Sub, d, b.constant(0.0625));
    acc = i == 0 ? s : b.op(ir::Op::Min, acc, s);
  }
  fn.field = fn.surface = acc;
  fn.material = b.constant(0);
  m.scenes.push_back(fn);
  return m;
}

TEST(Specialize, ADeepUnionCostsOneSphereOverASmallBox) {
  const ir::Module m = spheres(100), one = spheres(1);
  auto full = tape_field(m, m.scenes[0]);
  const std::size_t sphere = tape_field(one, one.scenes[0])->tape_length();
  EXPECT_GT(full->tape_length(), 50 * sphere);  // y^2 and z^2 are shared
  std::mt19937_64 rng(3);
  for (int k : {0, 17, 50, 99}) {
    const Box b{{2.0 * k - 0.3, -0.2, 0.1}, {2.0 * k + 0.1, 0.2, 0.3}};
    auto spec = full->specialized(region_of(b));
    EXPECT_LE(spec->tape_length(), sphere + 1) << k;  // + the material constant
    EXPECT_EQ(check_region(*full, *spec, b, rng, "sphere " + std::to_string(k)), 0);
  }
}

TEST(Specialize, FromTheBoxPassOnlyForTheBoxesItEvaluated) {
  const ir::Module m = spheres(100);
  auto full = tape_field(m, m.scenes[0]);
  ASSERT_TRUE(full->scene().float_box_decides);
  EXPECT_EQ(full->specializations_from_boxes(), 0u);
  const Box b{{3.5, -0.3, -0.3}, {8.5, 0.3, 0.3}};
  auto spec = full->specialized(region_of(b));
  std::mt19937_64 rng(7);
  const std::vector<Box> boxes = evaluate_sub_boxes(*spec, b, 9, rng);
  for (const Box& sb : boxes) {
    auto deeper = spec->specialized(region_of(sb));
    EXPECT_LE(deeper->tape_length(), spec->tape_length());
    EXPECT_EQ(check_region(*full, *deeper, sb, rng, "sub-box"), 0);
  }
  EXPECT_EQ(spec->specializations_from_boxes(), boxes.size());
  spec->specialized(region_of(b));  // not among the batch: a box pass of its own
  EXPECT_EQ(spec->specializations_from_boxes(), boxes.size());
  // New inputs drop the batch.
  const std::vector<Box> again = evaluate_sub_boxes(*spec, b, 1, rng);
  spec->set_inputs(0.5, {});
  spec->specialized(region_of(again[0]));
  EXPECT_EQ(spec->specializations_from_boxes(), boxes.size());
}

TEST(Specialize, EmptyAndNaNEnclosuresDecideNothing) {
  // max(sqrt(x), y): over x < 0 sqrt's enclosure is empty and every point is
  // NaN; y > every bound of the empty set must not make it "y".
  ir::Module m;
  ir::Function fn;
  ir::Builder b(fn);
  const ir::ValueId x = b.coord(ir::Op::X), y = b.coord(ir::Op::Y);
  fn.field = fn.surface = b.op(ir::Op::Max, b.op(ir::Op::Sqrt, x), y);
  fn.material = b.op(ir::Op::Min, y, b.op(ir::Op::Log, x));
  m.scenes.push_back(fn);
  auto full = tape_field(m, m.scenes[0]);
  auto spec = full->specialized({{-2, 0, 0}, {-1, 1, 1}});
  EXPECT_EQ(spec->tape_length(), full->tape_length());
  EXPECT_TRUE(std::isnan(spec->point(-1.5, 0.5, 0.5)));
  EXPECT_TRUE(std::isnan(spec->material(-1.5, 0.5, 0.5)));
  // Where both sides are defined the same max is decided.
  auto decided = full->specialized({{0, 2, 0}, {1, 3, 1}});
  EXPECT_LT(decided->tape_length(), full->tape_length());
  EXPECT_EQ(decided->point(0.5, 2.5, 0.5), 2.5);
}

TEST(Specialize, NewInputsUndoTheSpecialization) {
  // min(x - p, y) over x in [0, 0.1], y in [5, 6] with p = 0 is x - p; with
  // p = -100 it is y again.
  ir::Module m;
  m.params.push_back({"p", 0, -100, 100});
  ir::Function fn;
  ir::Builder b(fn);
  fn.field = fn.surface =
      b.op(ir::Op::Min, b.op(ir::Op::Sub, b.coord(ir::Op::X), b.param(0)), b.coord(ir::Op::Y));
  fn.material = b.constant(0);
  m.scenes.push_back(fn);
  auto full = tape_field(m, m.scenes[0]);
  auto spec = full->specialized({{0, 5, 0}, {0.1, 6, 1}});
  EXPECT_LT(spec->tape_length(), full->tape_length());
  EXPECT_EQ(spec->point(0.05, 5.5, 0), 0.05);
  const std::vector<double> p{-100};
  spec->set_inputs(0, p);
  EXPECT_EQ(spec->point(0.05, 5.5, 0), 5.5);
  EXPECT_EQ(spec->tape_length(), full->tape_length());
}

TEST(Specialize, NothingDecidedKeepsTheParentsTape) {
  // Over a box that holds two spheres' boundaries no min is decided: the
  // specialization is the parent's scene itself, not a copy.
  const ir::Module m = spheres(2);
  auto full = tape_field(m, m.scenes[0]);
  auto spec = full->specialized({{-0.5, -0.2, -0.2}, {2.5, 0.2, 0.2}});
  EXPECT_EQ(&spec->scene(), &full->scene());
  auto decided = full->specialized({{-0.3, -0.2, -0.2}, {0.3, 0.2, 0.2}});
  EXPECT_NE(&decided->scene(), &full->scene());
}

TEST(Specialize, SpecializableWhileAChoiceIsLeft) {
  // The renderers skip specialize() where it could only copy the Field.
  const ir::Module two = spheres(2), one = spheres(1);
  EXPECT_FALSE(tape_field(one, one.scenes[0])->specializable());  // no min at all
  auto full = tape_field(two, two.scenes[0]);
  EXPECT_TRUE(full->specializable());
  // Nothing decided: the min is still there to decide over a smaller box.
  EXPECT_TRUE(full->specialized({{-0.5, -0.2, -0.2}, {2.5, 0.2, 0.2}})->specializable());
  auto decided = full->specialized({{-0.3, -0.2, -0.2}, {0.3, 0.2, 0.2}});
  EXPECT_FALSE(decided->specializable());
  EXPECT_FALSE(decided->clone()->specializable());
  // New inputs restore the full tape, and its min with it.
  const std::vector<double> none;
  decided->set_inputs(1, none);
  EXPECT_TRUE(decided->specializable());
}

TEST(Specialize, AChosenOperandReadAgainLaterKeepsItsValue) {
  // field = min(a, b) * a + min(min(a, b), c): the kept operand a of both
  // mins is also read directly, and the inner min is an alias the outer
  // one resolves through; a must reach every reader from one slot.
  ir::Module m;
  ir::Function fn;
  ir::Builder b(fn);
  const ir::ValueId x = b.coord(ir::Op::X), y = b.coord(ir::Op::Y);
  const ir::ValueId a = b.op(ir::Op::Sub, x, b.constant(3.0));  // x - 3 < 0 on the box
  const ir::ValueId bb = b.op(ir::Op::Add, b.op(ir::Op::Sqr, y), b.constant(1.0));
  const ir::ValueId c = b.op(ir::Op::Add, y, b.constant(5.0));
  const ir::ValueId m1 = b.op(ir::Op::Min, a, bb);
  fn.field = fn.surface = b.op(ir::Op::Add, b.op(ir::Op::Mul, m1, a), b.op(ir::Op::Min, m1, c));
  fn.material = b.constant(0);
  m.scenes.push_back(fn);
  auto full = tape_field(m, m.scenes[0]);
  const Box box{{0, -1, 0}, {1, 1, 0.5}};
  auto spec = full->specialized(region_of(box));
  // The field tape is the all tape here (constant material, surface =
  // field): one instruction more, the material's 0.
  EXPECT_EQ(full->tape_length(), 14u);
  EXPECT_EQ(spec->tape_length(), 6u);  // x, 3, a, m1 * a as a * a, the sum, the material
  std::mt19937_64 rng(11);
  EXPECT_EQ(check_region(*full, *spec, box, rng, "aliases"), 0);
}

TEST(Specialize, UndecidedRebuildIsTheSameTape) {
  // specialize_tape with no choice decided keeps every instruction, in
  // order, and needs no more slots than the tape it starts from.
  for (const std::string& s : test::paper_scenes()) {
    const test::Compiled c = test::compile_paper(s);
    ASSERT_NE(c.fn, nullptr);
    auto full = tape_field(c.module(), *c.fn);
    const Tape& all = full->scene().all;
    TapeScratch scratch;
    const std::vector<std::uint8_t> none(all.instrs.size(), kBoth);
    const std::size_t roots[] = {kAllField, kAllMaterial, kAllSurface};
    const Tape again = specialize_tape(all, none, roots, scratch);
    ASSERT_EQ(again.instrs.size(), all.instrs.size()) << s;
    EXPECT_LE(again.num_slots, all.num_slots) << s;
    for (std::size_t i = 0; i < all.instrs.size(); ++i) EXPECT_EQ(again.instrs[i].op, all.instrs[i].op) << s << " " << i;
    for (std::size_t r = 0; r < 3; ++r) EXPECT_EQ(again.result_pos[r], all.result_pos[r]) << s;
  }
}

// Two tapes equal in every field the VM and a further specialization read.
void expect_same_tape(const Tape& a, const Tape& b, const std::string& where) {
  ASSERT_EQ(a.instrs.size(), b.instrs.size()) << where;
  for (std::size_t i = 0; i < a.instrs.size(); ++i) {
    const Instr &x = a.instrs[i], &y = b.instrs[i];
    EXPECT_TRUE(x.op == y.op && x.out == y.out && x.a == y.a && x.b == y.b && x.c == y.c && x.iimm == y.iimm)
        << where << " " << i;
    EXPECT_EQ(a.args[i], b.args[i]) << where << " " << i;
  }
  EXPECT_EQ(a.num_slots, b.num_slots) << where;
  EXPECT_EQ(a.results, b.results) << where;
  EXPECT_EQ(a.result_pos, b.result_pos) << where;
  EXPECT_EQ(a.num_params, b.num_params) << where;
}

TEST(Specialize, AReusedScratchGivesTheTapeAFreshOneGives) {
  // specialize_tape leaves its per-position scratch clean for the next call
  // (clearing what it set) and remembers resolved chains per call only: one
  // scratch over tapes of different lengths, random choices and a call that
  // throws in between builds the same tapes as a fresh scratch per call.
  const ir::Module big = spheres(40), small = spheres(3);
  auto big_field = tape_field(big, big.scenes[0]), small_field = tape_field(small, small.scenes[0]);
  const Tape* tapes[] = {&big_field->scene().all, &small_field->scene().all};
  const std::size_t roots[] = {kAllField, kAllMaterial, kAllSurface};
  std::mt19937_64 rng(5);
  TapeScratch reused;
  for (int round = 0; round < 40; ++round) {
    const Tape& tape = *tapes[round % 2];
    std::vector<std::uint8_t> choices(tape.instrs.size(), kBoth);
    std::size_t decided = 0;
    for (std::size_t i = 0; i < choices.size(); ++i) {
      const ir::Op op = tape.instrs[i].op;
      if ((op == ir::Op::Min || op == ir::Op::Max) && rng() % 3 != 0) {
        choices[i] = rng() % 2 ? kOperand0 : kOperand1;
        ++decided;
      }
    }
    ASSERT_GT(decided, 0u);
    if (round % 5 == 4) {  // a choice no min has, met after the root took its slot: refused
      std::vector<std::uint8_t> bad(tape.instrs.size(), kBoth);
      const std::uint32_t inner = tape.args[tape.result_pos[kAllField]][0];
      ASSERT_EQ(tape.instrs[inner].op, ir::Op::Min);
      bad[inner] = kOperand2;
      EXPECT_THROW(specialize_tape(tape, bad, roots, reused), InternalError);
    }
    TapeScratch fresh;
    std::vector<std::uint32_t> source_fresh, source_reused;
    const Tape want = specialize_tape(tape, choices, roots, fresh, &source_fresh);
    const Tape got = specialize_tape(tape, choices, roots, reused, &source_reused);
    EXPECT_LT(want.instrs.size(), tape.instrs.size());
    expect_same_tape(want, got, "round " + std::to_string(round));
    EXPECT_EQ(source_fresh, source_reused) << round;
    for (std::size_t i = 0; i < source_fresh.size(); ++i)
      EXPECT_EQ(tape.instrs[source_fresh[i]].op, want.instrs[i].op) << round << " " << i;
  }
}

TEST(Specialize, ClonesShareTheTape) {
  const ir::Module m = spheres(10);
  auto full = tape_field(m, m.scenes[0]);
  auto spec = full->specialized({{-0.3, -0.2, -0.2}, {0.3, 0.2, 0.2}});
  auto copy = spec->clone();
  auto* tape_copy = dynamic_cast<TapeField*>(copy.get());
  ASSERT_NE(tape_copy, nullptr);
  EXPECT_EQ(&tape_copy->scene(), &spec->scene());
  EXPECT_EQ(copy->point(0.1, 0, 0), spec->point(0.1, 0, 0));
}

}  // namespace
}  // namespace csg::eval
