// Case 7: point colours (docs/language.md, "Point colour"). Every backend
// shades a hit with the scene's colour result at the hit point, and the
// backends agree on examples/point_colour.csg within the effects case's
// colour tolerance; the EXR keeps its channels.
#include <gtest/gtest.h>

#include <filesystem>

#include "runtime/image/compare.hpp"
#include "runtime/image/io.hpp"
#include "tests/conformance/backend.hpp"
#include "tests/conformance/scenes.hpp"

namespace csg::conformance {
namespace {

constexpr int kSize = 48;
// Red where the hit's x > 0, blue elsewhere; the surface itself is one sphere.
constexpr const char* kHalves = R"(import primitives;
let halves = material(color: if x > 0 then vec3(0.9, 0.1, 0.1) else vec3(0.1, 0.1, 0.9));
scene main bounds(vec3(-1.2), vec3(1.2)) = paint(sphere(), halves);
)";

class PointColour : public ::testing::TestWithParam<const Backend*> {};

TEST_P(PointColour, ShadesEachHitWithTheColourThere) {
  const Backend& b = *GetParam();
  require_available(b);
  Scene s = compile_text(kHalves);
  ASSERT_NE(s.fn, nullptr);
  const driver::SceneJob job = job_for(s, kSize);
  const Rendered r = b.render(job);
  const render::CameraFrame frame = render::camera_frame(job.camera);
  int red = 0, blue = 0, wrong = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      if (!r.img.hit(i, j)) continue;
      const std::size_t p = r.img.index(i, j);
      const render::Ray ray = render::primary_ray(frame, kSize, kSize, i, j);
      const double x = ray.origin.x + double{r.img.depth[p]} * ray.dir.x;
      if (std::fabs(x) < 0.05) continue;  // the seam, within a pixel
      const float cr = r.img.rgba[4 * p], cb = r.img.rgba[4 * p + 2];
      const bool is_red = cr > 2 * cb, is_blue = cb > 2 * cr;
      (x > 0 ? red : blue) += 1;
      if (x > 0 ? !is_red : !is_blue) ++wrong;
    }
  EXPECT_GT(red, 50);
  EXPECT_GT(blue, 50);
  EXPECT_EQ(wrong, 0) << b.name;
}

// Scene main (a smooth blend among CSG) and scene blends (a fillet and a
// Pasko blend of differently painted balls).
void expect_example_agrees(const Backend& b, const char* scene, const std::string& key) {
  Scene s = compile_example("examples/point_colour.csg", scene);
  ASSERT_NE(s.fn, nullptr);
  ASSERT_TRUE(s.fn->colour.has_value()) << scene;
  const driver::SceneJob job = job_for(s, kSize);
  const image::Image& want = cached_render(oracle_backend(), key, job).img;
  const image::Image& got = cached_render(b, key, job).img;
  const image::CompareStats st = image::compare(want, got).stats;
  EXPECT_GT(st.both_hit, kSize * kSize / 16u) << scene;
  EXPECT_LE(st.mask_mismatch, 0.01) << scene;
  EXPECT_LE(st.material_mismatch, 0.01) << scene;
  // As EffectsAgree.ColorsMatchAcrossBackends without effects.
  EXPECT_LE(st.color_rmse, 0.01) << b.name << " " << scene;
}

TEST_P(PointColour, ExampleAgreesWithTheOracle) {
  const Backend& b = *GetParam();
  require_available(b);
  expect_example_agrees(b, "main", "point_colour");
}

TEST_P(PointColour, ExampleBlendsAgreeWithTheOracle) {
  const Backend& b = *GetParam();
  require_available(b);
  expect_example_agrees(b, "blends", "point_colour_blends");
}

INSTANTIATE_TEST_SUITE_P(Backends, PointColour, ::testing::ValuesIn(all_backends()), BackendName());

TEST(PointColourExr, KeepsItsChannels) {
  Scene s = compile_example("examples/point_colour.csg", "main");
  ASSERT_NE(s.fn, nullptr);
  const image::Image& img = cached_render(oracle_backend(), "point_colour", job_for(s, kSize)).img;
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "point_colour.exr";
  ASSERT_TRUE(image::write_exr(path.string(), img).ok());
  const image::ReadResult back = image::read_exr(path.string());
  std::filesystem::remove(path);
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.image->material, img.material);
  EXPECT_EQ(back.image->depth, img.depth);
  EXPECT_EQ(back.image->normal, img.normal);
}

}  // namespace
}  // namespace csg::conformance
