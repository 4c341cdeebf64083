// The interpreter behind the renderers' Field interface: batches agree with
// the scalar evaluators, inputs are bound and survive clone(), float boxes
// are sound, and describe_scene carries what renderers need.
#include "compiler/ir/interpreter_field.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "compiler/ir/builder.hpp"
#include "compiler/ir/interpreter.hpp"

namespace csg::ir {
namespace {

// f = x^2 + y^2 + z^2 - r^2 + t, r a param (default 1); material 1 where x > 0;
// surface = f - 1 (distinct from the field, as a shading function may be).
Module sphere_module() {
  Module m;
  m.params.push_back({"r", 1, 0.5, 2});
  m.materials.resize(2);
  m.materials[0].name = "default";
  m.materials[1].name = "gold";
  m.materials[1].color[0] = 1;
  m.materials[1].transparency = 0.25;
  Function fn;
  fn.name = "main";
  fn.bounds_lo[0] = -3;
  fn.bounds_hi[2] = 4;
  Builder b(fn);
  const ValueId x = b.coord(Op::X), y = b.coord(Op::Y), z = b.coord(Op::Z), t = b.coord(Op::T);
  const ValueId r = b.param(0);
  const ValueId sum = b.op(Op::Add, b.op(Op::Add, b.op(Op::Sqr, x), b.op(Op::Sqr, y)), b.op(Op::Sqr, z));
  fn.field = b.op(Op::Add, b.op(Op::Sub, sum, b.op(Op::Sqr, r)), t);
  fn.surface = b.op(Op::Sub, fn.field, b.constant(1));
  fn.material = b.op(Op::Select, b.op(Op::Lt, b.constant(0), x), b.constant(1), b.constant(0));
  m.scenes.push_back(fn);
  return m;
}

TEST(InterpreterField, BatchesMatchTheScalarEvaluators) {
  const Module m = sphere_module();
  const Function& fn = m.scenes[0];
  const auto field = interpreter_field(m, fn, 0.5, std::vector<double>{1.5});
  const std::vector<double> xs{0, 1, -2, 0.25}, ys{0, 1, 0.5, -1}, zs{0, 0, 3, 0.75};
  std::vector<double> out(xs.size()), surface(xs.size()), material(xs.size());
  field->points({xs, ys, zs}, out);
  field->surface_points({xs, ys, zs}, surface);
  field->materials({xs, ys, zs}, material);
  const std::vector<double> params{1.5};
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const auto want = eval_point<double>(fn, xs[i], ys[i], zs[i], 0.5, params);
    EXPECT_EQ(out[i], want.field) << i;
    EXPECT_EQ(material[i], want.material) << i;
    EXPECT_EQ(surface[i], want.field - 1) << i;
  }
  const auto g = field->gradient<double>(1, 2, 3);
  EXPECT_EQ(g.value, 14 - 2.25 + 0.5);
  EXPECT_EQ(g.dx, 2);
  EXPECT_EQ(g.dy, 4);
  EXPECT_EQ(g.dz, 6);
}

TEST(InterpreterField, InputsAreBoundAndCloned) {
  const Module m = sphere_module();
  const auto field = interpreter_field(m, m.scenes[0]);  // defaults: r = 1, t = 0
  EXPECT_EQ(field->point(1, 0, 0), 0);
  field->set_inputs(2, std::vector<double>{2});
  EXPECT_EQ(field->point(1, 0, 0), 1 - 4 + 2);
  const auto copy = field->clone();
  EXPECT_EQ(copy->point(1, 0, 0), 1 - 4 + 2);
  field->set_inputs(0, {});  // back to the defaults; the clone keeps its own
  EXPECT_EQ(field->point(1, 0, 0), 0);
  EXPECT_EQ(copy->point(1, 0, 0), 1 - 4 + 2);
  const auto region = copy->specialize({{0, 0, 0}, {1, 1, 1}});
  EXPECT_EQ(region->point(0.5, 0.5, 0.5), copy->point(0.5, 0.5, 0.5));
}

TEST(InterpreterField, BoxesEncloseInBothPrecisions) {
  const Module m = sphere_module();
  // t = 0.1 is not a float: the float box must still cover the real value.
  const auto field = interpreter_field(m, m.scenes[0], 0.1);
  using D = ia::Interval<double>;
  using F = ia::Interval<float>;
  const D d = field->box(D::of(0, 1), D::of(0, 1), D::of(0, 1));
  const F f = field->box(F::of(0, 1), F::of(0, 1), F::of(0, 1));
  for (double v : {0.0, 0.3, 0.7, 1.0}) {
    const double exact = field->point(v, v, v);
    EXPECT_TRUE(d.lo <= exact && exact <= d.hi) << v;
    EXPECT_TRUE(double{f.lo} <= exact && exact <= double{f.hi}) << v;
  }
  EXPECT_LE(double{f.lo}, -0.9);  // min: -1 + 0.1
  EXPECT_LT(double{f.lo}, 0.1 - 1);
  std::vector<D> xs{D::of(0, 1)}, ys{D::of(0, 1)};
  std::vector<D> zs, out(1);
  EXPECT_THROW(field->boxes({xs, ys, zs}, out), std::invalid_argument);
}

TEST(InterpreterField, DescribeSceneCarriesBoundsMaterialsParams) {
  const Module m = sphere_module();
  const render::SceneDesc d = describe_scene(m, m.scenes[0]);
  EXPECT_EQ(d.name, "main");
  EXPECT_EQ(d.bounds_lo[0], -3);
  EXPECT_EQ(d.bounds_hi[2], 4);
  ASSERT_EQ(d.materials.size(), 2u);
  EXPECT_EQ(d.materials[1].name, "gold");
  EXPECT_EQ(d.materials[1].color[0], 1);
  EXPECT_EQ(d.materials[1].transparency, 0.25);
  ASSERT_EQ(d.params.size(), 1u);
  EXPECT_EQ(d.params[0].name, "r");
  EXPECT_EQ(d.params[0].default_value, 1);
  EXPECT_EQ(d.params[0].hi, 2);
}

}  // namespace
}  // namespace csg::ir
