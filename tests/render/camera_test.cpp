// Primary rays (runtime/render/core/camera, docs/rendering.md): the
// perspective convention, and the orthographic camera's parallel rays from
// the image plane through the eye.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <string>

#include "runtime/render/core/camera.hpp"

namespace csg::render {
namespace {

Camera looking_down(double ortho_width) {
  Camera c;
  c.eye = {1, 2, 5};
  c.at = {1, 2, 0};
  c.up = {0, 1, 0};
  c.ortho_width = ortho_width;
  return c;
}

TEST(OrthoCamera, RaysAreParallelFromTheImagePlaneThroughTheEye) {
  const CameraFrame f = camera_frame(looking_down(4));
  constexpr int W = 8, H = 4;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const Ray r = primary_ray(f, W, H, i, j);
      EXPECT_EQ(r.dir.x, 0);
      EXPECT_EQ(r.dir.y, 0);
      EXPECT_EQ(r.dir.z, -1);
      EXPECT_EQ(r.origin.z, 5);  // the plane through the eye, normal to the view
      // WIDTH 4 over 8 columns, 4 * H/W = 2 over 4 rows: pixel centres 0.5 apart.
      EXPECT_DOUBLE_EQ(r.origin.x, 1 + (-2 + 0.25 + 0.5 * i));
      EXPECT_DOUBLE_EQ(r.origin.y, 2 + (1 - 0.25 - 0.5 * j));
    }
}

TEST(OrthoCamera, AnObliqueViewKeepsItsFrame) {
  Camera c;
  c.eye = {3, 2, 7};
  c.at = {1, -1, 2};
  c.up = {0, 1, 0};
  c.ortho_width = 2;
  const CameraFrame f = camera_frame(c);
  const Ray a = primary_ray(f, 5, 5, 0, 4), b = primary_ray(f, 5, 5, 4, 0);
  const Ray mid = primary_ray(f, 5, 5, 2, 2);
  for (const Ray& r : {a, b, mid}) {
    EXPECT_NEAR(dot(r.dir, f.forward), 1, 1e-15);
    EXPECT_NEAR(dot(r.origin - c.eye, f.forward), 0, 1e-14);
  }
  EXPECT_NEAR(mid.origin.x, 3, 1e-15);  // the centre pixel's ray starts at the eye
  EXPECT_NEAR(mid.origin.y, 2, 1e-15);
  EXPECT_NEAR(mid.origin.z, 7, 1e-15);
  EXPECT_NEAR(dot(b.origin - a.origin, f.right), 2 * 0.8, 1e-14);  // 4 of 5 pixel widths of 2/5
  EXPECT_NEAR(dot(b.origin - a.origin, f.up), 2 * 0.8, 1e-14);
}

TEST(PerspectiveCamera, StillStartsAtTheEye) {
  const CameraFrame f = camera_frame(looking_down(0));
  EXPECT_EQ(f.ortho_half_width, 0);
  const Ray r = primary_ray(f, 8, 4, 0, 0);
  EXPECT_EQ(r.origin.x, 1);
  EXPECT_EQ(r.origin.y, 2);
  EXPECT_EQ(r.origin.z, 5);
  EXPECT_LT(r.dir.x, 0);  // the top-left pixel looks left and up
  EXPECT_GT(r.dir.y, 0);
}

TEST(ParseCamera, OrthoWidth) {
  std::string error;
  const Camera base = looking_down(0);
  auto c = parse_camera("ortho=2.5", base, error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->ortho_width, 2.5);
  auto back = parse_camera("fov=30", *c, error);  // fov makes it perspective again
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->ortho_width, 0);
  EXPECT_EQ(back->fov_deg, 30);
  auto full = parse_camera("eye=0,0,3,at=0,0,0,up=0,1,0,ortho=2", base, error);
  ASSERT_TRUE(full) << error;
  EXPECT_EQ(full->ortho_width, 2);
  EXPECT_EQ(full->eye.z, 3);
  for (const char* bad : {"ortho=0", "ortho=-1", "ortho=abc", "ortho=", "ortho=inf", "ortho=nan", "ortho=1e999",
                          "ortho=2,fov=40", "fov=40,ortho=2", "ortho=2x"}) {
    error.clear();
    EXPECT_FALSE(parse_camera(bad, base, error)) << bad;
    EXPECT_NE(error.find("--camera"), std::string::npos) << bad;
  }
}

TEST(FormatCamera, ReadsBackExactly) {
  std::string error;
  Camera c;
  c.eye = {3.890309596346918, -0.1, 1e-7};
  c.at = {0.5, 2.0 / 3.0, -4};
  c.up = {0, 0, 1};
  c.fov_deg = 33.3;
  for (const Camera& cam : {c, looking_down(2.5)}) {
    const std::string text = format_camera(cam);
    auto back = parse_camera(text, Camera{}, error);
    ASSERT_TRUE(back) << text << ": " << error;
    EXPECT_EQ(format_camera(*back), text);
    for (auto [x, y] : {std::pair{back->eye.x, cam.eye.x}, {back->eye.y, cam.eye.y}, {back->eye.z, cam.eye.z},
                        {back->at.y, cam.at.y}, {back->up.z, cam.up.z}, {back->fov_deg, cam.fov_deg},
                        {back->ortho_width, cam.ortho_width}})
      EXPECT_EQ(x, y) << text;
  }
  EXPECT_EQ(format_camera(Camera{}), "eye=0,0,5,at=0,0,0,up=0,1,0,fov=40");
  EXPECT_NE(format_camera(looking_down(2.5)).find(",ortho=2.5"), std::string::npos);
}

}  // namespace
}  // namespace csg::render
