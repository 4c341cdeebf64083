// Case 5: shadows, reflections and transparency change colors only: the
// primary hit mask, depth and material stay; and the backends' colors agree.
#include <gtest/gtest.h>

#include "runtime/image/compare.hpp"
#include "tests/conformance/backend.hpp"
#include "tests/conformance/scenes.hpp"

namespace csg::conformance {
namespace {

constexpr int kSize = 64;
// Two balls over a floor: the small ball shadows the floor and the big ball
// reflects both; nothing grazes the light, so shadows have no speckle.
constexpr const char* kScene = R"(import primitives; import materials; import transforms;
scene main bounds(vec3(-2, -1.2, -2), vec3(2, 1.6, 2)) =
  paint(sphere(r: 0.7), gold) | paint(translate(sphere(r: 0.35), vec3(0.9, 0.4, 0.5)), ruby)
  | paint(shape { y + 1 }, chalk);
)";

driver::SceneJob effects_job(const Scene& s, render::Effects fx) {
  driver::SceneJob job = job_for(s, kSize);
  job.camera = render::Camera{{1.5, 1.6, 4.2}, {0, -0.3, 0}, {0, 1, 0}, 45};
  job.effects = fx;
  return job;
}

class Effects : public ::testing::TestWithParam<const Backend*> {};

TEST_P(Effects, KeepThePrimaryGeometry) {
  const Backend& b = *GetParam();
  require_available(b);
  Scene s = compile_text(kScene);
  ASSERT_NE(s.fn, nullptr);
  const Rendered base = b.render(effects_job(s, {}));
  const render::Effects variants[] = {{true, 0, 0}, {false, 2, 0}, {false, 0, 0.5}, {true, 2, 0.5}};
  for (const render::Effects& fx : variants) {
    SCOPED_TRACE(std::string(b.name) + " shadows " + std::to_string(fx.shadows) + " reflections " +
                 std::to_string(fx.reflections) + " transparency " + std::to_string(fx.transparency));
    const Rendered r = b.render(effects_job(s, fx));
    const image::CompareStats st = image::compare(base.img, r.img).stats;
    // The primary cast is the same code on the same job: identical bits.
    EXPECT_EQ(st.mask_mismatches, 0u);
    EXPECT_EQ(st.depth_max, 0.0);
    EXPECT_EQ(st.material_mismatch, 0.0);
    EXPECT_GT(st.color_rmse, 1e-3) << "the effect must show in the colors";
    EXPECT_EQ(r.capped, base.capped);
  }
}

// Colors: the same formulas in float and double. Without effects the color
// differs only where normals differ (float central differences, < 0.3 deg)
// and in the few silhouette pixels; with shadows also on shadow edges.
TEST(EffectsAgree, ColorsMatchAcrossBackends) {
  require_available(glsl_backend());
  Scene s = compile_text(kScene);
  ASSERT_NE(s.fn, nullptr);
  for (bool shadows : {false, true}) {
    const driver::SceneJob job = effects_job(s, {shadows, 0, 0});
    const image::CompareStats st =
        image::compare(oracle_backend().render(job).img, glsl_backend().render(job).img).stats;
    std::printf("COLOR shadows %d rmse %.3g mask %zu both %zu\n", shadows, st.color_rmse, st.mask_mismatches, st.both_hit);
    EXPECT_GT(st.both_hit, kSize * kSize / 5u);
    EXPECT_LE(st.color_rmse, shadows ? 0.02 : 0.01) << "shadows " << shadows;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, Effects, ::testing::ValuesIn(all_backends()), BackendName());

}  // namespace
}  // namespace csg::conformance
