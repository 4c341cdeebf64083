// Every primitive of the paper's Table 1, compiled from
// examples/paper/primitives/NAME.csg, equals its formula at random points.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <ostream>
#include <random>

#include "compiler/ir/interpreter.hpp"
#include "tests/support/compile_example.hpp"

namespace csg::test {
namespace {

using Formula = std::function<double(double, double, double)>;

double sq(double v) { return v * v; }
double cube(double v) { return v * v * v; }

struct Primitive {
  const char* name;
  Formula f;
};
// Readable ctest names (gtest would print the object's bytes).
void PrintTo(const Primitive& p, std::ostream* os) { *os << p.name; }

const Primitive kPrimitives[] = {
    {"sphere", [](double x, double y, double z) { return sq(x) + sq(y) + sq(z) - 1; }},
    {"pseudo_cube", [](double x, double y, double z) { return std::pow(x, 500) + std::pow(y, 500) + std::pow(z, 500) - 1; }},
    {"cylinder", [](double x, double y, double) { return sq(x) + sq(y) - 1; }},
    {"torus", [](double x, double y, double z) { return sq(1 - std::sqrt(sq(x) + sq(y))) + sq(z) - 0.125; }},
    {"bretzel4",
     [](double x, double y, double z) {
       return 0.1 * sq(sq(x) * sq(1.21 - sq(x)) * cube(3.8 - sq(x)) - 10 * sq(y)) + 60 * sq(z) - 2;
     }},
    {"tangle",
     [](double x, double y, double z) {
       return std::pow(x, 4) - 5 * sq(x) + std::pow(y, 4) - 5 * sq(y) + std::pow(z, 4) - 5 * sq(z) + 11.8;
     }},
    {"decocube",
     [](double x, double y, double z) {
       double a = sq(sq(x) + sq(y) - 0.64) + sq(sq(z) - 1);
       double b = sq(sq(y) + sq(z) - 0.64) + sq(sq(x) - 1);
       double c = sq(sq(z) + sq(x) - 0.64) + sq(sq(y) - 1);
       return a * b * c - 0.02;
     }},
    {"superquadric",
     [](double x, double y, double z) {
       return std::pow(x, 200) + std::pow(0.5 * std::pow(y, 4) + 0.5 * std::pow(z, 4), 4) - 1;
     }},
    {"ellipsoid", [](double x, double y, double z) { return 0.25 * sq(x) + 0.25 * sq(y) + sq(z) - 1; }},
    {"heart",
     [](double x, double y, double z) { return cube(2 * sq(x) + sq(y) + sq(z) - 1) - (0.1 * sq(x) + sq(y)) * cube(z); }},
    {"citrus", [](double x, double y, double z) { return sq(x) + sq(z) - 4 * cube(y) * cube(1 - 0.5 * y); }},
    {"trigonometric",
     [](double x, double y, double z) { return sq(1 - std::sqrt(sq(x) + sq(y))) + cube(std::sin(z)) - 0.125; }},
};

// The IR may evaluate in another order than the formula; both round, so
// compare with a tolerance scaled by the size of the terms.
bool close(double got, double want) {
  if (std::isinf(want) || std::isinf(got)) return got == want;
  return std::abs(got - want) <= 1e-9 * (1 + std::abs(want));
}

class PrimitiveTest : public ::testing::TestWithParam<Primitive> {};

TEST_P(PrimitiveTest, MatchesTheFormula) {
  const Primitive& p = GetParam();
  auto c = compile_or_fail(std::string("examples/paper/primitives/") + p.name + ".csg");
  if (!c->ok()) return;
  const ir::Function* fn = driver::select_scene(*c, "");
  ASSERT_NE(fn, nullptr);
  ir::PointEvaluator<double> ev(*fn);
  std::vector<double> params = ir::default_params(*c->module);
  std::mt19937_64 rng(42);
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    double q[3];
    for (int a = 0; a < 3; ++a) {
      // Inside the scene's bounds and a little beyond.
      double lo = fn->bounds_lo[a], hi = fn->bounds_hi[a], pad = 0.25 * (hi - lo);
      q[a] = std::uniform_real_distribution<double>(lo - pad, hi + pad)(rng);
    }
    double want = p.f(q[0], q[1], q[2]);
    double got = ev.eval(q[0], q[1], q[2], 0.0, params).field;
    EXPECT_TRUE(close(got, want)) << p.name << " at (" << q[0] << ", " << q[1] << ", " << q[2] << "): got " << got
                                  << ", formula " << want;
    ++checked;
  }
  // Exact points: the formula's value at the origin and on an axis.
  EXPECT_TRUE(close(ev.eval(0, 0, 0, 0, params).field, p.f(0, 0, 0)));
  EXPECT_TRUE(close(ev.eval(0.5, 0, 0, 0, params).field, p.f(0.5, 0, 0)));
  EXPECT_EQ(checked, 500);
}

INSTANTIATE_TEST_SUITE_P(Table1, PrimitiveTest, ::testing::ValuesIn(kPrimitives),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace csg::test
