// The Embree renderer (runtime/render/embree): its callbacks answer what
// render/core's bisection answers for the double ray (grazing rays, rays
// starting inside, [tnear, tfar] clipping, occlusion), 8-ray packets give
// the single rays' bits, and whole images are the reference renderer's bit
// for bit, for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "runtime/render/core/segment_bisection.hpp"
#include "runtime/render/embree/embree_caster.hpp"
#include "tests/render/scene_fixture.hpp"

namespace csg::render {
namespace {

using embree::EmbreeCaster;
using embree::EmbreeHit;
using embree::EmbreeScene;
using embree::Object;
using testing::compile_scene;
using testing::field_of;
using testing::Scene;

constexpr double kEps = 0x1p-16;

Object object_of(const Scene& s) {
  Object o;
  std::copy_n(s.fn->bounds_lo, 3, o.lo);
  std::copy_n(s.fn->bounds_hi, 3, o.hi);
  return o;
}

// One scene as one Embree object (and with `far_object`, a second one far
// away, so that Embree's BVH has boxes to test: one object is its root
// leaf), with a Field to cast through.
struct Cast {
  explicit Cast(const std::string& text, bool far_object = false)
      : scene(compile_scene(text)), field(field_of(scene)), embree(objects(far_object), 1),
        caster(embree, std::vector<Field*>(far_object ? 2 : 1, field.get()), 20000) {}
  std::vector<Object> objects(bool far_object) const {
    std::vector<Object> v{object_of(scene)};
    if (far_object) v.push_back(Object{{10, 10, 10}, {11, 11, 11}});
    return v;
  }
  // What the reference's caster answers over [t_min, t_max] in the bounds.
  std::optional<RayHit> reference(const Ray& ray, double t_min, double eps = kEps) {
    return testing::cast_in(scene, ray, {eps, 20000, t_min});
  }
  Scene scene;
  std::unique_ptr<Field> field;
  EmbreeScene embree;
  EmbreeCaster caster;
};

const char* const kSphere = "scene main bounds(vec3(-1.2), vec3(1.2)) = x^2 + y^2 + z^2 - 1;";

void expect_same(const EmbreeHit& e, const std::optional<RayHit>& r, const std::string& what) {
  ASSERT_EQ(e.hit, r.has_value()) << what;
  if (!r) return;
  EXPECT_EQ(std::memcmp(&e.t, &r->t, sizeof e.t), 0) << what << ": embree " << e.t << " reference " << r->t;
  EXPECT_EQ(e.capped, r->capped) << what;
}

TEST(EmbreeCallbacks, HitsTheSphereWhereTheReferenceDoes) {
  Cast c(kSphere);
  const Ray ray{{0.3, -0.2, 5}, normalize(Vec3{0, 0, -1})};
  const EmbreeHit h = c.caster.intersect(ray, 0, kEps);
  ASSERT_TRUE(h.hit);
  const double root = 5 - std::sqrt(1 - 0.09 - 0.04);
  EXPECT_NEAR(h.t, root, kEps);
  expect_same(h, c.reference(ray, 0), "front");
  EXPECT_FALSE(c.caster.intersect({{1.5, 0, 5}, {0, 0, -1}}, 0, kEps).hit) << "passes the sphere by";
  EXPECT_GT(c.caster.interval_evals(), 0);
}

TEST(EmbreeCallbacks, GrazingRays) {
  // Tangent to the sphere: f = z'^2 >= 0 along it, 0 only at the touching
  // point, where enclosures hold 0: the bisection's answer, as the reference's.
  Cast c(kSphere);
  const Ray tangent{{0, 1, 5}, {0, 0, -1}};
  const EmbreeHit h = c.caster.intersect(tangent, 0, kEps);
  expect_same(h, c.reference(tangent, 0), "tangent");
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 5, 0.01);
  // Along a face of the bounds (y = 1.2 exactly) and through an edge:
  // Embree's float box must not cull a ray the double clip keeps. The
  // surface y = 1.2 lies on the face.
  Cast face("scene main bounds(vec3(-1.2), vec3(1.2)) = y - 1.2;", true);
  for (const Ray& r : {Ray{{-3, 1.2, 0.1}, {1, 0, 0}}, Ray{{0.3, 1.2, 4}, {0, 0, -1}},
                       Ray{{-3, 1.2, 1.2}, {1, 0, 0}}, Ray{{-3, -1.8, 0.7}, normalize(Vec3{1.8, 3, 0})}}) {
    const EmbreeHit g = face.caster.intersect(r, 0, kEps);
    expect_same(g, face.reference(r, 0), "along the face");
    EXPECT_TRUE(g.hit);
    EXPECT_EQ(face.caster.occluded(r, 0, kEps), g.hit);
    EXPECT_EQ(g.object, 0u);
  }
  // Past the box's edge by a hair more than the double clip allows: no hit.
  EXPECT_FALSE(face.caster.intersect({{-3, 1.2000001, 0.1}, {1, 0, 0}}, 0, kEps).hit);
}

TEST(EmbreeCallbacks, RayStartingInsideMeetsTheFarSide) {
  Cast c(kSphere);
  const Ray ray{{0.1, 0.2, 0}, {1, 0, 0}};
  const EmbreeHit h = c.caster.intersect(ray, 0, kEps);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, std::sqrt(1 - 0.04) - 0.1, kEps);
  expect_same(h, c.reference(ray, 0), "inside");
}

TEST(EmbreeCallbacks, TnearAndTfarClipTheBisection) {
  Cast c(kSphere);
  const Ray ray{{0, 0, 5}, {0, 0, -1}};  // surface at t = 4 and t = 6
  // tnear past the front surface: the back one, as the reference's t_min.
  const EmbreeHit back = c.caster.intersect(ray, 4.5, kEps);
  ASSERT_TRUE(back.hit);
  EXPECT_NEAR(back.t, 6, kEps);
  expect_same(back, c.reference(ray, 4.5), "tnear 4.5");
  EXPECT_FALSE(c.caster.intersect(ray, 6.5, kEps).hit) << "tnear past both";
  // tfar before the surface: a miss; past it: the front surface.
  EXPECT_FALSE(c.caster.intersect(ray, 0, kEps, 3.9).hit);
  const EmbreeHit front = c.caster.intersect(ray, 0, kEps, 4.2);
  ASSERT_TRUE(front.hit);
  EXPECT_NEAR(front.t, 4, kEps);
  EXPECT_LE(front.t, 4.2);
  // A [tnear, tfar] window inside the solid holds no surface.
  EXPECT_FALSE(c.caster.intersect(ray, 4.5, kEps, 5.5).hit);
  EXPECT_FALSE(c.caster.occluded(ray, 4.5, kEps, 5.5));
}

TEST(EmbreeCallbacks, OcclusionIsWhetherTheRayHits) {
  Cast c(kSphere);
  EXPECT_TRUE(c.caster.occluded({{0, 0, 5}, {0, 0, -1}}, 0, 0x1p-10));
  EXPECT_FALSE(c.caster.occluded({{0, 0, 5}, {0, 0, 1}}, 0, 0x1p-10)) << "pointing away";
  EXPECT_FALSE(c.caster.occluded({{0, 0, 5}, {0, 0, -1}}, 6.5, 0x1p-10)) << "tnear past the sphere";
  // Over a fan of rays through the sphere's edge: occluded <=> a hit.
  int hits = 0;
  for (int k = 0; k < 200; ++k) {
    const Ray r{{-3, 0.95 + 0.0005 * k, 0.2}, {1, 0, 0}};
    const bool hit = c.caster.intersect(r, 0, 0x1p-10).hit;
    EXPECT_EQ(c.caster.occluded(r, 0, 0x1p-10), hit) << k;
    hits += hit;
  }
  EXPECT_GT(hits, 0);
  EXPECT_LT(hits, 200);
}

TEST(EmbreeCallbacks, PacketsAnswerWhatSingleRaysAnswer) {
  Cast c("scene main bounds(vec3(-1.5), vec3(1.5)) = (x^2 + y^2 + z^2 + 0.6)^2 - 2.8 * (x^2 + y^2);");  // a torus
  // Packets of 8, 5 and 1 rays; hits, misses, grazing and outside the bounds.
  std::vector<Ray> rays;
  for (int k = 0; k < 8; ++k) rays.push_back({{-1.4 + 0.37 * k, 0.05 * k, 4}, normalize(Vec3{0.01 * k, 0, -1})});
  rays.push_back({{0, 5, 5}, {0, 0, -1}});     // misses the bounds
  rays.push_back({{0, 0, 4}, {0, 0, -1}});     // through the hole
  rays.push_back({{0, 0, 0}, {1, 0, 0}});      // starts in the hole
  rays.push_back({{1.1, 0, 0}, {0, 1, 0}});    // starts inside the tube
  rays.push_back({{-4, 0.5, 0.3}, {1, 0, 0}});
  for (std::size_t n : {8u, 5u, 1u}) {
    for (std::size_t first = 0; first + n <= rays.size(); first += n) {
      std::vector<EmbreeHit> packet(n);
      c.caster.intersect8({rays.data() + first, n}, 0, kEps, packet);
      for (std::size_t k = 0; k < n; ++k) {
        const EmbreeHit one = c.caster.intersect(rays[first + k], 0, kEps);
        const std::string what = "packet of " + std::to_string(n) + ", ray " + std::to_string(first + k);
        ASSERT_EQ(packet[k].hit, one.hit) << what;
        EXPECT_EQ(std::memcmp(&packet[k].t, &one.t, sizeof one.t), 0) << what;
        expect_same(one, c.reference(rays[first + k], 0), what);
      }
    }
  }
}

TEST(EmbreeCallbacks, CapAnswersAsTheReference) {
  Cast c(kSphere);
  EmbreeScene& s = c.embree;
  EmbreeCaster capped(s, {c.field.get()}, 3);
  const Ray ray{{0.3, 0.1, 5}, {0, 0, -1}};
  const EmbreeHit h = capped.intersect(ray, 0, kEps);
  const std::optional<RayHit> r = testing::cast_in(c.scene, ray, {kEps, 3, 0});
  expect_same(h, r, "cap 3");
  EXPECT_TRUE(h.capped);
}

void expect_same_bits(const image::Image& a, const image::Image& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  const bool same = a.rgba == b.rgba && a.depth.size() == b.depth.size() &&
                    std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0 &&
                    a.normal == b.normal && a.material == b.material;
  EXPECT_TRUE(same) << what;
}

driver::SceneJob paper_job(const std::string& relative, std::unique_ptr<driver::Compilation>& keep, int w, int h) {
  keep = driver::compile_file(std::string(CSG_SOURCE_DIR) + "/" + relative, {});
  EXPECT_TRUE(keep->ok()) << relative;
  const ir::Function* fn = driver::select_scene(*keep, "main");
  EXPECT_NE(fn, nullptr);
  return driver::scene_job(*keep->module, *fn, w, h);
}

TEST(EmbreeRenderer, PacketsSingleRaysThreadsAndTheReferenceGiveOneImage) {
  // 27x17: a partial packet ends every row; every effect on, so shadow
  // (rtcOccluded1), reflected and transparency rays are all Embree's.
  for (const char* path : {"examples/paper/fig6c_bretzel_torus_shadows.csg", "examples/paper/fig7_tangle_sphere.csg"}) {
    std::unique_ptr<driver::Compilation> keep;
    driver::SceneJob job = paper_job(path, keep, 27, 17);
    job.effects.shadows = true;
    job.effects.reflections = 1;
    job.effects.transparency = 0.3;
    EmbreeOptions packets;
    packets.threads = 1;
    EmbreeStats st;
    const image::Image a = driver::render_with_embree(job, packets, &st);
    EXPECT_EQ(st.primary_rays, 27 * 17);
    EXPECT_GT(st.rays, st.primary_rays);
    EmbreeOptions single = packets;
    single.packets = false;
    expect_same_bits(a, driver::render_with_embree(job, single), std::string(path) + ": single rays");
    EmbreeOptions two = packets;
    two.threads = 2;
    expect_same_bits(a, driver::render_with_embree(job, two), std::string(path) + ": 2 threads");
    expect_same_bits(a, driver::render_with_reference(job, nullptr, 1), std::string(path) + ": the reference");
  }
}

TEST(EmbreeRenderer, RegistryEntry) {
  const driver::Renderer* r = driver::find_renderer("embree");
  ASSERT_NE(r, nullptr);
  EXPECT_FALSE(r->single_precision);
  std::string why;
  EXPECT_TRUE(r->available({}, &why)) << why;
}

}  // namespace
}  // namespace csg::render
