// The renderer's frame as a whole: determinism across threads, the miss
// color, materials, shading and the effects.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "runtime/image/compare.hpp"
#include "runtime/image/io.hpp"
#include "runtime/render/core/shading.hpp"
#include "tests/render/scene_fixture.hpp"

namespace csg::render::testing {
namespace {

constexpr const char* kTwoSpheres =
    "let red = material(color: vec3(1, 0, 0), specular: 0.2);\n"
    "let blue = material(color: vec3(0, 0, 1), reflect: 0.5);\n"
    "scene main bounds(vec3(-2.2, -1.2, -1.2), vec3(2.2, 1.2, 1.2)) =\n"
    "  paint(shape { (x + 1)^2 + y^2 + z^2 - 1 }, red) | paint(shape { (x - 1.1)^2 + y^2 + z^2 - 1 }, blue);\n";

TEST(RenderFrame, SameImageWithAnyThreadCount) {
  Scene s = compile_scene(kTwoSpheres);
  ASSERT_NE(s.fn, nullptr);
  SceneJob job = job_for(s, 24);
  job.effects.shadows = true;
  job.effects.reflections = 1;
  image::Image one = render_reference(job, nullptr, 1);
  for (unsigned threads : {2u, 5u}) {
    image::Image many = render_reference(job, nullptr, threads);
    EXPECT_EQ(one.rgba, many.rgba);
    EXPECT_EQ(one.depth, many.depth);
    EXPECT_EQ(one.normal, many.normal);
    EXPECT_EQ(one.material, many.material);
  }
}

TEST(RenderFrame, MissesShowTheEnvironmentWithAlphaZero) {
  Scene s = compile_scene(kTwoSpheres);
  ASSERT_NE(s.fn, nullptr);
  SceneJob job = job_for(s, 24);
  RenderStats stats;
  image::Image img = render_reference(job, &stats);
  const CameraFrame frame = camera_frame(job.camera);
  int misses = 0, hits = 0;
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i) {
      const std::size_t p = img.index(i, j);
      if (img.hit(i, j)) {
        ++hits;
        EXPECT_EQ(img.rgba[4 * p + 3], 1.0f);
        EXPECT_LT(img.material[p], 3u);
        continue;
      }
      ++misses;
      const Vec3 e = environment(primary_ray(frame, 24, 24, i, j).dir);
      EXPECT_EQ(img.rgba[4 * p + 0], static_cast<float>(e.x));
      EXPECT_EQ(img.rgba[4 * p + 2], static_cast<float>(e.z));
      EXPECT_EQ(img.rgba[4 * p + 3], 0.0f);
      EXPECT_TRUE(std::isinf(img.depth[p]));
    }
  EXPECT_GT(misses, 0);
  EXPECT_GT(hits, 0);
  EXPECT_EQ(stats.primary_rays, 24 * 24);
  EXPECT_EQ(stats.rays, 24 * 24);  // no effects: primary rays only
  EXPECT_GT(stats.interval_evals, stats.rays);
  EXPECT_GE(stats.seconds, 0);
}

TEST(RenderFrame, MaterialsFollowTheCsg) {
  Scene s = compile_scene(kTwoSpheres);
  ASSERT_NE(s.fn, nullptr);
  SceneJob job = job_for(s, 32);
  job.camera = Camera{{0, 0, 6}, {0, 0, 0}, {0, 1, 0}, 50};
  image::Image img = render_reference(job);
  // Rows through the middle: left sphere red (id 1), right one blue (id 2).
  EXPECT_EQ(img.material[img.index(9, 16)], 1u);
  EXPECT_EQ(img.material[img.index(23, 16)], 2u);
  // Red, lit from the upper left: the red channel dominates.
  const std::size_t p = img.index(9, 16);
  EXPECT_GT(img.rgba[4 * p], 0.3f);
  EXPECT_LT(img.rgba[4 * p + 2], 0.1f);
}

TEST(RenderFrame, HeadOnPixelMatchesTheShadingFormula) {
  Scene s = compile_scene("scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;");
  ASSERT_NE(s.fn, nullptr);
  SceneJob job = job_for(s, 3);
  job.camera = Camera{{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 10};
  image::Image img = render_reference(job);
  const CameraFrame frame = camera_frame(job.camera);
  const Ray ray = primary_ray(frame, 3, 3, 1, 1);  // straight down -z
  const Vec3 n{0, 0, 1};
  const Vec3 c = blinn_phong(ir::describe_scene(s.module(), *s.fn).materials[0], n, ray.dir, light_direction(frame), 1);
  const std::size_t p = img.index(1, 1);
  EXPECT_NEAR(img.rgba[4 * p], c.x, 1e-5);
  EXPECT_NEAR(img.rgba[4 * p + 1], c.y, 1e-5);
  EXPECT_NEAR(img.depth[p], 4, 1e-4);
}

TEST(RenderFrame, EffectsChangeColorNotGeometry) {
  Scene s = compile_scene(kTwoSpheres);
  ASSERT_NE(s.fn, nullptr);
  SceneJob job = job_for(s, 20);
  image::Image plain = render_reference(job);
  for (int effect = 0; effect < 3; ++effect) {
    SceneJob fx = job;
    if (effect == 0) fx.effects.shadows = true;
    if (effect == 1) fx.effects.reflections = 2;
    if (effect == 2) fx.effects.transparency = 0.5;
    RenderStats stats;
    image::Image img = render_reference(fx, &stats);
    image::CompareResult r = image::compare(plain, img);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.stats.mask_mismatch, 0) << effect;
    EXPECT_EQ(r.stats.depth_max, 0) << effect;
    EXPECT_GT(stats.rays, stats.primary_rays) << effect;  // secondary rays were cast
    if (effect != 0) {
      EXPECT_GT(r.stats.color_rmse, 0) << effect;
    }
    for (float v : img.rgba) ASSERT_TRUE(v >= 0 && std::isfinite(v)) << effect;  // specular may pass 1
  }
}

TEST(RenderFrame, RenderedExrRoundTrips) {
  Scene s = compile_scene(kTwoSpheres);
  ASSERT_NE(s.fn, nullptr);
  image::Image img = render_reference(job_for(s, 16));
  const std::string path = (std::filesystem::temp_directory_path() / "csg_render_frame_test.exr").string();
  ASSERT_TRUE(image::write_exr(path, img).ok());
  image::ReadResult back = image::read_exr(path);
  ASSERT_TRUE(back.ok()) << back.error;
  image::CompareResult r = image::compare(img, *back.image);
  EXPECT_EQ(r.stats.mask_mismatch, 0);
  EXPECT_EQ(r.stats.depth_max, 0);
  EXPECT_EQ(r.stats.material_mismatch, 0);
  EXPECT_LT(r.stats.color_rmse, 1e-3);
  std::filesystem::remove(path);
}

TEST(RenderFrame, EmptyJobGivesAnEmptyImage) {
  SceneJob job;
  EXPECT_EQ(render_reference(job).width, 0);
}

// Timing, not run by default: --gtest_also_run_disabled_tests; writes PNGs
// into $CSG_RENDER_OUT when set.
TEST(RenderFrame, DISABLED_Timing256) {
  const char* scenes[2] = {
      "scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;",
      "scene main bounds(vec3(-1.2), vec3(1.2)) =\n"
      "  ((x^2 + y^2 - 0.8^2)^2 + (z^2 - 1)^2) * ((y^2 + z^2 - 0.8^2)^2 + (x^2 - 1)^2)\n"
      "  * ((z^2 + x^2 - 0.8^2)^2 + (y^2 - 1)^2) - 0.02;"};
  const char* names[2] = {"sphere", "decocube"};
  for (int k = 0; k < 2; ++k) {
    Scene s = compile_scene(scenes[k]);
    ASSERT_NE(s.fn, nullptr);
    RenderStats stats;
    image::Image img = render_reference(job_for(s, 256), &stats);
    std::printf("%s 256x256 eps 2^-16: %.3f s, %lld rays, %lld interval evals, %lld capped\n", names[k], stats.seconds,
                static_cast<long long>(stats.rays), static_cast<long long>(stats.interval_evals),
                static_cast<long long>(stats.capped_rays));
    if (const char* out = std::getenv("CSG_RENDER_OUT")) {
      EXPECT_TRUE(image::write_png(std::string(out) + "/" + names[k] + ".png", img).ok());
      EXPECT_TRUE(image::write_exr(std::string(out) + "/" + names[k] + ".exr", img).ok());
    }
  }
}

// A picture of every effect, not run by default: writes effects.png into
// $CSG_RENDER_OUT.
TEST(RenderFrame, DISABLED_EffectsPicture) {
  Scene s = compile_scene(std::string(kTwoSpheres));
  ASSERT_NE(s.fn, nullptr);
  SceneJob job = job_for(s, 160);
  job.effects.shadows = true;
  job.effects.reflections = 2;
  job.effects.transparency = 0.3;
  RenderStats stats;
  image::Image img = render_reference(job, &stats);
  std::printf("effects 160x160: %.3f s, %lld rays\n", stats.seconds, static_cast<long long>(stats.rays));
  if (const char* out = std::getenv("CSG_RENDER_OUT")) {
    EXPECT_TRUE(image::write_png(std::string(out) + "/effects.png", img).ok());
  }
}

}  // namespace
}  // namespace csg::render::testing
