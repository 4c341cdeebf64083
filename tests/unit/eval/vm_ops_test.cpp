// The tape VM against the interpreter on the op catalogue (every op of
// Ops.def, one instruction each): points bit-equal in double and float,
// boxes bit-equal in double and float, the 8-lane boxes bit-equal to the
// per-box float ones, gradients bit-equal; random DAGs of every op the same
// way; and the slot allocation.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "compiler/eval/tape_field.hpp"
#include "compiler/ir/builder.hpp"
#include "compiler/ir/interpreter.hpp"
#include "tests/unit/eval/eval_test_util.hpp"
#include "tests/unit/ir/ir_test_util.hpp"

namespace csg::eval {
namespace {

using test::same;

constexpr ir::Op kOps[] = {
#define OP(id, name, arity, result, operands, commutes, infix, interval, meaning) ir::Op::id,
#include "compiler/ir/Ops.def"
#undef OP
};

// field = op over x, y, z (booleans from x < y, y < z, turned into numbers by
// select); pown with exponent `n`; material = the op's value too.
ir::Module single_op(ir::Op op, std::int64_t n) {
  ir::Module m;
  m.params = {{"a", 0.75, -1, 1}, {"b", -1.5, -2, 2}};
  ir::Function fn;
  fn.name = "op";
  fn.bounds_lo[0] = fn.bounds_lo[1] = fn.bounds_lo[2] = -3;
  fn.bounds_hi[0] = fn.bounds_hi[1] = fn.bounds_hi[2] = 3;
  ir::Builder b(fn);
  const ir::ValueId x = b.coord(ir::Op::X), y = b.coord(ir::Op::Y), z = b.coord(ir::Op::Z);
  const ir::ValueId one = b.constant(1), zero = b.constant(0);
  const ir::ValueId p = b.op(ir::Op::Lt, x, y), q = b.op(ir::Op::Lt, y, z);
  const ir::OpInfo& info = ir::op_info(op);
  ir::ValueId r = 0;
  if (info.result == ir::ValueType::B) {
    ir::ValueId v = 0;
    if (op == ir::Op::BConst) v = b.bconst(n % 2 != 0);
    else if (op == ir::Op::And || op == ir::Op::Or) v = b.op(op, p, q);
    else if (op == ir::Op::Not) v = b.op(op, p);
    else v = b.op(op, x, y);
    r = b.op(ir::Op::Select, v, one, zero);
  } else if (op == ir::Op::Const) {
    r = b.op(ir::Op::Add, x, b.constant(0.1, 0.09999999999999999, 0.1));  // inexact: 1/10
  } else if (op == ir::Op::X || op == ir::Op::Y || op == ir::Op::Z || op == ir::Op::T) {
    r = b.op(ir::Op::Mul, b.coord(op), x);
  } else if (op == ir::Op::Param) {
    r = b.op(ir::Op::Add, b.param(n % 2), y);
  } else if (op == ir::Op::Pown) {
    r = b.pown(x, n);
  } else if (op == ir::Op::Select) {
    r = b.op(op, p, y, z);
  } else if (info.arity == 3) {
    r = b.op(op, x, y, z);  // the blends: z as alpha or k spans their monotone and naive cases
  } else if (info.arity == 1) {
    r = b.op(op, x);
  } else {
    r = b.op(op, x, y);
  }
  fn.field = r;
  fn.surface = b.op(ir::Op::Sub, r, one);
  fn.material = r;
  m.scenes.push_back(fn);
  return m;
}

// Points and boxes that hit each op's edges: zero, signs, small and large.
std::vector<double> probes() { return {0.0, -0.0, 1.0, -1.0, 0.5, -2.5, 3.0, 1e-300, -7e30, 2.0}; }

void compare(const ir::Module& m, const ir::Function& fn, const std::string& what) {
  SCOPED_TRACE(what);
  const double t = 0.375;
  const std::vector<double> params = ir::default_params(m);
  auto field = tape_field(m, fn, t, params);
  ir::PointEvaluator<double> pd(fn), surface(ir::surface_function(fn));
  ir::PointEvaluator<float> pf(fn);
  ir::BoxEvaluator<double> bd(fn);
  ir::BoxEvaluator<float> bf(fn);
  ir::GradientEvaluator<double> gd(fn);
  ir::GradientEvaluator<float> gf(fn);

  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, probes().size() - 1);
  std::uniform_real_distribution<double> u(-3, 3);
  const std::vector<double> v = probes();
  // 21 elements: two full 8-lane passes and a short one.
  std::vector<double> xs, ys, zs;
  std::vector<float> xf, yf, zf;
  std::vector<ia::Interval<double>> bx, by, bz;
  std::vector<ia::Interval<float>> fx, fy, fz;
  for (int i = 0; i < 21; ++i) {
    const double a = i < 10 ? v[pick(rng)] : u(rng), b = i < 10 ? v[pick(rng)] : u(rng), c = u(rng);
    xs.push_back(a), ys.push_back(b), zs.push_back(c);
    xf.push_back(static_cast<float>(a)), yf.push_back(static_cast<float>(b)), zf.push_back(static_cast<float>(c));
    const auto box = [&](double lo) {
      const double w = i % 3 == 0 ? 0.0 : std::abs(u(rng));
      return ia::Interval<double>::of(lo, lo + w);
    };
    bx.push_back(box(a)), by.push_back(box(b)), bz.push_back(box(c));
    fx.push_back(enclose<float>(bx.back().lo, bx.back().hi));
    fy.push_back(enclose<float>(by.back().lo, by.back().hi));
    fz.push_back(enclose<float>(bz.back().lo, bz.back().hi));
  }
  const std::size_t n = xs.size();
  std::vector<double> od(n), sd(n), md(n);
  std::vector<float> of(n);
  std::vector<ia::Interval<double>> obd(n);
  std::vector<ia::Interval<float>> obf(n), obf1(n);
  std::vector<render::FieldGradient<double>> ogd(n);
  std::vector<render::FieldGradient<float>> ogf(n);
  field->points({xs, ys, zs}, od);
  field->points({xf, yf, zf}, of);
  field->surface_points({xs, ys, zs}, sd);
  field->materials({xs, ys, zs}, md);
  field->boxes({bx, by, bz}, obd);
  field->boxes({fx, fy, fz}, obf);
  field->gradients({xs, ys, zs}, ogd);
  field->gradients({xf, yf, zf}, ogf);
  Vm vm;
  vm.boxes<float>(field->scene().field(), {fx, fy, fz}, obf1, {t, params});
  const auto tf = ia::Interval<float>::of(ia::float_down(t), ia::float_up(t));
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE(i);
    const auto wd = pd.eval(xs[i], ys[i], zs[i], t, params);
    EXPECT_TRUE(same(od[i], wd.field)) << od[i] << " vs " << wd.field;
    EXPECT_TRUE(same(md[i], wd.material));
    EXPECT_TRUE(same(sd[i], surface.eval(xs[i], ys[i], zs[i], t, params).field));
    const auto wf = pf.eval(xf[i], yf[i], zf[i], static_cast<float>(t), params);
    EXPECT_TRUE(same(of[i], wf.field)) << of[i] << " vs " << wf.field;
    const auto wbd = bd.eval(bx[i], by[i], bz[i], t, params);
    EXPECT_TRUE(same(obd[i], wbd)) << obd[i].lo << " " << obd[i].hi << " vs " << wbd.lo << " " << wbd.hi;
    const auto wbf = bf.eval(fx[i], fy[i], fz[i], tf, params);
    EXPECT_TRUE(same(obf[i], wbf)) << obf[i].lo << " " << obf[i].hi << " vs " << wbf.lo << " " << wbf.hi;
    EXPECT_TRUE(same(obf[i], obf1[i])) << "8 lanes vs one box";
    const auto g = gd.eval(xs[i], ys[i], zs[i], t, params);
    EXPECT_TRUE(same(ogd[i].value, g.value) && same(ogd[i].dx, g.dfdx) && same(ogd[i].dy, g.dfdy) &&
                same(ogd[i].dz, g.dfdz));
    const auto h = gf.eval(xf[i], yf[i], zf[i], static_cast<float>(t), params);
    EXPECT_TRUE(same(ogf[i].value, h.value) && same(ogf[i].dx, h.dfdx) && same(ogf[i].dy, h.dfdy) &&
                same(ogf[i].dz, h.dfdz));
  }
}

TEST(TapeVm, EveryOpAgreesWithTheInterpreter) {
  for (ir::Op op : kOps)
    for (std::int64_t n : {-3, 0, 1, 2, 5}) {
      if (op != ir::Op::Pown && n != 1 && !(op == ir::Op::BConst && n == 2) && !(op == ir::Op::Param && n == 0))
        continue;
      const ir::Module m = single_op(op, n);
      compare(m, m.scenes[0], std::string(ir::op_info(op).name) + " n=" + std::to_string(n));
    }
}

// Random DAGs over every op of Ops.def (tests/unit/ir/ir_test_util.hpp):
// whole programs, where the ops feed each other and slots are reused.
TEST(TapeVm, RandomModulesAgreeWithTheInterpreter) {
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    ir::Module m = ir::test::random_module(seed, {.size = 30});
    ir::Function& fn = m.scenes[0];
    for (int a = 0; a < 3; ++a) fn.bounds_lo[a] = -3, fn.bounds_hi[a] = 3;
    fn.surface = fn.field;
    compare(m, fn, "seed " + std::to_string(seed) + "\n" + ir::print_module(m));
  }
}

TEST(TapeVm, SlotsAreReusedAfterTheLastUse) {
  // A chain of 200 adds keeps two values live at a time.
  ir::Function fn;
  ir::Builder b(fn);
  ir::ValueId acc = b.coord(ir::Op::X);
  for (int i = 0; i < 200; ++i) acc = b.op(ir::Op::Add, b.op(ir::Op::Sqr, acc), b.constant(i));
  fn.field = fn.material = fn.surface = acc;
  const Tape tape = build_tape(fn, std::span<const ir::ValueId>(&fn.field, 1));
  EXPECT_EQ(tape.instrs.size(), fn.instrs.size());
  EXPECT_LE(tape.num_slots, 3u);
  // Values still read later never share a slot with a newer value.
  std::vector<double> xs{0.5, -0.25, 1e-3}, out(3), y(3, 0.0);
  ir::Module m;
  m.scenes.push_back(fn);
  auto field = tape_field(m, m.scenes[0]);
  field->points({xs, y, y}, out);
  for (std::size_t i = 0; i < xs.size(); ++i)
    EXPECT_TRUE(same(out[i], ir::eval_point<double>(fn, xs[i], 0.0, 0.0, 0.0, {}).field));
}

TEST(TapeVm, DeadValuesAreNotOnTheTape) {
  ir::Function fn;
  ir::Builder b(fn);
  const ir::ValueId x = b.coord(ir::Op::X);
  b.op(ir::Op::Sin, b.op(ir::Op::Exp, x));  // unused
  fn.field = fn.material = fn.surface = b.op(ir::Op::Sqr, x);
  ir::Module m;
  m.scenes.push_back(fn);
  EXPECT_EQ(tape_field(m, m.scenes[0])->tape_length(), 2u);
}

TEST(TapeVm, BatchSpansOfDifferentLengthsAreRefused) {
  const ir::Module m = single_op(ir::Op::Add, 1);
  auto field = tape_field(m, m.scenes[0]);
  std::vector<double> a(3), b(2), out(3);
  EXPECT_THROW(field->points({a, b, a}, out), std::invalid_argument);
}

TEST(TapeVm, AModuleWithoutTheParamsItReadsIsRefused) {
  ir::Module m = single_op(ir::Op::Param, 1);
  m.params.clear();
  EXPECT_THROW(tape_field(m, m.scenes[0]), std::invalid_argument);
}

}  // namespace
}  // namespace csg::eval
