// Case 4: the hard cases, with defined results for every backend.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/conformance/analytic.hpp"

namespace csg::conformance {
namespace {

constexpr int kSize = 40;
using render::Vec3;

class Extremes : public ::testing::TestWithParam<const Backend*> {
 protected:
  void SetUp() override { require_available(*GetParam()); }
  const Backend& b() const { return *GetParam(); }
  // Rounding of t in the backend (depth channel is float for both).
  double fl(double t) const { return (b().single_precision ? 16 * b().unit_roundoff : 0x1p-24) * std::max(1.0, t); }
};

void expect_no_nan(const image::Image& img) {
  for (float v : img.rgba) ASSERT_FALSE(std::isnan(v));
  for (float v : img.depth) ASSERT_FALSE(std::isnan(v));
  for (float v : img.normal) ASSERT_FALSE(std::isnan(v));
}

// Every ray through `inner` hits (no holes), every ray missing `outer` misses,
// hits lie between the two boxes' entries.
void between_boxes(const Backend& b, const char* text, Vec3 ilo, Vec3 ihi, Vec3 olo, Vec3 ohi) {
  Scene s = compile_text(text);
  ASSERT_NE(s.fn, nullptr);
  const driver::SceneJob job = job_for(s, kSize);
  const Rendered r = b.render(job);
  expect_no_nan(r.img);
  EXPECT_EQ(r.capped, 0);
  const render::CameraFrame frame = render::camera_frame(job.camera);
  int inner = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const render::Ray ray = render::primary_ray(frame, kSize, kSize, i, j);
      const auto in = box_span(ray, ilo, ihi), out = box_span(ray, olo, ohi);
      const bool hit = r.img.hit(i, j);
      const double t = r.img.depth[r.img.index(i, j)];
      if (in) {
        ++inner;
        EXPECT_TRUE(hit) << b.name << " hole at " << i << "," << j;
      }
      if (!out) {
        EXPECT_FALSE(hit) << b.name << " " << i << "," << j;
      }
      if (!hit || !out) continue;
      EXPECT_GE(t, out->t0 - job.eps) << i << "," << j;
      if (in) {
        EXPECT_LE(t, in->t0 + job.eps) << i << "," << j;
      }
    }
  EXPECT_GT(inner, kSize * kSize / 10);
}

TEST_P(Extremes, PseudoCubeHasNoHoles) {
  // x^500 + y^500 + z^500 <= 1: inside [-1, 1]^3, holds [-3^(-1/500), 3^(-1/500)]^3.
  const double a = std::pow(3.0, -1.0 / 500);
  between_boxes(b(), "scene main bounds(vec3(-1.2), vec3(1.2)) = x^500 + y^500 + z^500 - 1;", {-a, -a, -a},
                {a, a, a}, {-1, -1, -1}, {1, 1, 1});
}

TEST_P(Extremes, SuperquadricHasNoHoles) {
  const double ax = std::pow(0.5, 1.0 / 200), ayz = std::pow(0.5, 1.0 / 16), byz = std::pow(2.0, 0.25);
  between_boxes(b(), "scene main bounds(vec3(-1.3), vec3(1.3)) = x^200 + (0.5 * y^4 + 0.5 * z^4)^4 - 1;",
                {-ax, -ayz, -ayz}, {ax, ayz, ayz}, {-1, -byz, -byz}, {1, byz, byz});
}

TEST_P(Extremes, SceneFarFromTheOrigin) {
  // A unit sphere at x = 1e4, the camera 3.4 away. float32: ulp(1e4) =
  // 2^-10; the eye rounds by half of it and each coordinate enclosure steps
  // 2 + 2 ulps outward, so positions are known to 8 ulp(1e4) ~ 7.8e-3.
  Scene s = compile_text(
      "import primitives; import transforms;\n"
      "scene main bounds(vec3(9998.5, -1.5, -1.5), vec3(10001.5, 1.5, 1.5)) = translate(sphere(r: 1), vec3(10000, 0, 0));");
  ASSERT_NE(s.fn, nullptr);
  driver::SceneJob job = job_for(s, kSize);
  job.camera = render::Camera{{10000.4, 1.1, 3.2}, {10000, 0, 0}, {0, 1, 0}, 45};
  const Rendered r = b().render(job);
  expect_no_nan(r.img);
  EXPECT_EQ(r.capped, 0);
  const double slop = b().single_precision ? 8 * 0x1p-10 : 1e-9;
  // Normals: the central-difference step (2^-12 * 3 = 7e-4) is below
  // ulp(1e4) in float, so the GPU normal at 1e4 is only roughly right.
  const AnalyticReport rep =
      check_quadric(b(), r, job, {{1, 1, 1}, {10000, 0, 0}, 1}, slop, b().single_precision ? 0.5 : 1 - 1e-6);
  std::printf("FAR %s hits %d exempt %d worst %.3f normal_errors %d\n", b().name, rep.hits, rep.exempt,
              rep.worst_depth_ratio, rep.normal_errors);
  EXPECT_GT(rep.hits, 300);
  EXPECT_EQ(rep.mask_errors, 0);
  EXPECT_EQ(rep.depth_errors, 0);
  EXPECT_EQ(rep.normal_errors, 0);
}

TEST_P(Extremes, ThinSlabIsHitByEveryCrossingRay) {
  // |z| < 5e-5 (1e-4 thick): a sound bisection cannot step over it at any
  // eps. In float t ~ 2.5 has ulp 2.4e-7, so eps 2^-20 (4 ulps) still
  // resolves it; below that the can't-split rule answers.
  Scene s = compile_text("scene main bounds(vec3(-1), vec3(1)) = abs(z) - 0.00005;");
  ASSERT_NE(s.fn, nullptr);
  for (double eps : {0x1p-8, 0x1p-20}) {
    driver::SceneJob job = job_for(s, kSize, eps);
    job.camera = render::Camera{{0.4, 0.3, 2.5}, {0, 0, 0}, {0, 1, 0}, 50};
    const Rendered r = b().render(job);
    expect_no_nan(r.img);
    const render::CameraFrame frame = render::camera_frame(job.camera);
    int crossing = 0;
    for (int j = 0; j < kSize; ++j)
      for (int i = 0; i < kSize; ++i) {
        const render::Ray ray = render::primary_ray(frame, kSize, kSize, i, j);
        const auto span = render::clip_to_box(ray, s.fn->bounds_lo, s.fn->bounds_hi, 0);
        const double t_top = (5e-5 - ray.origin.z) / ray.dir.z;
        const Vec3 at = ray.origin + t_top * ray.dir;
        // Crossings within 1e-3 of the bounds' side faces: the float slab test may clip differently.
        if (std::fabs(std::fabs(at.x) - 1) < 1e-3 || std::fabs(std::fabs(at.y) - 1) < 1e-3) continue;
        const bool crosses = span && t_top >= span->t0 && t_top <= span->t1;
        EXPECT_EQ(r.img.hit(i, j), crosses) << b().name << " " << i << "," << j << " eps " << eps;
        if (!crosses || !r.img.hit(i, j)) continue;
        ++crossing;
        const double t = r.img.depth[r.img.index(i, j)];
        EXPECT_GE(t, t_top - eps - fl(t)) << i << "," << j;
        EXPECT_LE(t, t_top + 1e-4 / std::fabs(ray.dir.z) + eps + fl(t)) << i << "," << j;
      }
    EXPECT_GT(crossing, kSize * kSize / 4);
    EXPECT_EQ(r.capped, 0);
  }
}

TEST_P(Extremes, CameraInsideSeesTheFarSide) {
  Scene s = compile_text("scene main bounds(vec3(-2), vec3(2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  driver::SceneJob job = job_for(s, 16);
  job.camera = render::Camera{{0.2, 0.1, 0}, {0.2, 0.1, 1}, {0, 1, 0}, 60};
  const Rendered r = b().render(job);
  const render::CameraFrame frame = render::camera_frame(job.camera);
  const Quadric sphere{{1, 1, 1}, {0, 0, 0}, 1};
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const render::Ray ray = render::primary_ray(frame, 16, 16, i, j);
      ASSERT_TRUE(r.img.hit(i, j)) << i << "," << j;
      const auto root = sphere.first_root(ray, 0, 10);
      ASSERT_TRUE(root.has_value());
      const std::size_t p = r.img.index(i, j);
      // The exit: within eps (1/2 + spread/slope ~ 1) of the root.
      EXPECT_NEAR(r.img.depth[p], *root, 2 * job.eps + fl(*root)) << i << "," << j;
      const Vec3 hit = ray.origin + double{r.img.depth[p]} * ray.dir;
      const Vec3 n{r.img.normal[3 * p], r.img.normal[3 * p + 1], r.img.normal[3 * p + 2]};
      EXPECT_LT(render::dot(n, ray.dir), 0);  // faces the ray
      EXPECT_LT(render::dot(n, hit), -0.99);  // inward
    }
}

TEST_P(Extremes, RaysParallelToTheAxes) {
  // An odd size puts the centre row and column on the axis: those rays have
  // exact zero components (the slab test's d == 0 branch).
  Scene s = compile_text("scene main bounds(vec3(-1), vec3(1)) = max(max(abs(x), abs(y)), abs(z)) - 0.5;");
  ASSERT_NE(s.fn, nullptr);
  constexpr int n = 15;
  const render::Camera cams[] = {{{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 30},
                                 {{3, 0, 0}, {0, 0, 0}, {0, 1, 0}, 30},
                                 {{0, -3, 0}, {0, 0, 0}, {0, 0, 1}, 30}};
  for (const render::Camera& cam : cams) {
    driver::SceneJob job = job_for(s, n);
    job.camera = cam;
    const Rendered r = b().render(job);
    expect_no_nan(r.img);
    const render::CameraFrame frame = render::camera_frame(cam);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const render::Ray ray = render::primary_ray(frame, n, n, i, j);
        const auto in = box_span(ray, {-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5});
        const auto near = box_span(ray, {-0.501, -0.501, -0.501}, {0.501, 0.501, 0.501});
        const std::size_t p = r.img.index(i, j);
        if (!near) {
          EXPECT_FALSE(r.img.hit(i, j)) << i << "," << j;
        }
        if (!in) continue;
        ASSERT_TRUE(r.img.hit(i, j)) << b().name << " " << i << "," << j;
        // max/abs enclosures are tight: the leaf holding the face is within eps.
        EXPECT_NEAR(r.img.depth[p], in->t0, job.eps + fl(in->t0)) << i << "," << j;
        if (i == n / 2 && j == n / 2) {  // on the axis: the face normal exactly
          const Vec3 nn{r.img.normal[3 * p], r.img.normal[3 * p + 1], r.img.normal[3 * p + 2]};
          EXPECT_LT(render::dot(nn, ray.dir), -0.9999);
          EXPECT_NEAR(r.img.depth[p], 2.5, job.eps + fl(2.5));
        }
      }
  }
}

TEST_P(Extremes, EpsilonSweepConvergesAndTerminates) {
  Scene s = compile_text("scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  const Quadric q{{1, 1, 1}, {0, 0, 0}, 1};
  std::vector<double> worst;
  for (int e = 4; e <= 24; e += 4) {
    const driver::SceneJob job = job_for(s, 24, std::ldexp(1.0, -e));
    const Rendered r = b().render(job);
    EXPECT_EQ(r.capped, 0) << "eps 2^-" << e << ": the can't-split rule ends every ray";
    const AnalyticReport rep = check_quadric(b(), r, job, q, b().single_precision ? 0x1p-20 : 0, 1 - 1e-3);
    EXPECT_EQ(rep.mask_errors + rep.depth_errors, 0) << "eps 2^-" << e;
    // The largest error over the image, in units of eps.
    double w = 0;
    const render::CameraFrame frame = render::camera_frame(job.camera);
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 24; ++i) {
        const render::Ray ray = render::primary_ray(frame, 24, 24, i, j);
        const auto root = q.first_root(ray, 0, 10);
        if (root && r.img.hit(i, j) && q.spread(ray, *root) < 4 * std::fabs(q.slope(ray, *root)))
          w = std::max(w, std::fabs(double{r.img.depth[r.img.index(i, j)]} - *root));
      }
    worst.push_back(w);
    std::printf("EPS %s 2^-%d worst %.3g capped %lld\n", b().name, e, w, static_cast<long long>(r.capped));
  }
  // Shrinks with eps until float resolution: 2^-4 vs 2^-12 by over 16x.
  EXPECT_GT(worst[0], 16 * worst[2]);
  EXPECT_LE(worst.back(), b().single_precision ? 1e-5 : 1e-6);
}

TEST_P(Extremes, StepCapGivesConservativeHits) {
  Scene s = compile_text("scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  driver::SceneJob job = job_for(s, 16);
  const render::CameraFrame frame = render::camera_frame(job.camera);
  const Rendered full = b().render(job);
  // One step: the whole span is evaluated once; where it may hold 0 the cap
  // answers the midpoint of its near half, (3 t0 + t1) / 4, and counts it.
  job.max_steps = 1;
  const Rendered one = b().render(job);
  int hits = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const std::size_t p = one.img.index(i, j);
      if (full.img.hit(i, j)) {
        EXPECT_TRUE(one.img.hit(i, j)) << "cap lost a hit at " << i << "," << j;
      }
      if (!one.img.hit(i, j)) continue;
      ++hits;
      const auto span = render::clip_to_box(render::primary_ray(frame, 16, 16, i, j), s.fn->bounds_lo, s.fn->bounds_hi, 0);
      ASSERT_TRUE(span.has_value());
      EXPECT_NEAR(one.img.depth[p], 0.75 * span->t0 + 0.25 * span->t1, fl(span->t1)) << i << "," << j;
    }
  EXPECT_EQ(one.capped, hits);
  job.max_steps = 4;
  const Rendered four = b().render(job);
  EXPECT_GT(four.capped, 0);
  for (std::size_t p = 0; p < full.img.material.size(); ++p)
    if (full.img.material[p] != image::kNoMaterial) {
      EXPECT_NE(four.img.material[p], image::kNoMaterial) << p;
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, Extremes, ::testing::ValuesIn(all_backends()), BackendName());

}  // namespace
}  // namespace csg::conformance
