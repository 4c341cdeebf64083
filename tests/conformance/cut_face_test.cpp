// The cut face (docs/rendering.md, step 1) on every backend: a cylinder
// clipped by its box shows its cut disc at the box face's depth, with the
// face's normal and the shape's material (and point colour); open bounds
// show the inner wall through the cut, as before.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/conformance/backend.hpp"
#include "tests/conformance/scenes.hpp"

namespace csg::conformance {
namespace {

constexpr int kSize = 32;

// Looking down into the cylinder's top cut (z = 2) at a slant, so that a ray
// entering the disc meets the inner wall before leaving the box.
driver::SceneJob slanted_job(const Scene& s, bool open) {
  driver::SceneJob job = job_for(s, kSize);
  job.camera = render::Camera{{3, 0, 5}, {0, 0, 1}, {0, 1, 0}, 40, 0};
  job.open_bounds = open;
  return job;
}

struct Probe {
  render::Ray ray;
  double t0 = 0, t1 = 0;
  render::Vec3 entry;
};
Probe probe(const driver::SceneJob& job, int i, int j) {
  Probe p;
  p.ray = render::primary_ray(render::camera_frame(job.camera), kSize, kSize, i, j);
  const auto span = box_span(p.ray, {-2, -2, -2}, {2, 2, 2});
  EXPECT_TRUE(span.has_value());
  if (span) p.t0 = span->t0, p.t1 = span->t1;
  p.entry = p.ray.origin + p.t0 * p.ray.dir;
  return p;
}

double normal_cos(const image::Image& img, std::size_t p, render::Vec3 n) {
  return n.x * double{img.normal[3 * p]} + n.y * double{img.normal[3 * p + 1]} + n.z * double{img.normal[3 * p + 2]};
}

// The entry's t as the depth channel holds it: float (2^-24 t), and in a
// single precision backend its own float ray's entry (a few ulps).
double depth_tol(const Backend& b, double t) { return (b.single_precision ? 1e-5 : 0x1p-23) * t; }

class CutFace : public ::testing::TestWithParam<const Backend*> {};

TEST_P(CutFace, TheCylinderShowsItsCutDiscAndOpenBoundsTheInnerWall) {
  const Backend& b = *GetParam();
  require_available(b);
  Scene s = compile_text(kCutCylinderText);
  ASSERT_NE(s.fn, nullptr);
  const Quadric cylinder{{1, 1, 0}, {0, 0, 0}, 1};
  const int i = kSize / 2, j = kSize / 2;
  const Probe c = probe(slanted_job(s, false), i, j);
  ASSERT_LT(std::fabs(c.entry.z - 2), 1e-9) << "the centre ray enters by the top face";
  ASSERT_LT(c.entry.x * c.entry.x + c.entry.y * c.entry.y, 0.9) << "inside the disc";
  const double tol = depth_tol(b, c.t0);

  const Rendered solid = b.render(slanted_job(s, false));
  ASSERT_EQ(solid.img.width, kSize);
  const std::size_t p = solid.img.index(i, j);
  ASSERT_TRUE(solid.img.hit(i, j));
  EXPECT_NEAR(double{solid.img.depth[p]}, c.t0, tol) << "the box face's depth";
  EXPECT_GE(normal_cos(solid.img, p, {0, 0, 1}), 1 - 1e-6) << "the face's outward normal";
  EXPECT_EQ(solid.img.material[p], 1u) << "the shape's material, not the default";
  EXPECT_EQ(solid.capped, 0);
  // Every ray entering the disc well inside it hits the face.
  int on_disc = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const Probe q = probe(slanted_job(s, false), x, y);
      if (!(q.t0 > 0) || cylinder.f(q.ray, q.t0) > -0.02) continue;
      ++on_disc;
      const std::size_t k = solid.img.index(x, y);
      ASSERT_TRUE(solid.img.hit(x, y)) << x << "," << y;
      EXPECT_NEAR(double{solid.img.depth[k]}, q.t0, depth_tol(b, q.t0)) << x << "," << y;
      EXPECT_EQ(solid.img.material[k], 1u) << x << "," << y;
    }
  EXPECT_GT(on_disc, kSize * kSize / 20);

  // Open bounds: the same ray passes the cut and meets the inner wall.
  const Rendered open = b.render(slanted_job(s, true));
  ASSERT_TRUE(open.img.hit(i, j));
  const std::optional<double> wall = cylinder.first_root(c.ray, c.t0, c.t1);
  ASSERT_TRUE(wall.has_value());
  EXPECT_GT(*wall, c.t0 + 1);
  EXPECT_NEAR(double{open.img.depth[p]}, *wall, 1e-3) << "the inner wall's depth";
  render::Vec3 n = render::normalize(cylinder.gradient(c.ray.origin + *wall * c.ray.dir));
  if (render::dot(n, c.ray.dir) > 0) n = -1.0 * n;
  EXPECT_GE(normal_cos(open.img, p, n), 1 - 1e-4);
}

// A point colour on the cut face: the colour result at the entry point
// (red where x > 0, else blue; no specular, so the ratio shows the colour).
TEST_P(CutFace, TheCutFaceHasThePointColourThere) {
  const Backend& b = *GetParam();
  require_available(b);
  Scene s = compile_text(
      "let halves = material(color: if x > 0 then vec3(0.9, 0.1, 0.1) else vec3(0.1, 0.1, 0.9), specular: 0);\n"
      "scene main bounds(vec3(-2), vec3(2)) = paint(x^2 + y^2 - 1, halves);\n");
  ASSERT_NE(s.fn, nullptr);
  const driver::SceneJob job = slanted_job(s, false);
  const Rendered r = b.render(job);
  ASSERT_EQ(r.img.width, kSize);
  const Quadric cylinder{{1, 1, 0}, {0, 0, 0}, 1};
  int red = 0, blue = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const Probe q = probe(job, x, y);
      if (!(q.t0 > 0) || cylinder.f(q.ray, q.t0) > -0.02 || std::fabs(q.entry.x) < 0.05) continue;
      const float* c = &r.img.rgba[4 * r.img.index(x, y)];
      const bool right = q.entry.x > 0;
      (right ? red : blue)++;
      EXPECT_GT(right ? c[0] : c[2], 2 * (right ? c[2] : c[0])) << x << "," << y;
    }
  EXPECT_GT(red, 4);
  EXPECT_GT(blue, 4);
}

INSTANTIATE_TEST_SUITE_P(Backends, CutFace, ::testing::ValuesIn(all_backends()), BackendName());

}  // namespace
}  // namespace csg::conformance
