// Comparison stats on constructed frames.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/image/compare.hpp"

namespace csg::image {
namespace {

// A 4x4 frame hit everywhere at depth 2, normal +z, material 1, grey 0.5.
Image flat() {
  Image img(4, 4);
  for (std::size_t p = 0; p < img.depth.size(); ++p) {
    img.depth[p] = 2;
    img.normal[3 * p + 2] = 1;
    img.material[p] = 1;
    for (std::size_t c = 0; c < 3; ++c) img.rgba[4 * p + c] = 0.5f;
    img.rgba[4 * p + 3] = 1;
  }
  return img;
}

TEST(Compare, IdenticalFramesAgree) {
  CompareResult r = compare(flat(), flat());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.stats.pixels, 16u);
  EXPECT_EQ(r.stats.both_hit, 16u);
  EXPECT_EQ(r.stats.mask_mismatch, 0);
  EXPECT_EQ(r.stats.depth_rms, 0);
  EXPECT_EQ(r.stats.normal_max_deg, 0);
  EXPECT_EQ(r.stats.material_mismatch, 0);
  EXPECT_EQ(r.stats.color_rmse, 0);
}

TEST(Compare, CountsEachKindOfDifference) {
  Image a = flat(), b = flat();
  b.material[0] = kNoMaterial;  // mask: 1 of 16
  b.depth[0] = INFINITY;
  b.depth[1] = 2.5f;  // depth: one pixel off by 0.5
  b.normal[3 * 2 + 0] = 1;  // normal (1, 0, 1): 45 degrees
  b.material[3] = 7;  // material: 1 of 15 hit in both
  b.rgba[4 * 4 + 0] = 0.8f;  // color: one channel off by 0.3
  CompareResult r = compare(a, b);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.stats.mask_mismatches, 1u);
  EXPECT_DOUBLE_EQ(r.stats.mask_mismatch, 1.0 / 16);
  EXPECT_EQ(r.stats.both_hit, 15u);
  EXPECT_NEAR(r.stats.depth_max, 0.5, 1e-7);
  EXPECT_NEAR(r.stats.depth_rms, std::sqrt(0.25 / 15), 1e-7);
  EXPECT_NEAR(r.stats.normal_max_deg, 45, 1e-4);
  EXPECT_NEAR(r.stats.normal_mean_deg, 3, 1e-4);
  EXPECT_DOUBLE_EQ(r.stats.material_mismatch, 1.0 / 15);
  EXPECT_NEAR(r.stats.color_rmse, std::sqrt(0.09 / 48), 1e-7);
  // The diff marks the mask mismatch red and the depth one green.
  EXPECT_EQ(r.diff.rgba[0], 1.0f);
  EXPECT_EQ(r.diff.rgba[4 * 1 + 1], 1.0f);
  EXPECT_EQ(r.diff.rgba[4 * 1 + 0], 0.0f);
  EXPECT_GT(r.diff.rgba[4 * 2 + 2], 0.99f);
}

TEST(Compare, SizeMismatchIsAnError) {
  CompareResult r = compare(flat(), Image(3, 4));
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("4x4"), std::string::npos);
}

}  // namespace
}  // namespace csg::image
