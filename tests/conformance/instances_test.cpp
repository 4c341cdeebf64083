// Placed instances (docs/language.md, "Placed instances"): examples/
// instances.csg's scene `placed` gives, on every backend (embree through
// Embree instances of one user geometry per shape, reference and cpu -- in
// each of its modes -- through the instance walk of render/core, glsl
// through the flattened union), the image of `written`, the same shapes with
// their transforms written in the field, within the suite's tolerances (64x64).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "compiler/driver/scene_bounds.hpp"
#include "tests/conformance/backend.hpp"
#include "tests/support/compile_example.hpp"

namespace csg::conformance {
namespace {

constexpr int kSize = 64;
constexpr int kMaxMismatch = 6;             // of 4096 pixels: the grazing edge pixels
constexpr double kMaxDepthGap = 1e-3;       // scene units, on pixels both hit
constexpr double kMinSameMaterial = 0.995;  // of the pixels both hit

// along_rows: the camera looks down the rows, so that instances hide one
// another (the nearest hit must win over every instance the ray crosses).
image::Image render(const Backend& b, const std::string& scene, bool along_rows) {
  test::CompiledScene s = test::compile_scene("examples/instances.csg", scene);
  if (!s.fn) return {};
  driver::prove_instance_bounds(*s.comp, *s.fn, 0, {});
  driver::SceneJob job = driver::scene_job(s.module(), *s.fn, kSize, kSize);
  if (along_rows) job.camera = render::Camera{{5, 0.3, 0.6}, {0, 0, 0}, {0, 1, 0}, 30, 0};
  return b.render(job).img;
}

class Instances : public ::testing::TestWithParam<const Backend*> {};

void expect_same_image(const Backend& b, bool along_rows) {
  const image::Image placed = render(b, "placed", along_rows), written = render(b, "written", along_rows);
  ASSERT_EQ(placed.width, kSize);
  ASSERT_EQ(written.width, kSize);
  int mismatch = 0, both = 0, same_material = 0, hits = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const std::size_t p = placed.index(i, j);
      if (placed.hit(i, j) != written.hit(i, j)) {
        ++mismatch;
        continue;
      }
      if (!placed.hit(i, j)) continue;
      ++both;
      same_material += placed.material[p] == written.material[p];
      EXPECT_LE(std::fabs(placed.depth[p] - written.depth[p]), kMaxDepthGap) << b.name << " pixel " << i << "," << j;
    }
  hits = both + mismatch;
  EXPECT_GT(both, kSize * kSize / 20) << "the scene fills a fair part of the frame";
  EXPECT_LE(mismatch, kMaxMismatch) << b.name << ": " << mismatch << " pixels hit in one image only, of " << hits;
  EXPECT_GE(same_material, kMinSameMaterial * both) << b.name;
}

TEST_P(Instances, PlacedIsTheSceneWrittenWithTransforms) {
  require_available(*GetParam());
  expect_same_image(*GetParam(), false);
}

TEST_P(Instances, PlacedIsTheSceneWrittenWithTransformsSeenAlongTheRows) {
  require_available(*GetParam());
  expect_same_image(*GetParam(), true);
}

INSTANTIATE_TEST_SUITE_P(Backends, Instances, ::testing::ValuesIn(all_backends()), BackendName());
INSTANTIATE_TEST_SUITE_P(CpuModes, Instances, ::testing::ValuesIn(cpu_modes()), BackendName());

// The CPU backends walk the instances (their --stats line names them), so
// the test above holds the walk, not the flattened union, to `written`.
TEST(Instances, CpuBackendsWalkThePlacedInstances) {
  for (const Backend* b : {&reference_backend(), &cpu_backend(), &embree_backend()}) {
    test::CompiledScene s = test::compile_scene("examples/instances.csg", "placed");
    ASSERT_NE(s.fn, nullptr);
    driver::prove_instance_bounds(*s.comp, *s.fn, 0, {});
    std::ostringstream err;
    const auto frame = b->renderer->render(driver::scene_job(s.module(), *s.fn, 8, 8), b->options, err);
    ASSERT_TRUE(frame.has_value()) << b->name << ": " << err.str();
    EXPECT_NE(frame->summary.find("8 instances of 2 shapes"), std::string::npos) << b->name << ": " << frame->summary;
  }
}

// A scene of instances with a point colour (its shapes carry none) is cast
// as its flattened union by every CPU backend, embree included: an image
// with hits, and no walk named.
TEST(Instances, APointColourSceneOfInstancesIsCastAsItsUnion) {
  const std::string text =
      "import primitives; import colour;\n"
      "let rainbow = material(color: hsv_to_rgb(vec3(0.5 + 0.4 * x, 0.7, 0.9)), specular: 0.5);\n"
      "scene main = union(place(sphere(r: 0.4), at: vec3(i - 1, 0, 0), material: rainbow) for i in 0..3);\n";
  for (const Backend* b : {&reference_backend(), &cpu_backend(), &embree_backend()}) {
    test::CompiledScene s = test::compile_text_scene(text, "main");
    ASSERT_NE(s.fn, nullptr);
    ASSERT_FALSE(s.fn->instances.empty());
    driver::prove_instance_bounds(*s.comp, *s.fn, 0, {});
    std::ostringstream err;
    const auto frame = b->renderer->render(driver::scene_job(s.module(), *s.fn, 16, 16), b->options, err);
    ASSERT_TRUE(frame.has_value()) << b->name << ": " << err.str();
    int hits = 0;
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) hits += frame->image.hit(i, j);
    EXPECT_GT(hits, 16) << b->name;
    EXPECT_EQ(frame->summary.find("instances of"), std::string::npos) << b->name << ": " << frame->summary;
  }
}

}  // namespace
}  // namespace csg::conformance
