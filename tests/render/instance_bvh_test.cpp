// The instance BVH (runtime/render/core/instance_bvh.hpp) against brute
// force over random boxes and rays, and the instance walk (instance_walk.hpp)
// against every instance bisected on its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "runtime/render/core/instance_bvh.hpp"
#include "runtime/render/core/instance_walk.hpp"
#include "runtime/render/core/ray_clip.hpp"
#include "tests/render/scene_fixture.hpp"

namespace csg::render {
namespace {

std::vector<Instance> random_instances(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> at(-5, 5), half(0.05, 0.6);
  std::vector<Instance> v(static_cast<std::size_t>(n));
  for (Instance& in : v) {
    for (int k = 0; k < 3; ++k) {
      const double c = at(rng), h = half(rng);
      in.world.lo[k] = c - h;
      in.world.hi[k] = c + h;
    }
  }
  return v;
}

Ray random_ray(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Ray r;
  r.origin = {6 * u(rng), 6 * u(rng), 8};
  r.dir = normalize(Vec3{0.3 * u(rng), 0.3 * u(rng), -1});
  if (rng() % 4 == 0) r.dir.x = 0;  // axis-parallel slabs too
  r.dir = normalize(r.dir);
  return r;
}

TEST(InstanceBvh, RayQueryReturnsEveryCrossedBoxNearToFar) {
  std::mt19937 rng(7);
  for (int n : {1, 3, 4, 5, 37, 500}) {
    const std::vector<Instance> instances = random_instances(n, rng);
    const InstanceBvh bvh(instances);
    ASSERT_EQ(bvh.size(), instances.size());
    std::vector<InstanceBvh::Candidate> got;
    for (int trial = 0; trial < 200; ++trial) {
      const Ray ray = random_ray(rng);
      const double t_min = trial % 3 == 0 ? 4.0 : 0.0, t_max = trial % 5 == 0 ? 9.0 : HUGE_VAL;
      bvh.ray_query(ray, t_min, t_max, got);
      std::vector<InstanceBvh::Candidate> want;
      for (std::uint32_t i = 0; i < instances.size(); ++i) {
        const std::optional<Span> s = clip_to_box(ray, instances[i].world.lo, instances[i].world.hi, t_min);
        if (s && s->t0 <= t_max) want.push_back({i, s->t0, std::min(s->t1, t_max)});
      }
      ASSERT_EQ(got.size(), want.size()) << "n " << n << " trial " << trial;
      for (std::size_t k = 0; k < got.size(); ++k) {
        if (k > 0) {
          EXPECT_LE(got[k - 1].t0, got[k].t0) << "near to far";
        }
        const auto it = std::find_if(want.begin(), want.end(), [&](const auto& w) { return w.instance == got[k].instance; });
        ASSERT_NE(it, want.end());
        EXPECT_EQ(it->t0, got[k].t0);
        EXPECT_EQ(it->t1, got[k].t1);
      }
    }
  }
}

TEST(InstanceBvh, BoxQueryReturnsEveryBoxThatMeetsIt) {
  std::mt19937 rng(11);
  const std::vector<Instance> instances = random_instances(300, rng);
  const InstanceBvh bvh(instances);
  std::uniform_real_distribution<double> at(-6, 6), half(0, 2);
  std::vector<std::uint32_t> got;
  for (int trial = 0; trial < 200; ++trial) {
    Box q;
    for (int k = 0; k < 3; ++k) {
      const double c = at(rng), h = half(rng);
      q.lo[k] = c - h;
      q.hi[k] = c + h;
    }
    bvh.box_query(q, got);
    std::vector<std::uint32_t> want;
    for (std::uint32_t i = 0; i < instances.size(); ++i) {
      bool meets = true;
      for (int k = 0; k < 3; ++k) meets &= instances[i].world.lo[k] <= q.hi[k] && q.lo[k] <= instances[i].world.hi[k];
      if (meets) want.push_back(i);
    }
    EXPECT_EQ(got, want) << "trial " << trial;
  }
}

TEST(InstanceBvh, EmptySceneAnswersNothing) {
  const InstanceBvh bvh(std::span<const Instance>{});
  std::vector<InstanceBvh::Candidate> c{{0, 0, 0}};
  bvh.ray_query(Ray{{0, 0, 5}, {0, 0, -1}}, 0, HUGE_VAL, c);
  EXPECT_TRUE(c.empty());
  std::vector<std::uint32_t> b{1};
  bvh.box_query(Box{{-1, -1, -1}, {1, 1, 1}}, b);
  EXPECT_TRUE(b.empty());
}

// Overlapping spheres in a row along the view: the walk's nearest hit is the
// nearest of each instance bisected alone over its whole span.
TEST(InstanceWalk, NearestHitIsTheNearestOfEachInstanceAlone) {
  testing::Scene s = testing::compile_scene("import primitives; scene main = sphere(r: 1);");
  ASSERT_NE(s.fn, nullptr);
  const auto sphere = ir::interpreter_field(s.module(), *s.fn, 0, {});
  SceneDesc scene;
  scene.materials.resize(1);
  for (int k = 0; k < 3; ++k) scene.bounds_lo[k] = -8, scene.bounds_hi[k] = 8;
  scene.shapes.push_back(Box{{-1.001, -1.001, -1.001}, {1.001, 1.001, 1.001}});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> at(-3, 3), size(0.2, 0.9);
  for (int i = 0; i < 40; ++i) {
    Instance in;
    in.placement.translation[0] = at(rng);
    in.placement.translation[1] = at(rng);
    in.placement.translation[2] = at(rng);
    in.placement.scale = size(rng);
    in.world = world_box(in.placement, scene.shapes[0]);
    scene.instances.push_back(in);
  }
  const InstanceBvh bvh(scene.instances);
  const Field* shapes[] = {sphere.get()};
  InstanceWalk walk(bvh, scene, shapes, 0, {});
  SegmentBisector bisector;
  const double eps = 0x1p-14;
  int hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Ray ray = random_ray(rng);
    const InstanceHit h = walk.cast(ray, 0, false, [&](Field& f, double a, double b) {
      return bisector.run(f, ray, a, b, eps, 20000);
    });
    std::optional<double> want;
    for (std::uint32_t i = 0; i < scene.instances.size(); ++i) {
      const Box& w = scene.instances[i].world;
      const std::optional<Span> sp = clip_to_box(ray, w.lo, w.hi, 0);
      if (!sp) continue;
      const BisectionResult r = bisector.run(walk.field(i), ray, sp->t0, sp->t1, eps, 20000);
      if (r.hit && (!want || r.t < *want)) want = r.t;
    }
    ASSERT_EQ(h.hit, want.has_value()) << "trial " << trial;
    if (!want) continue;
    ++hits;
    EXPECT_NEAR(h.t, *want, 2 * eps) << "trial " << trial;
    // The hit instance's own surface is there.
    const Vec3 p = ray.origin + h.t * ray.dir;
    EXPECT_LT(std::fabs(walk.field(h.instance).point(p.x, p.y, p.z)), 0.01);
    const InstanceHit any = walk.cast(ray, 0, true, [&](Field& f, double a, double b) {
      return bisector.run(f, ray, a, b, eps, 20000);
    });
    EXPECT_TRUE(any.hit);
  }
  EXPECT_GT(hits, 30) << "the rays meet the spheres often enough to test";
}

}  // namespace
}  // namespace csg::render
