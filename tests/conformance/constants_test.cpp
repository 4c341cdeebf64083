// Case 6: constants denote real numbers (issue 7). Folding that rounded a
// constant condition or radius away, and denormal constants and params that
// the shader's flush-to-zero arithmetic read as 0, must still draw the
// real surface on every backend.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/conformance/backend.hpp"
#include "tests/conformance/scenes.hpp"

namespace csg::conformance {
namespace {

constexpr int kSize = 32;
using render::Vec3;

class Constants : public ::testing::TestWithParam<const Backend*> {
 protected:
  void SetUp() override { require_available(*GetParam()); }
  const Backend& b() const { return *GetParam(); }
};

// The unit sphere: rays through radius 0.95 hit it, rays missing radius
// 1.05 miss, and hits lie between the two.
void expect_unit_sphere(const Backend& b, const char* text) {
  Scene s = compile_text(text);
  ASSERT_NE(s.fn, nullptr);
  const driver::SceneJob job = job_for(s, kSize);
  const Rendered r = b.render(job);
  const render::CameraFrame frame = render::camera_frame(job.camera);
  const Quadric inner{{1, 1, 1}, {0, 0, 0}, 0.95 * 0.95}, outer{{1, 1, 1}, {0, 0, 0}, 1.05 * 1.05};
  int hits = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const render::Ray ray = render::primary_ray(frame, kSize, kSize, i, j);
      const auto in = inner.first_root(ray, 0, 100), out = outer.first_root(ray, 0, 100);
      const bool hit = r.img.hit(i, j);
      if (in) {
        EXPECT_TRUE(hit) << b.name << " " << text << " hole at " << i << "," << j;
      }
      if (!out) {
        EXPECT_FALSE(hit) << b.name << " " << i << "," << j;
      }
      if (!hit || !in || !out) continue;
      ++hits;
      const double t = r.img.depth[r.img.index(i, j)];
      EXPECT_GE(t, *out - job.eps) << i << "," << j;
      EXPECT_LE(t, *in + job.eps) << i << "," << j;
    }
  EXPECT_GT(hits, kSize * kSize / 40);  // the sphere covers ~5% of the frame
}

TEST_P(Constants, UndecidedFoldedConditionDrawsTheSphere) {
  expect_unit_sphere(b(), "scene main = if 1 + 1e-20 > 1 then x^2 + y^2 + z^2 - 1 else 1;");
}

TEST_P(Constants, FloorBelowAnIntegerKeepsTheRadius) {
  expect_unit_sphere(b(), "scene main = x^2 + y^2 + z^2 - (1 - floor(1 - 1e-17));");
}

// z = exp(x) * c with c = 1e-38 below FLT_MIN, seen from above: every ray
// that meets the surface inside the box hits it, never below it.
void expect_height_field(const Backend& b, const char* text) {
  Scene s = compile_text(text);
  ASSERT_NE(s.fn, nullptr);
  driver::SceneJob job = job_for(s, kSize);
  job.camera = render::Camera{{87.75, 0, 9}, {87.75, 0, 1.5}, {0, 1, 0}, 20};
  const Rendered r = b.render(job);
  const render::CameraFrame frame = render::camera_frame(job.camera);
  const auto g = [](Vec3 p) { return p.z - std::exp(p.x) * 1e-38; };
  int crossing = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const render::Ray ray = render::primary_ray(frame, kSize, kSize, i, j);
      const auto span = render::clip_to_box(ray, s.fn->bounds_lo, s.fn->bounds_hi, 0);
      if (!span) continue;
      const auto at = [&](double t) { return g(ray.origin + t * ray.dir); };
      if (at(span->t0) <= 0 || at(span->t1) > 0) continue;  // starts inside, or never crosses
      double lo = span->t0, hi = span->t1;
      for (int k = 0; k < 80; ++k) (at(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
      ++crossing;
      ASSERT_TRUE(r.img.hit(i, j)) << b.name << " " << text << " miss at " << i << "," << j;
      const double t = r.img.depth[r.img.index(i, j)];
      EXPECT_LE(t, hi + job.eps + 1e-5 * hi) << b.name << " below the surface at " << i << "," << j;
      EXPECT_GE(t, span->t0 - job.eps) << i << "," << j;
    }
  EXPECT_GT(crossing, kSize * kSize / 4);
}

TEST_P(Constants, DenormalConstantHeightFieldHitsItsSurface) {
  expect_height_field(b(), "scene main bounds(vec3(87, -1, 0), vec3(88.5, 1, 3)) = z - exp(x) * 1e-38;");
}

TEST_P(Constants, DenormalParamHeightFieldHitsItsSurface) {
  expect_height_field(b(),
                      "param c = 1e-38 in [0, 1];\n"
                      "scene main bounds(vec3(87, -1, 0), vec3(88.5, 1, 3)) = z - exp(x) * c;");
}

INSTANTIATE_TEST_SUITE_P(Backends, Constants, ::testing::ValuesIn(all_backends()), BackendName());

}  // namespace
}  // namespace csg::conformance
