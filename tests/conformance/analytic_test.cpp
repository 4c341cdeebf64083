// Case 3: sphere, ellipsoid and cylinder against exact ray intersections,
// for every backend, at a coarse and at the default eps.
#include <gtest/gtest.h>

#include "tests/conformance/analytic.hpp"

namespace csg::conformance {
namespace {

constexpr int kSize = 64;

struct Case {
  const char* name;
  const char* text;
  Quadric q;
};

const Case kCases[] = {
    {"sphere", "scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;", {{1, 1, 1}, {0, 0, 0}, 1}},
    {"ellipsoid", "scene main bounds(vec3(-2.2, -2.2, -1.2), vec3(2.2, 2.2, 1.2)) = 0.25 * x^2 + 0.25 * y^2 + z^2 - 1;",
     {{0.25, 0.25, 1}, {0, 0, 0}, 1}},
    // Clipped by the bounds at z = +-2: rays entering through a cap meet the cut disc
    // (check_quadric's cut face; with open bounds they would see the inner wall).
    {"cylinder", "scene main bounds(vec3(-1.2, -1.2, -2), vec3(1.2, 1.2, 2)) = x^2 + y^2 - 1;", {{1, 1, 0}, {0, 0, 0}, 1}},
};

class Analytic : public ::testing::TestWithParam<const Backend*> {};

TEST_P(Analytic, QuadricsMatchExactIntersections) {
  const Backend& b = *GetParam();
  require_available(b);
  for (const Case& c : kCases)
    for (double eps : {0x1p-10, 0x1p-16}) {
      SCOPED_TRACE(std::string(c.name) + " eps " + std::to_string(eps));
      Scene s = compile_text(c.text);
      ASSERT_NE(s.fn, nullptr);
      const driver::SceneJob job = job_for(s, kSize, eps);
      const Rendered r = b.render(job);
      // Normals are stored as float (cos 1 - 1e-6). Float normals: central differences of f in float over h = 2^-12 extent
      // lose ~2^-24 |f| / h relative: under 0.3 degree (cos 1 - 1e-5).
      const AnalyticReport rep = check_quadric(b, r, job, c.q, b.single_precision ? 0x1p-20 : 0,
                                               b.single_precision ? 1 - 1e-5 : 1 - 1e-6);
      EXPECT_GT(rep.hits, kSize * kSize / 8);
      EXPECT_LE(rep.exempt, kSize);  // silhouette pixels only: a thin ring
      EXPECT_EQ(rep.mask_errors, 0);
      EXPECT_EQ(rep.depth_errors, 0);
      EXPECT_EQ(rep.normal_errors, 0);
      EXPECT_EQ(r.capped, 0);
      std::printf("ANALYTIC %s %s eps %g hits %d exempt %d worst_depth/tol %.3f\n", b.name, c.name, eps, rep.hits,
                  rep.exempt, rep.worst_depth_ratio);
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, Analytic, ::testing::ValuesIn(all_backends()), BackendName());
INSTANTIATE_TEST_SUITE_P(CpuModes, Analytic, ::testing::ValuesIn(cpu_modes()), BackendName());
INSTANTIATE_TEST_SUITE_P(KernelModes, Analytic, ::testing::ValuesIn(kernel_modes()), BackendName());

}  // namespace
}  // namespace csg::conformance
