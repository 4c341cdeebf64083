// The reference renderer against exact ray-quadric intersections.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/render/scene_fixture.hpp"

namespace csg::render::testing {
namespace {

constexpr int kSize = 40;

void expect_clean(const AnalyticReport& r, int min_hits) {
  EXPECT_EQ(r.mask_errors, 0);
  EXPECT_EQ(r.depth_errors, 0);
  EXPECT_EQ(r.normal_errors, 0);
  EXPECT_GE(r.hits, min_hits);
  EXPECT_LE(r.exempt, r.pixels / 100);  // the silhouette band is a sliver
  ::testing::Test::RecordProperty("worst_depth_ratio", std::to_string(r.worst_depth_ratio));
  std::printf("hits %d exempt %d worst depth error / tolerance %.3f\n", r.hits, r.exempt, r.worst_depth_ratio);
}

TEST(Analytic, Sphere) {
  Scene s = compile_scene("scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  Quadric sphere{{1, 1, 1}, {0, 0, 0}, 1};
  expect_clean(check_against_quadric(job_for(s, kSize), sphere), kSize * kSize / 10);
}

TEST(Analytic, Ellipsoid) {
  Scene s = compile_scene("scene main bounds(vec3(-1.2), vec3(1.2)) = (x / 1.1)^2 + (y / 0.7)^2 + (z / 0.9)^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  Quadric ell{{1 / (1.1 * 1.1), 1 / (0.7 * 0.7), 1 / (0.9 * 0.9)}, {0, 0, 0}, 1};
  expect_clean(check_against_quadric(job_for(s, kSize), ell), kSize * kSize / 10);
}

TEST(Analytic, CylinderClippedByBounds) {
  // With open bounds, rays entering through the bounds' z faces start
  // inside: they see the wall from inside (the first sign change), not a cap
  // (the default's cut face: tests/conformance, cut_face_test).
  Scene s = compile_scene("scene main bounds(vec3(-1.2, -1.2, -1), vec3(1.2, 1.2, 1)) = x^2 + y^2 - 0.64;");
  ASSERT_NE(s.fn, nullptr);
  Quadric cyl{{1, 1, 0}, {0, 0, 0}, 0.64};
  driver::SceneJob job = job_for(s, kSize);
  job.open_bounds = true;
  expect_clean(check_against_quadric(job, cyl), kSize * kSize / 10);
}

TEST(Analytic, SphereFarFromTheOrigin) {
  // Centre (6000, 0, -8000): 1e4 from the origin; the default camera aims at it.
  Scene s = compile_scene(
      "scene main bounds(vec3(5998.8, -1.2, -8001.2), vec3(6001.2, 1.2, -7998.8)) ="
      " (x - 6000)^2 + y^2 + (z + 8000)^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  Quadric sphere{{1, 1, 1}, {6000, 0, -8000}, 1};
  expect_clean(check_against_quadric(job_for(s, kSize), sphere), kSize * kSize / 10);
}

TEST(Analytic, SphereAcrossEpsilons) {
  // Coarse to fine: the depth error stays within the eps-proportional bound;
  // the finest still terminates.
  Scene s = compile_scene("scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  Quadric sphere{{1, 1, 1}, {0, 0, 0}, 1};
  for (int e = 4; e <= 24; e += 4) {
    SCOPED_TRACE("eps 2^-" + std::to_string(e));
    expect_clean(check_against_quadric(job_for(s, 16, std::ldexp(1.0, -e)), sphere), 16 * 16 / 10);
  }
}

TEST(Analytic, RaysParallelToAxes) {
  Scene s = compile_scene("scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  const CastOptions opt{0x1p-20, 20000, 0};
  const Vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& d : dirs) {
    // From 5 units back, offset sideways by (0.3, 0.2) in the other two axes.
    const Vec3 side{d.x == 0 ? 0.3 : 0, d.y == 0 ? (d.x == 0 ? 0.2 : 0.3) : 0, d.z == 0 ? 0.2 : 0};
    const Ray ray{side - 5.0 * d, d};
    std::optional<RayHit> hit = cast_in(s, ray, opt);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->t, 5 - std::sqrt(1 - 0.13), 0x1p-20 * 2);
    EXPECT_FALSE(hit->capped);
  }
  // Parallel to an axis outside the bounds' slab: a miss without dividing by 0.
  EXPECT_FALSE(cast_in(s, Ray{{-5, 1.3, 0}, {1, 0, 0}}, opt).has_value());
  // Along the bounds' face plane (closed box): nothing there, a miss.
  EXPECT_FALSE(cast_in(s, Ray{{-5, 1.2, 0}, {1, 0, -0.0}}, opt).has_value());
  // Through the centre along y: the near pole.
  std::optional<RayHit> pole = cast_in(s, Ray{{0, 5, 0}, {0, -1, 0}}, opt);
  ASSERT_TRUE(pole.has_value());
  EXPECT_NEAR(pole->t, 4, 0x1p-20);
}

}  // namespace
}  // namespace csg::render::testing
