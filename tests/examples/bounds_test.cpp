// The bounds the compiler proves (compiler/ir/bounds.hpp, docs/bounds.md):
// for every Table 1 primitive and paper scene, every sampled point with
// f <= 0 (uniform over the region, and points bisected onto the surface)
// lies in the proven box, and the box is within the stated tolerance of the
// true extent: the analytic one for the primitives, the sampled one for the
// paper scenes. Scenes proven over the default region agree with the same
// scene proven over its declared bounds. The driver's warnings for an
// infinite cylinder and an empty shape, and make_job casting a scene that
// declares no bounds in its proven box.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <algorithm>
#include <functional>
#include <numbers>
#include <random>
#include <sstream>

#include "compiler/driver/render_setup.hpp"
#include "compiler/driver/scene_bounds.hpp"
#include "compiler/ir/interpreter.hpp"
#include "tests/support/compile_example.hpp"

namespace csg::test {
namespace {

using I = ia::Interval<double>;

ir::Box3 declared(const ir::Function& fn) {
  ir::Box3 r{};
  for (int k = 0; k < 3; ++k) {
    r.lo[k] = fn.bounds_lo[k];
    r.hi[k] = fn.bounds_hi[k];
  }
  return r;
}

double tolerance(const ir::Box3& region, int axis) {
  return ir::BoundsOptions{}.rel_tol * (region.hi[axis] - region.lo[axis]);
}

// Points of the region with f <= 0: uniform samples, then points bisected
// from those toward uniform outside points, so the surface is covered too.
std::vector<std::array<double, 3>> inside_points(const ir::Module& m, const ir::Function& fn, const ir::Box3& r,
                                                 std::uint64_t seed) {
  ir::PointEvaluator<long double> ev(fn);
  const std::vector<double> params = ir::default_params(m);
  auto f = [&](const std::array<double, 3>& p) { return ev.eval(p[0], p[1], p[2], 0, params).field; };
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::array<double, 3>> in, out;
  for (int i = 0; i < 6000; ++i) {
    std::array<double, 3> p;
    for (std::size_t k = 0; k < 3; ++k) p[k] = r.lo[k] + unit(rng) * (r.hi[k] - r.lo[k]);
    const long double v = f(p);
    if (v <= 0) in.push_back(p);
    else if (v > 0) out.push_back(p);  // NaN: undefined, neither
  }
  if (in.empty() || out.empty()) return in;
  const std::size_t uniform = in.size();
  for (int i = 0; i < 1000; ++i) {
    std::array<double, 3> a = in[rng() % uniform], b = out[rng() % out.size()];
    for (int step = 0; step < 40; ++step) {
      std::array<double, 3> mid;
      for (std::size_t k = 0; k < 3; ++k) mid[k] = 0.5 * (a[k] + b[k]);
      const long double v = f(mid);
      (v <= 0 ? a : b) = mid;
    }
    in.push_back(a);
  }
  return in;
}

// Every sample lies in the box; returns the samples' own hull (a lower bound
// on the true extent).
ir::Box3 check_contains(const ir::Box3& box, const std::vector<std::array<double, 3>>& points,
                        const std::string& what) {
  ir::Box3 hull{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  int misses = 0;
  for (const auto& p : points)
    for (std::size_t k = 0; k < 3; ++k) {
      hull.lo[k] = std::min(hull.lo[k], p[k]);
      hull.hi[k] = std::max(hull.hi[k], p[k]);
      if ((p[k] < box.lo[k] || p[k] > box.hi[k]) && misses++ < 3)
        ADD_FAILURE() << what << ": point (" << p[0] << ", " << p[1] << ", " << p[2] << ") with f <= 0 is outside the box on axis " << k
                      << ": [" << box.lo[k] << ", " << box.hi[k] << "]";
    }
  return hull;
}

// Table 1 with each primitive's true extent (clipped by its declared box
// where the shape goes on): closed forms, or a 1-D root or maximum.
struct Extent {
  const char* name;
  std::function<ir::Box3()> box;  // empty: no closed form, checked against samples
};
void PrintTo(const Extent& e, std::ostream* os) { *os << e.name; }

ir::Box3 cube(double a, double b, double c) { return ir::Box3{{-a, -b, -c}, {a, b, c}}; }

double bisect(const std::function<double(double)>& g, double lo, double hi) {  // g(lo), g(hi) of opposite signs
  const bool rising = g(hi) > g(lo);
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    ((g(m) > 0) == rising ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}

ir::Box3 bretzel_extent() {
  auto g = [](double x) {
    const double s = x * x;
    return s * (1.21 - s) * (1.21 - s) * std::pow(3.8 - s, 3);
  };
  // |x|: past sqrt(3.8) g < 0 and y = 0 is best: 0.1 g^2 <= 2. |y|: 10 y^2 <= max g + sqrt(20).
  const double x = bisect([&](double v) { return g(v) + std::sqrt(20.0); }, std::sqrt(3.8), 3);
  double gmax = 0;
  for (int i = 0; i <= 200000; ++i) gmax = std::max(gmax, g(std::sqrt(3.8) * i / 200000));
  return cube(x, std::sqrt((gmax + std::sqrt(20.0)) / 10), std::sqrt(1.0 / 30));
}

const Extent kPrimitives[] = {
    {"sphere", [] { return cube(1, 1, 1); }},
    {"pseudo_cube", [] { return cube(1, 1, 1); }},
    {"cylinder", [] { return cube(1, 1, 2); }},  // z: the declared faces
    {"torus", [] { const double r = 1 + std::sqrt(0.125); return cube(r, r, std::sqrt(0.125)); }},
    {"bretzel4", bretzel_extent},
    {"tangle", [] { const double u = std::sqrt((5 + std::sqrt(27.8)) / 2); return cube(u, u, u); }},
    {"decocube", nullptr},
    {"superquadric", [] { const double q = std::pow(2.0, 0.25); return cube(1, q, q); }},
    {"ellipsoid", [] { return cube(2, 2, 1); }},
    {"heart", nullptr},
    {"citrus", [] { const double r = std::sqrt(0.5); return ir::Box3{{-r, 0, -r}, {r, 2, r}}; }},
    {"trigonometric",  // sin(z)^3 <= 0.125 - (1 - r)^2: z in [-7 pi / 6, pi / 6]; r <= 1 + sqrt(1.125) at sin z = -1
     [] {
       const double r = 1 + std::sqrt(1.125);
       return ir::Box3{{-r, -r, -7 * std::numbers::pi / 6}, {r, r, std::numbers::pi / 6}};
     }},
};

class PrimitiveBounds : public ::testing::TestWithParam<Extent> {};

// Never inside the true extent; outside it by at most twice the stated
// tolerance, or 5% of the region where a slab stayed undecided.
TEST_P(PrimitiveBounds, SoundAndWithinTheToleranceOfTheExtent) {
  const Extent& e = GetParam();
  auto c = compile_or_fail(std::string("examples/paper/primitives/") + e.name + ".csg");
  if (!c->ok()) return;
  const ir::Function& fn = *driver::select_scene(*c, "");
  const ir::Box3 region = declared(fn);
  const ir::ProvenBounds p = ir::prove_bounds(*c->module, fn, I::point(0), {}, region);
  ASSERT_FALSE(p.empty);
  const ir::Box3 sampled = check_contains(p.box, inside_points(*c->module, fn, region, 7), e.name);
  const ir::Box3 truth = e.box ? e.box() : sampled;
  for (int k = 0; k < 3; ++k) {
    // Analytic: a real extent the box must hold; sampled: a lower bound, so add the samples' gap.
    // Where a slab stayed undecided (docs/bounds.md) the face may stay out by up to 5% of the region.
    const double width = region.hi[k] - region.lo[k];
    const double slack = 2 * tolerance(region, k) + (p.budget_exhausted ? 0.05 * width : 0) + (e.box ? 0 : 0.02 * width);
    EXPECT_LE(p.box.lo[k], truth.lo[k] + (e.box ? 1e-12 : 0)) << e.name << " axis " << k;
    EXPECT_GE(p.box.hi[k], truth.hi[k] - (e.box ? 1e-12 : 0)) << e.name << " axis " << k;
    EXPECT_GE(p.box.lo[k], truth.lo[k] - slack) << e.name << " axis " << k;
    EXPECT_LE(p.box.hi[k], truth.hi[k] + slack) << e.name << " axis " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Table1, PrimitiveBounds, ::testing::ValuesIn(kPrimitives),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

std::vector<std::string> paper_scenes() {
  std::vector<std::string> out;
  for (const std::string& f : paper_files())
    if (f.rfind("examples/paper/fig", 0) == 0) out.push_back(f);
  return out;
}

class PaperBounds : public ::testing::TestWithParam<std::string> {};

// Also proven over the default region (costly on the polynomial scenes): a handful.
const std::string kWideChecked[] = {"fig2_cube_sphere_union", "fig2_cylinders_union", "fig5_sesc",
                                    "fig6c_bretzel_torus_shadows", "fig7_trig_sphere"};

// Over the declared bounds: sound and near the sampled extent. Over the
// default region (as for a scene without bounds; a handful of scenes): it
// holds the declared box, and is the same box where the shape ends inside
// the declared bounds.
TEST_P(PaperBounds, SoundTightAndTheSameFromTheDefaultRegion) {
  auto c = compile_or_fail(GetParam());
  if (!c->ok()) return;
  for (const ir::Function& fn : c->module->scenes) {
    const std::string what = GetParam() + " " + fn.name;
    const ir::Box3 region = declared(fn);
    const ir::ProvenBounds p = ir::prove_bounds(*c->module, fn, I::point(0), {}, region);
    ASSERT_FALSE(p.empty) << what;
    const auto points = inside_points(*c->module, fn, region, 11);
    const ir::Box3 sampled = check_contains(p.box, points, what);
    for (int k = 0; k < 3; ++k) {
      const double width = region.hi[k] - region.lo[k];
      // Samples miss thin tips (the citrus's cusp): 10% of the region; a level-set scene (f >= 0, 0 on
      // the surface) has no samples with f <= 0 to compare.
      if (points.empty()) break;
      EXPECT_GE(p.box.lo[k], sampled.lo[k] - 2 * tolerance(region, k) - 0.1 * width) << what << " axis " << k;
      EXPECT_LE(p.box.hi[k], sampled.hi[k] + 2 * tolerance(region, k) + 0.1 * width) << what << " axis " << k;
    }
    if (std::ranges::find(kWideChecked, std::filesystem::path(GetParam()).stem().string()) == std::end(kWideChecked))
      continue;
    const ir::ProvenBounds wide = ir::prove_bounds(*c->module, fn, I::point(0), {}, ir::default_bounds_region());
    ASSERT_FALSE(wide.empty) << what;
    for (int k = 0; k < 3; ++k) {
      const double width = region.hi[k] - region.lo[k];
      const double both = 2 * (tolerance(region, k) + tolerance(ir::default_bounds_region(), k)) +
                          (p.budget_exhausted || wide.budget_exhausted ? 0.05 * width : 0);
      // The wide box holds what the declared one does; where the shape ends inside the declared
      // bounds (not a periodic or infinite one), they are the same box.
      EXPECT_LE(wide.box.lo[k], p.box.lo[k] + both) << what << " axis " << k;
      EXPECT_GE(wide.box.hi[k], p.box.hi[k] - both) << what << " axis " << k;
      if (wide.box.lo[k] >= region.lo[k] && wide.box.hi[k] <= region.hi[k]) {
        EXPECT_NEAR(wide.box.lo[k], p.box.lo[k], both) << what << " axis " << k;
        EXPECT_NEAR(wide.box.hi[k], p.box.hi[k], both) << what << " axis " << k;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperBounds, ::testing::ValuesIn(paper_scenes()), [](const auto& param_info) {
  return std::filesystem::path(param_info.param).stem().string();
});

std::unique_ptr<driver::Compilation> compile_source(const std::string& text) {
  auto c = driver::compile_text("scene.csg", text, {});
  std::ostringstream os;
  c->diags.print(os);
  EXPECT_TRUE(c->ok()) << os.str();
  return c;
}

TEST(DriverBounds, InfiniteCylinderIsClippedWithAWarningNamingTheFaces) {
  auto c = compile_source("scene tube = x^2 + z^2 - 1;\n");
  const ir::Function& fn = c->module->scenes[0];
  const ir::ProvenBounds p = driver::prove_scene_bounds(*c, fn, 0, {});
  EXPECT_EQ(p.faces_reached, unsigned{ir::kMinusY | ir::kPlusY});
  EXPECT_EQ(p.box.lo[1], -1e3);
  EXPECT_EQ(p.box.hi[1], 1e3);
  EXPECT_NEAR(p.box.hi[0], 1, 2 * tolerance(ir::default_bounds_region(), 0));
  ASSERT_EQ(c->diags.warnings().size(), 1u);
  const fe::Diagnostic& w = c->diags.warnings()[0];
  EXPECT_EQ(w.kind, fe::DiagKind::BoundsClipped);
  EXPECT_NE(w.message.find("'tube'"), std::string::npos) << w.message;
  EXPECT_NE(w.message.find("faces -y, +y"), std::string::npos) << w.message;
  EXPECT_EQ(w.span.begin, 6u);  // at the scene's name
  EXPECT_FALSE(c->diags.has_errors());
}

TEST(DriverBounds, EmptyShapeIsReportedWithAnEmptyBox) {
  auto c = compile_source("import primitives;\nscene none = sphere() & sphere(center: vec3(5, 0, 0));\n");
  const ir::ProvenBounds p = driver::prove_scene_bounds(*c, c->module->scenes[0], 0, {});
  EXPECT_TRUE(p.empty);
  for (int k = 0; k < 3; ++k) EXPECT_GT(p.box.lo[k], p.box.hi[k]);
  ASSERT_EQ(c->diags.warnings().size(), 1u);
  EXPECT_EQ(c->diags.warnings()[0].kind, fe::DiagKind::EmptyShape);
}

TEST(DriverBounds, TimeAndParamsAreTheJobs) {
  auto c = compile_source("import primitives;\nparam r = 1 in [0.5, 4];\n"
                          "scene main = sphere(r: r, center: vec3(t, 0, 0));\n");
  const std::vector<double> params = {3};
  const ir::ProvenBounds p = driver::prove_scene_bounds(*c, c->module->scenes[0], 2, params);
  const double tol = 2 * tolerance(ir::default_bounds_region(), 0);
  EXPECT_NEAR(p.box.lo[0], -1, tol);
  EXPECT_NEAR(p.box.hi[0], 5, tol);
  EXPECT_NEAR(p.box.hi[2], 3, tol);
}

// make_job (csgc render, bench, mesh) casts a scene without bounds in its
// proven box: a radius-3 sphere the old [-2, 2]^3 default clipped.
TEST(DriverBounds, MakeJobUsesTheProvenBoxWhereNoneIsDeclared) {
  auto c = compile_source("import primitives;\nscene ball = sphere(r: 3);\n"
                          "scene boxed bounds(vec3(-4), vec3(4)) = sphere(r: 3);\n");
  std::ostringstream err;
  driver::RenderRequest r;
  r.scene = "ball";
  auto job = driver::make_job(*c, r, err);
  ASSERT_TRUE(job) << err.str();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(job->scene->bounds_lo[k], -3, 2 * tolerance(ir::default_bounds_region(), k));
    EXPECT_NEAR(job->scene->bounds_hi[k], 3, 2 * tolerance(ir::default_bounds_region(), k));
  }
  EXPECT_EQ(err.str(), "");
  r.scene = "boxed";
  job = driver::make_job(*c, r, err);
  ASSERT_TRUE(job);
  EXPECT_EQ(job->scene->bounds_lo[0], -4);  // declared bounds are kept as given
}

}  // namespace
}  // namespace csg::test
