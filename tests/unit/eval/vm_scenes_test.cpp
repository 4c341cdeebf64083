// The tape VM against the interpreter on every paper scene, at random points
// and over random boxes: points, surface values, materials and gradients
// bit-equal in double and float, boxes bit-equal in double and float, and
// the 8-lane float boxes bit-equal to one-box-at-a-time float boxes.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "compiler/eval/tape_field.hpp"
#include "compiler/ir/interpreter.hpp"
#include "tests/unit/eval/eval_test_util.hpp"
#include "tests/unit/eval/paper_scenes.hpp"

namespace csg::eval {
namespace {

using test::same;

class PaperScene : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperScene, VmEqualsTheInterpreter) {
  const test::Compiled c = test::compile_paper(GetParam());
  ASSERT_NE(c.fn, nullptr);
  const ir::Module& m = c.module();
  const ir::Function& fn = *c.fn;
  const double t = 0.625;
  const std::vector<double> params = ir::default_params(m);
  auto field = tape_field(m, fn, t, params);
  ir::PointEvaluator<double> pd(fn), surface(ir::surface_function(fn));
  ir::PointEvaluator<float> pf(fn);
  ir::BoxEvaluator<double> bd(fn);
  ir::BoxEvaluator<float> bf(fn);
  ir::GradientEvaluator<double> gd(fn);

  std::mt19937_64 rng(11);
  constexpr std::size_t n = 203;  // not a multiple of 8
  std::vector<double> xs(n), ys(n), zs(n);
  std::vector<float> xf(n), yf(n), zf(n);
  std::vector<ia::Interval<double>> bx(n), by(n), bz(n);
  std::vector<ia::Interval<float>> fx(n), fy(n), fz(n);
  for (std::size_t i = 0; i < n; ++i) {
    const test::Box b = test::random_box(fn, rng);
    double q[3];
    test::point_in(b, 8, rng, q);
    xs[i] = q[0], ys[i] = q[1], zs[i] = q[2];
    xf[i] = static_cast<float>(q[0]), yf[i] = static_cast<float>(q[1]), zf[i] = static_cast<float>(q[2]);
    bx[i] = ia::Interval<double>::of(b.lo[0], b.hi[0]);
    by[i] = ia::Interval<double>::of(b.lo[1], b.hi[1]);
    bz[i] = ia::Interval<double>::of(b.lo[2], b.hi[2]);
    fx[i] = enclose<float>(b.lo[0], b.hi[0]), fy[i] = enclose<float>(b.lo[1], b.hi[1]);
    fz[i] = enclose<float>(b.lo[2], b.hi[2]);
  }
  std::vector<double> od(n), sd(n), md(n);
  std::vector<float> of(n);
  std::vector<ia::Interval<double>> obd(n);
  std::vector<ia::Interval<float>> obf(n), obf1(n);
  std::vector<render::FieldGradient<double>> og(n);
  field->points({xs, ys, zs}, od);
  field->points({xf, yf, zf}, of);
  field->surface_points({xs, ys, zs}, sd);
  field->materials({xs, ys, zs}, md);
  field->boxes({bx, by, bz}, obd);
  field->boxes({fx, fy, fz}, obf);
  field->gradients({xs, ys, zs}, og);
  Vm vm;
  vm.boxes<float>(field->scene().field(), {fx, fy, fz}, obf1, {t, params});
  const auto tf = enclose<float>(t, t);
  int failures = 0;
  for (std::size_t i = 0; i < n && failures < 5; ++i) {
    const auto wd = pd.eval(xs[i], ys[i], zs[i], t, params);
    const auto wf = pf.eval(xf[i], yf[i], zf[i], static_cast<float>(t), params);
    const auto wbd = bd.eval(bx[i], by[i], bz[i], t, params);
    const auto wbf = bf.eval(fx[i], fy[i], fz[i], tf, params);
    const auto g = gd.eval(xs[i], ys[i], zs[i], t, params);
    const bool ok = same(od[i], wd.field) && same(md[i], wd.material) &&
                    same(sd[i], surface.eval(xs[i], ys[i], zs[i], t, params).field) && same(of[i], wf.field) &&
                    same(obd[i], wbd) && same(obf[i], wbf) && same(obf[i], obf1[i]) && same(og[i].value, g.value) &&
                    same(og[i].dx, g.dfdx) && same(og[i].dy, g.dfdy) && same(og[i].dz, g.dfdz);
    if (!ok) {
      ++failures;
      ADD_FAILURE() << "element " << i << ": point " << od[i] << " vs " << wd.field << ", float " << of[i] << " vs "
                    << wf.field << ", box [" << obd[i].lo << ", " << obd[i].hi << "] vs [" << wbd.lo << ", "
                    << wbd.hi << "], float box [" << obf[i].lo << ", " << obf[i].hi << "] vs [" << wbf.lo << ", "
                    << wbf.hi << "]";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScene, ::testing::ValuesIn(test::paper_scenes()),
                         [](const auto& p) { return p.param; });

TEST(PaperScenes, ThereAreScenes) { EXPECT_GE(test::paper_scenes().size(), 20u); }

}  // namespace
}  // namespace csg::eval
