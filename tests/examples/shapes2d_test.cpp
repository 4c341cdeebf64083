// stdlib repeat.csg and shapes2d.csg: each function's scene equals its formula
// (written here apart from the .csg) at random points, its box enclosures hold
// sampled points (boxes up to the whole scene: many periods), and a box that
// spans several periods gives the fold's whole cell, no wider, on the
// interpreter (double, float) and the tape VM.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "compiler/eval/tape_field.hpp"
#include "tests/examples/enclosure_check.hpp"
#include "tests/support/compile_example.hpp"

namespace csg::test {
namespace {

constexpr double kPi = std::numbers::pi;

const char* const kProgram = R"(
import primitives;
import repeat;
import shapes2d;
import materials;
let ball = sphere(r: 0.3, center: vec3(0.1, 0.05, 0));
let star = [vec2(0.8, 0), vec2(0.2, 0.25), vec2(0, 0.9), vec2(-0.3, 0.1), vec2(-0.7, -0.6), vec2(0.1, -0.2)];
let star_cw = [vec2(0.5, -0.2), vec2(-0.6, -0.7), vec2(-0.1, 0.8), vec2(0.5, -0.2)];
scene rep_x bounds(vec3(-3), vec3(3)) = repeat_x(ball, 0.7);
scene rep_y bounds(vec3(-3), vec3(3)) = repeat_y(ball, 0.7);
scene rep_z bounds(vec3(-3), vec3(3)) = repeat_z(ball, 0.7);
scene grid bounds(vec3(-3), vec3(3)) = repeat(ball, vec3(0.7, 0.9, 0));
scene rep_n bounds(vec3(-3), vec3(3)) = repeat_n(ball, vec3(0.7, 0.9, 0.5), vec3(4, 2, 1));
scene polar_z bounds(vec3(-3), vec3(3)) = polar(sphere(r: 0.3, center: vec3(1, 0.2, 0.1)), 5);
scene polar_x bounds(vec3(-3), vec3(3)) = polar(sphere(r: 0.3, center: vec3(0.1, 1, 0.2)), 7, vec3(1, 0, 0));
scene polar_axis bounds(vec3(-3), vec3(3)) = polar(sphere(r: 0.3, center: vec3(1, 0.2, 0.1)), 6, vec3(1, 1, 1));
scene circle bounds(vec3(-3), vec3(3)) = circle(r: 0.6, center: vec2(0.2, -0.1));
scene rectangle bounds(vec3(-3), vec3(3)) = rectangle(size: vec2(1.2, 0.5), center: vec2(-0.2, 0.3));
scene polygon bounds(vec3(-3), vec3(3)) = polygon(star);
scene polygon_cw bounds(vec3(-3), vec3(3)) = polygon_xy([vec3(c, 7) for c in star_cw]);
scene csg2 bounds(vec3(-3), vec3(3)) = (circle(r: 0.6) | rectangle(size: vec2(1.6, 0.3))) \ circle(r: 0.2, center: vec2(0.3, 0));
scene extrude bounds(vec3(-3), vec3(3)) = extrude(polygon(star), 0.8);
scene revolve bounds(vec3(-3), vec3(3)) = revolve(rectangle(size: vec2(0.4, 1), center: vec2(0.7, 0.1)) | circle(r: 0.3, center: vec2(0.6, 0.5)));
scene loft bounds(vec3(-3), vec3(3)) = loft(paint(circle(r: 0.7), gold), paint(rectangle(size: vec2(0.6, 0.9)), jade), -0.5, 0.9);
scene fold_x bounds(vec3(-5), vec3(5)) = repeat_x(x, 0.7);
scene fold_n bounds(vec3(-5), vec3(10)) = repeat_n(x, vec3(1, 0, 0), vec3(5, 1, 1));
scene fold_z bounds(vec3(-5), vec3(5)) = repeat_z(z, 0.7);
scene fold_polar bounds(vec3(-5), vec3(5)) = polar(y, 6);
scene bead bounds(vec3(-5), vec3(5)) = repeat_x(sphere(r: 0.1), 1);
scene polar_cut bounds(vec3(-3), vec3(3)) = polar(sphere(r: 0.25, center: vec3(1, 0, 0)), 5);
)";

driver::Compilation& program() {
  static const std::unique_ptr<driver::Compilation> c = driver::compile_text("shapes2d.csg", kProgram, {});
  return *c;
}

using V2 = std::array<double, 2>;
using Formula = std::function<double(double, double, double)>;

// The folds, as docs/stdlib.md states them: the nearest copy, or the clamped one.
double fold(double u, double c) { return c > 0 ? u - c * std::floor(u / c + 0.5) : u; }
double fold_n(double u, double c, double n) {
  if (c <= 0) return u;
  return u - c * std::clamp(std::floor(u / c + 0.5), 0.0, std::max(std::floor(n) - 1, 0.0));
}
double ball(double x, double y, double z) { return (x - 0.1) * (x - 0.1) + (y - 0.05) * (y - 0.05) + z * z - 0.09; }
double sphere_at(double x, double y, double z, double cx, double cy, double cz) {
  return (x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz) - 0.09;
}
// The point (a, b) turned into the sector of 2 pi / n about +a.
V2 polar_fold(double a, double b, double n) {
  const double r = std::hypot(a, b), s = 2 * kPi / n;
  const double w = std::atan2(b, a) - s * std::floor(std::atan2(b, a) / s + 0.5);
  return {r * std::cos(w), r * std::sin(w)};
}
double circle(double x, double y, double r, V2 c) { return std::hypot(x - c[0], y - c[1]) - r; }
double rectangle(double x, double y, V2 size, V2 c) {
  const double dx = std::abs(x - c[0]) - size[0] / 2, dy = std::abs(y - c[1]) - size[1] / 2;
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0)) + std::min(std::max(dx, dy), 0.0);
}
// The polygon by the even-odd crossing rule (another method than the .csg's
// winding sum; the same set for a simple polygon) and the nearest edge.
double polygon(double x, double y, const std::vector<V2>& v) {
  double d2 = INFINITY;
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const double ex = v[i][0] - v[j][0], ey = v[i][1] - v[j][1], wx = x - v[j][0], wy = y - v[j][1];
    const double h = std::clamp((wx * ex + wy * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    d2 = std::min(d2, (wx - ex * h) * (wx - ex * h) + (wy - ey * h) * (wy - ey * h));
    if ((v[i][1] > y) != (v[j][1] > y) && x < v[j][0] + (y - v[j][1]) * ex / ey) inside = !inside;
  }
  return inside ? -std::sqrt(d2) : std::sqrt(d2);
}
const std::vector<V2> kStar = {{0.8, 0}, {0.2, 0.25}, {0, 0.9}, {-0.3, 0.1}, {-0.7, -0.6}, {0.1, -0.2}};
const std::vector<V2> kStarCw = {{0.5, -0.2}, {-0.6, -0.7}, {-0.1, 0.8}};
double profile(double u, double v) {
  return std::min(rectangle(u, v, {0.4, 1}, {0.7, 0.1}), circle(u, v, 0.3, {0.6, 0.5}));
}

struct Case {
  const char* scene;
  Formula f;
};

const Case kCases[] = {
    {"rep_x", [](double x, double y, double z) { return ball(fold(x, 0.7), y, z); }},
    {"rep_y", [](double x, double y, double z) { return ball(x, fold(y, 0.7), z); }},
    {"rep_z", [](double x, double y, double z) { return ball(x, y, fold(z, 0.7)); }},
    {"grid", [](double x, double y, double z) { return ball(fold(x, 0.7), fold(y, 0.9), z); }},
    {"rep_n", [](double x, double y, double z) { return ball(fold_n(x, 0.7, 4), fold_n(y, 0.9, 2), fold_n(z, 0.5, 1)); }},
    {"polar_z",
     [](double x, double y, double z) {
       const V2 q = polar_fold(x, y, 5);
       return sphere_at(q[0], q[1], z, 1, 0.2, 0.1);
     }},
    {"polar_x",  // the frame (y, z, x): sector 0 on +y, turning y toward z
     [](double x, double y, double z) {
       const V2 q = polar_fold(y, z, 7);
       return sphere_at(x, q[0], q[1], 0.1, 1, 0.2);
     }},
    {"circle", [](double x, double y, double) { return circle(x, y, 0.6, {0.2, -0.1}); }},
    {"rectangle", [](double x, double y, double) { return rectangle(x, y, {1.2, 0.5}, {-0.2, 0.3}); }},
    {"polygon", [](double x, double y, double) { return polygon(x, y, kStar); }},
    {"polygon_cw", [](double x, double y, double) { return polygon(x, y, kStarCw); }},
    {"csg2",
     [](double x, double y, double) {
       return std::max(std::min(circle(x, y, 0.6, {0, 0}), rectangle(x, y, {1.6, 0.3}, {0, 0})),
                       -circle(x, y, 0.2, {0.3, 0}));
     }},
    {"extrude", [](double x, double y, double z) { return std::max(polygon(x, y, kStar), std::abs(z) - 0.4); }},
    {"revolve", [](double x, double y, double z) { return profile(std::hypot(x, y), z); }},
    {"loft",
     [](double x, double y, double z) {
       const double w = std::clamp((z + 0.5) / 1.4, 0.0, 1.0), a = circle(x, y, 0.7, {0, 0});
       const double b = rectangle(x, y, {0.6, 0.9}, {0, 0});
       return std::max(a + (b - a) * w, std::max(-0.5 - z, z - 0.9));
     }},
};

void PrintTo(const Case& k, std::ostream* os) { *os << k.scene; }

const ir::Function* scene(const char* name) {
  driver::Compilation& c = program();
  EXPECT_TRUE(c.ok()) << "the test program does not compile";
  if (!c.ok()) return nullptr;
  const ir::Function* fn = driver::select_scene(c, name);
  EXPECT_NE(fn, nullptr) << name;
  return fn;
}

bool close(double got, double want) { return std::abs(got - want) <= 1e-9 * (1 + std::abs(want)); }

class Shapes2dTest : public ::testing::TestWithParam<Case> {};

TEST_P(Shapes2dTest, EqualsTheFormula) {
  const Case& k = GetParam();
  const ir::Function* fn = scene(k.scene);
  if (!fn) return;
  ir::PointEvaluator<double> ev(*fn);
  const std::vector<double> params = ir::default_params(*program().module);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  int failures = 0;
  for (int i = 0; i < 400 && failures < 5; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const double got = ev.eval(x, y, z, 0, params).field, want = k.f(x, y, z);
    if (!close(got, want) && failures++ < 5)
      ADD_FAILURE() << k.scene << " at (" << x << ", " << y << ", " << z << "): got " << got << ", formula " << want;
  }
}

TEST_P(Shapes2dTest, BoxesHoldSampledPoints) {
  const ir::Function* fn = scene(GetParam().scene);
  if (!fn) return;
  check_scene<double>(*program().module, *fn, 21);
  check_scene<float>(*program().module, *fn, 22);
}

INSTANTIATE_TEST_SUITE_P(Stdlib, Shapes2dTest, ::testing::ValuesIn(kCases),
                         [](const auto& param_info) { return std::string(param_info.param.scene); });

// polar about (1, 1, 1): the field is the same at the point turned by 2 pi / 6
// about the axis (Rodrigues), and equals the sphere itself on its own sector.
TEST(Shapes2d, PolarAboutAnAxisIsInvariantUnderItsTurn) {
  const ir::Function* fn = scene("polar_axis");
  if (!fn) return;
  ir::PointEvaluator<double> ev(*fn);
  const std::vector<double> params = ir::default_params(*program().module);
  const double k = 1 / std::sqrt(3.0), c = std::cos(kPi / 3), s = std::sin(kPi / 3);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 200; ++i) {
    const double p[3] = {u(rng), u(rng), u(rng)};
    const double kp = k * (p[0] + p[1] + p[2]);
    const double kx[3] = {k * (p[2] - p[1]), k * (p[0] - p[2]), k * (p[1] - p[0])};  // k x p
    double q[3];
    for (int a = 0; a < 3; ++a) q[a] = p[a] * c + kx[a] * s + k * kp * (1 - c);
    EXPECT_NEAR(ev.eval(p[0], p[1], p[2], 0, params).field, ev.eval(q[0], q[1], q[2], 0, params).field, 1e-9);
  }
  // Near the sphere's centre, which lies in sector 0 (its angle is 0.19 < pi/6).
  EXPECT_NEAR(ev.eval(1.05, 0.2, 0.1, 0, params).field, sphere_at(1.05, 0.2, 0.1, 1, 0.2, 0.1), 1e-12);
}

// A box over several periods: the folded coordinate's whole cell and no more,
// through every interval evaluator of the CPU (interpreter double and float,
// the tape VM double and float).
struct Span {
  const char* scene;
  double xlo, xhi, ylo, yhi, zlo, zhi;  // the box
  double lo, hi;              // the fold's range over it
};
const Span kSpans[] = {
    {"fold_x", 0.05, 4.1, -1, 1, -1, 1, -0.35, 0.35},    // six periods of 0.7
    {"fold_z", -1, 1, -1, 1, 0.05, 4.1, -0.35, 0.35},    // the same along z
    {"fold_x", -3.3, -3.0, -1, 1, -1, 1, -0.35, 0.35},   // across one cell boundary (-3.15)
    {"fold_n", -0.2, 9.3, -1, 1, -1, 1, -0.5, 5.3},      // five copies, then the last one's side
    // r sin w: |w| <= pi/6, r <= 2 sqrt 2 (the interval ideal, not the real range)
    {"fold_polar", -2, 2, -2, 2, -1, 1, -std::sqrt(2.0), std::sqrt(2.0)},
    // A small box astride a cell boundary, away from the copies (a ball of
    // radius 0.1 every 1): the field's real range, positive. The plain fold
    // would give the whole cell there, holding 0: a false surface.
    {"bead", 0.49, 0.51, -0.01, 0.01, -0.01, 0.01, 0.49 * 0.49 - 0.01, 0.25 + 0.0002 - 0.01},
};

TEST(Shapes2d, ABoxOverSeveralPeriodsGivesTheWholeCell) {
  const std::vector<double> params = ir::default_params(*program().module);
  for (const Span& s : kSpans) {
    const ir::Function* fn = scene(s.scene);
    if (!fn) continue;
    const auto check = [&](const char* who, double lo, double hi) {
      const double slack = 1e-6 + 1e-6 * (s.hi - s.lo);  // float rounding, of the box too
      EXPECT_LE(lo, s.lo + slack) << s.scene << " " << who << ": misses part of the cell";
      EXPECT_GE(hi, s.hi - slack) << s.scene << " " << who;
      EXPECT_GE(lo, s.lo - slack) << s.scene << " " << who << ": wider than the cell";
      EXPECT_LE(hi, s.hi + slack) << s.scene << " " << who;
    };
    using Id = ia::Interval<double>;
    using If = ia::Interval<float>;
    const Id bx = Id::of(s.xlo, s.xhi), by = Id::of(s.ylo, s.yhi), bz = Id::of(s.zlo, s.zhi);
    const If fx = If::of(static_cast<float>(s.xlo), static_cast<float>(s.xhi));
    const If fy = If::of(static_cast<float>(s.ylo), static_cast<float>(s.yhi));
    const If fz = If::of(static_cast<float>(s.zlo), static_cast<float>(s.zhi));
    const Id d = ir::BoxEvaluator<double>(*fn).eval(bx, by, bz, 0, params);
    check("interpreter double", d.lo, d.hi);
    const If f = ir::BoxEvaluator<float>(*fn).eval(fx, fy, fz, If::of(0, 0), params);
    check("interpreter float", f.lo, f.hi);
    auto vm = eval::tape_field(*program().module, *fn, 0, params);
    Id vd[1];
    vm->boxes(render::BoxBatch<double>{{&bx, 1}, {&by, 1}, {&bz, 1}}, vd);
    check("vm double", vd[0].lo, vd[0].hi);
    If vf[1];
    vm->boxes(render::BoxBatch<float>{{&fx, 1}, {&fy, 1}, {&fz, 1}}, vf);
    check("vm float", vf[0].lo, vf[0].hi);
  }
}

// A small box across atan2's cut (the negative x half-plane), which is a
// sector boundary for n = 5: the field there is the copies' gap, about 0.32
// (|(cos 36deg, sin 36deg) - (1, 0)|^2 - 0.25^2). One angle for the whole
// plane would give the whole sector, holding the bead: a false surface.
TEST(Shapes2d, ABoxAcrossPolarsCutStaysInTheGap) {
  const ir::Function* fn = scene("polar_cut");
  if (!fn) return;
  const std::vector<double> params = ir::default_params(*program().module);
  using Id = ia::Interval<double>;
  using If = ia::Interval<float>;
  const Id bx = Id::of(-1.01, -0.99), by = Id::of(-0.01, 0.01), bz = Id::of(-0.01, 0.01);
  const If fx = If::of(-1.01f, -0.99f), fy = If::of(-0.01f, 0.01f), fz = If::of(-0.01f, 0.01f);
  auto vm = eval::tape_field(*program().module, *fn, 0, params);
  Id vd[1];
  vm->boxes(render::BoxBatch<double>{{&bx, 1}, {&by, 1}, {&bz, 1}}, vd);
  If vf[1];
  vm->boxes(render::BoxBatch<float>{{&fx, 1}, {&fy, 1}, {&fz, 1}}, vf);
  const Id d = ir::BoxEvaluator<double>(*fn).eval(bx, by, bz, 0, params);
  const If f = ir::BoxEvaluator<float>(*fn).eval(fx, fy, fz, If::of(0, 0), params);
  const double los[] = {d.lo, f.lo, vd[0].lo, vf[0].lo}, his[] = {d.hi, f.hi, vd[0].hi, vf[0].hi};
  ir::PointEvaluator<double> ev(*fn);
  for (int k = 0; k < 4; ++k) {
    EXPECT_GT(los[k], 0.2) << "evaluator " << k;
    EXPECT_LT(his[k], 0.5) << "evaluator " << k;
    for (double y : {-0.01, -0.003, 0.0, 0.004, 0.01}) {
      const double v = ev.eval(-1, y, 0.005, 0, params).field;
      EXPECT_LE(los[k], v);
      EXPECT_GE(his[k], v);
    }
  }
}

}  // namespace
}  // namespace csg::test
