// The hard cases with defined results: high powers, far scenes, thin
// features, a camera inside, tiny eps and the step cap.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/render/scene_fixture.hpp"

namespace csg::render::testing {
namespace {

constexpr int kSize = 40;

// The ray's range inside the box [lo, hi], or nullopt.
std::optional<Span> box_span(const Ray& r, Vec3 lo, Vec3 hi) {
  const double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
  return clip_to_box(r, l, h, 0);
}

void expect_no_nan(const image::Image& img) {
  for (float v : img.rgba) ASSERT_FALSE(std::isnan(v));
  for (float v : img.depth) ASSERT_FALSE(std::isnan(v));
  for (float v : img.normal) ASSERT_FALSE(std::isnan(v));
}

// A solid between two boxes: every ray through `inner` hits (no holes),
// every ray missing `outer` misses, and hits lie between the two entries.
void expect_between_boxes(const Scene& s, Vec3 inner_lo, Vec3 inner_hi, Vec3 outer_lo, Vec3 outer_hi) {
  SceneJob job = job_for(s, kSize);
  RenderStats stats;
  image::Image img = render_reference(job, &stats);
  expect_no_nan(img);
  EXPECT_EQ(stats.capped_rays, 0);
  const CameraFrame frame = camera_frame(job.camera);
  int inner_hits = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const Ray ray = primary_ray(frame, kSize, kSize, i, j);
      std::optional<Span> in = box_span(ray, inner_lo, inner_hi), out = box_span(ray, outer_lo, outer_hi);
      const float t = img.depth[img.index(i, j)];
      if (in) {
        ++inner_hits;
        ASSERT_TRUE(img.hit(i, j)) << "hole at " << i << "," << j;
      }
      if (!out) {
        EXPECT_FALSE(img.hit(i, j)) << i << "," << j;
        continue;
      }
      if (!img.hit(i, j)) continue;
      EXPECT_GE(t, out->t0 - job.eps) << i << "," << j;
      if (in) {
        EXPECT_LE(t, in->t0 + job.eps) << i << "," << j;
      }
    }
  EXPECT_GT(inner_hits, kSize * kSize / 10);
}

TEST(Extremes, PseudoCubeHasNoHoles) {
  // x^500 + y^500 + z^500 <= 1 lies in [-1, 1]^3 and holds [-3^(-1/500), 3^(-1/500)]^3.
  Scene s = compile_scene("scene main bounds(vec3(-1.2), vec3(1.2)) = x^500 + y^500 + z^500 - 1;");
  ASSERT_NE(s.fn, nullptr);
  const double a = std::pow(3.0, -1.0 / 500);
  expect_between_boxes(s, {-a, -a, -a}, {a, a, a}, {-1, -1, -1}, {1, 1, 1});
}

TEST(Extremes, SuperquadricHasNoHoles) {
  // x^200 + (0.5 y^4 + 0.5 z^4)^4 <= 1: inside |x| <= 1, |y|, |z| <= 2^(1/4);
  // holds |x| <= 0.5^(1/200), |y|, |z| <= 0.5^(1/16).
  Scene s = compile_scene("scene main bounds(vec3(-1.3), vec3(1.3)) = x^200 + (0.5 * y^4 + 0.5 * z^4)^4 - 1;");
  ASSERT_NE(s.fn, nullptr);
  const double ax = std::pow(0.5, 1.0 / 200), ayz = std::pow(0.5, 1.0 / 16), byz = std::pow(2.0, 0.25);
  expect_between_boxes(s, {-ax, -ayz, -ayz}, {ax, ayz, ayz}, {-1, -byz, -byz}, {1, byz, byz});
}

TEST(Extremes, ThinSlabIsHitByEveryCrossingRay) {
  // |z| < 5e-5: 1e-4 thick. Interval bisection cannot step over it, at any eps.
  Scene s = compile_scene("scene main bounds(vec3(-1), vec3(1)) = abs(z) - 0.00005;");
  ASSERT_NE(s.fn, nullptr);
  for (double eps : {0x1p-8, 0x1p-20}) {
    SceneJob job = job_for(s, kSize, eps);
    job.camera = Camera{{0.4, 0.3, 2.5}, {0, 0, 0}, {0, 1, 0}, 50};
    image::Image img = render_reference(job);
    const CameraFrame frame = camera_frame(job.camera);
    int crossing = 0;
    for (int j = 0; j < kSize; ++j)
      for (int i = 0; i < kSize; ++i) {
        const Ray ray = primary_ray(frame, kSize, kSize, i, j);
        std::optional<Span> span = clip_to_box(ray, s.fn->bounds_lo, s.fn->bounds_hi, 0);
        const double t_top = (5e-5 - ray.origin.z) / ray.dir.z;  // entering the top face
        const bool crosses = span && t_top >= span->t0 && t_top <= span->t1;
        EXPECT_EQ(img.hit(i, j), crosses) << i << "," << j << " eps " << eps;
        if (!crosses || !img.hit(i, j)) continue;
        ++crossing;
        EXPECT_GE(img.depth[img.index(i, j)], t_top - eps);
        EXPECT_LE(img.depth[img.index(i, j)], t_top + 1e-4 / std::fabs(ray.dir.z) + eps);
      }
    EXPECT_GT(crossing, kSize * kSize / 4);
  }
}

TEST(Extremes, CameraInsideSeesTheFarSide) {
  // The ray starts inside (f < 0): segments wholly inside are dropped, so the
  // first hit is where it leaves the sphere; the normal faces the ray (inward).
  Scene s = compile_scene("scene main bounds(vec3(-2), vec3(2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  SceneJob job = job_for(s, 16);
  job.camera = Camera{{0.2, 0.1, 0}, {0.2, 0.1, 1}, {0, 1, 0}, 60};
  image::Image img = render_reference(job);
  const CameraFrame frame = camera_frame(job.camera);
  Quadric sphere{{1, 1, 1}, {0, 0, 0}, 1};
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const Ray ray = primary_ray(frame, 16, 16, i, j);
      ASSERT_TRUE(img.hit(i, j));
      std::optional<double> root = sphere.first_root(ray, 0, 10);
      ASSERT_TRUE(root.has_value());
      const std::size_t p = img.index(i, j);
      EXPECT_NEAR(img.depth[p], *root, 2 * job.eps);
      const Vec3 hit = ray.origin + double{img.depth[p]} * ray.dir;
      const Vec3 n{img.normal[3 * p], img.normal[3 * p + 1], img.normal[3 * p + 2]};
      EXPECT_LT(dot(n, ray.dir), 0);
      EXPECT_LT(dot(n, hit), -0.99);  // inward
    }
}

TEST(Extremes, GrazingRaysNearTheSilhouette) {
  // A ray passing the unit sphere at distance 1 + delta: it must hit when
  // delta < 0 (soundness) and miss once delta is beyond the eps band.
  Scene s = compile_scene("scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  const double eps = 0x1p-6;
  const CastOptions opt{eps, 20000, 0};
  for (double delta : {-1e-9, -1e-6, -1e-3})
    EXPECT_TRUE(cast_in(s, Ray{{-3, 1 + delta, 0}, {1, 0, 0}}, opt).has_value()) << delta;
  for (double delta : {4 * eps, 16 * eps})
    EXPECT_FALSE(cast_in(s, Ray{{-3, 1 + delta, 0}, {1, 0, 0}}, opt).has_value()) << delta;
}

TEST(Extremes, FinestEpsilonTerminatesByTheCannotSplitRule) {
  // eps = 0: only "the midpoint equals an end" stops the bisection, at
  // adjacent doubles, well inside the cap.
  Scene s = compile_scene("scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  const auto field = field_of(s);
  RayCaster caster(*field, s.fn->bounds_lo, s.fn->bounds_hi);
  for (double eps : {0.0, 0x1p-24, 1e-300}) {
    CastResult r = caster.cast(Ray{{-3, 0.3, 0.2}, {1, 0, 0}}, {eps, 20000, 0});
    ASSERT_TRUE(r.hit.has_value());
    EXPECT_FALSE(r.hit->capped);
    EXPECT_LT(r.evals, 2000);
    const double exact = 3 - std::sqrt(1 - 0.13);
    EXPECT_NEAR(r.hit->t, exact, std::max(eps, 1e-15) * 4) << eps;
  }
}

TEST(Extremes, StepCapGivesConservativeHits) {
  Scene s = compile_scene("scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  SceneJob job = job_for(s, 16);
  const CameraFrame frame = camera_frame(job.camera);
  // max_steps 0: every ray that enters the bounds answers the cap, at the
  // midpoint of its whole span.
  job.max_steps = 0;
  RenderStats stats;
  image::Image img = render_reference(job, &stats);
  int entering = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const Ray ray = primary_ray(frame, 16, 16, i, j);
      std::optional<Span> span = clip_to_box(ray, s.fn->bounds_lo, s.fn->bounds_hi, 0);
      ASSERT_EQ(img.hit(i, j), span.has_value());
      if (!span) continue;
      ++entering;
      EXPECT_EQ(img.depth[img.index(i, j)], static_cast<float>(0.5 * (span->t0 + span->t1)));
    }
  EXPECT_EQ(stats.capped_primary, entering);
  EXPECT_EQ(stats.capped_rays, entering);
  EXPECT_EQ(stats.interval_evals, 0);
  // A few steps: no ray that crosses the sphere is lost, and the cap is counted.
  job.max_steps = 4;
  image::Image few = render_reference(job, &stats);
  image::Image full = render_reference(job_for(s, 16));
  EXPECT_GT(stats.capped_primary, 0);
  EXPECT_LE(stats.interval_evals, 4 * stats.rays);
  for (std::size_t p = 0; p < full.material.size(); ++p)
    if (full.material[p] != image::kNoMaterial) {
      EXPECT_NE(few.material[p], image::kNoMaterial);
    }
}

}  // namespace
}  // namespace csg::render::testing
