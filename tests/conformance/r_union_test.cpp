// Case 6: an R-function union (Rvachev's R0: a + b - sqrt(a^2 + b^2)) of a
// torus and a piriform keeps its silhouette on glsl at every epsilon: the
// masks agree within case 2's rules. The sum's cancellation makes its
// enclosures wide, so an unsound bound in the shader shows here as a band
// of missing pixels along the piriform's outline, wider as eps shrinks.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/conformance/probe.hpp"
#include "tests/conformance/scenes.hpp"

namespace csg::conformance {
namespace {

constexpr const char* kScene = R"(
import primitives;
import operators;
import transforms;
fn piriform() -> shape = shape { (y / 5)^4 + (y / 5)^3 + (z / 7)^2 + (x / 7)^2 };
scene main bounds(vec3(-3, -5.5, -3), vec3(3, 4.6, 3)) =
  r_union(translate(torus_z(2, 0.5), vec3(0, 2, 0)), piriform());
)";

constexpr int kSize = 128;

class RUnion : public ::testing::TestWithParam<int> {};

TEST_P(RUnion, GlslMaskMatchesTheReference) {
  require_available(glsl_backend());
  Scene s = compile_text(kScene);
  ASSERT_NE(s.fn, nullptr);
  const double eps = std::ldexp(1.0, GetParam());
  driver::SceneJob job = job_for(s, kSize, eps);
  // The sum's cancellation keeps float enclosures wide: a few grazing rays
  // need more than the default 20000 steps on glsl (under 60000, which stays
  // below llvmpipe's 65535 loop iterations per fragment group).
  job.max_steps = 60000;
  const Rendered& g = cached_render(glsl_backend(), "r_union|" + std::to_string(GetParam()), job);
  const Rendered& r = cached_render(oracle_backend(), "r_union|" + std::to_string(GetParam()), job);
  EXPECT_EQ(g.capped, 0);
  FieldProbe by_glsl(job, glsl_backend()), by_ref(job, oracle_backend());
  const render::CameraFrame frame = render::camera_frame(job.camera);
  const double w = 16 * eps;  // case 2's band
  int mismatch = 0, illegit = 0, glsl_misses = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const bool hg = g.img.hit(i, j), hr = r.img.hit(i, j);
      if (hg == hr) continue;
      ++mismatch;
      glsl_misses += hr;
      const render::Ray ray = render::primary_ray(frame, kSize, kSize, i, j);
      const double th = (hg ? g.img : r.img).depth[g.img.index(i, j)];
      bool legit = (hg ? by_glsl : by_ref).may_hold_zero(ray, th - w, th + w);
      if (hr && by_ref.solid_inside(ray, th - w, th + 0.05, 1e-4)) legit = false;
      if (!legit && illegit++ < 5)
        ADD_FAILURE() << "pixel " << i << "," << j << ": only " << (hg ? "glsl" : oracle_backend().name) << " hits, at t = " << th
                      << ", ray " << ray.origin.x << "," << ray.origin.y << "," << ray.origin.z << " + t "
                      << ray.dir.x << "," << ray.dir.y << "," << ray.dir.z;
    }
  std::printf("R_UNION eps 2^%d mismatch %d (glsl misses %d, illegit %d)\n", GetParam(), mismatch, glsl_misses,
              illegit);
  EXPECT_EQ(illegit, 0);
  EXPECT_LE(mismatch, kSize * kSize / 100) << "case 2's cap: 1% of the pixels";
}

INSTANTIATE_TEST_SUITE_P(Eps, RUnion, ::testing::Values(-12, -16, -20),
                         [](const ::testing::TestParamInfo<int>& p) { return "m" + std::to_string(-p.param); });

}  // namespace
}  // namespace csg::conformance
