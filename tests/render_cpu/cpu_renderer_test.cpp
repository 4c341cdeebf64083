// The cpu renderer (runtime/render/cpu): the same bits for any thread count,
// the reference's bits with region culling off, the reference's hits up to
// epsilon with it on, and specialized Fields used only inside their region.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "compiler/driver/renderers.hpp"
#include "compiler/ir/interpreter_field.hpp"
#include "runtime/render/core/ray_clip.hpp"
#include "runtime/render/cpu/packet_caster.hpp"
#include "runtime/render/cpu/render_cpu.hpp"

#include "tests/support/compile_example.hpp"

namespace csg::render {
namespace {

using Compiled = test::CompiledScene;

Compiled compile(const std::string& relative) { return test::compile_scene(relative, "main"); }

driver::SceneJob job_of(const Compiled& c, int w, int h) { return driver::scene_job(*c.comp->module, *c.fn, w, h); }

void expect_same_bits(const image::Image& a, const image::Image& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  int differ = 0;
  for (int j = 0; j < a.height; ++j)
    for (int i = 0; i < a.width; ++i) {
      const std::size_t k = a.index(i, j);
      bool same = a.material[k] == b.material[k] && std::memcmp(&a.depth[k], &b.depth[k], sizeof(float)) == 0 &&
                  std::memcmp(&a.rgba[4 * k], &b.rgba[4 * k], 4 * sizeof(float)) == 0 &&
                  std::memcmp(&a.normal[3 * k], &b.normal[3 * k], 3 * sizeof(float)) == 0;
      if (!same && differ++ < 5) ADD_FAILURE() << what << ": pixel " << i << "," << j << " differs";
    }
  EXPECT_EQ(differ, 0) << what;
}

const char* const kScenes[] = {
    "examples/paper/fig6c_bretzel_torus_shadows.csg", "examples/paper/fig7_tangle_sphere.csg",
    "examples/paper/fig2_cube_sphere_difference.csg", "examples/paper/fig5_icos.csg",
    "examples/paper/fig6a_multiple_unions_reflect.csg"};

TEST(CpuRenderer, ThreadCountDoesNotChangeBits) {
  // 50x37: tiles of 16 leave partial tiles on both edges; every effect on.
  Compiled c = compile("examples/paper/fig6c_bretzel_torus_shadows.csg");
  ASSERT_NE(c.fn, nullptr);
  driver::SceneJob job = job_of(c, 50, 37);
  job.effects.shadows = true;
  job.effects.reflections = 1;
  job.effects.transparency = 0.3;
  for (bool float_boxes : {true, false}) {
    CpuOptions one;
    one.threads = 1;
    one.float_boxes = float_boxes;
    const image::Image ref = driver::render_with_cpu(job, one);
    for (unsigned threads : {2u, 3u}) {
      CpuOptions o = one;
      o.threads = threads;
      expect_same_bits(ref, driver::render_with_cpu(job, o),
                       std::to_string(threads) + " threads, float boxes " + std::to_string(float_boxes));
    }
  }
}

TEST(CpuRenderer, FloatPacketsGiveTheHitsOfSingleRays) {
  // Each lane's float box and the VM's 8-lane evaluation are per lane: a ray
  // gets the same answer and the same evaluations in a packet of 8, or in one
  // cast of all the rays (lanes refilled as rays finish), as alone.
  Compiled c = compile("examples/paper/fig7_tangle_sphere.csg");
  ASSERT_NE(c.fn, nullptr);
  const driver::SceneJob job = job_of(c, 32, 32);
  const SceneDesc desc = ir::describe_scene(*c.comp->module, *c.fn);
  const CameraFrame frame = camera_frame(job.camera);
  for (driver::CpuEval eval : {driver::CpuEval::Vm, driver::CpuEval::Interp}) {
    const auto field = driver::cpu_field(job, eval);
    cpu::PacketCaster packet(true), single(true);
    std::vector<cpu::LaneRay> lanes;
    for (int j = 0; j < job.height; ++j)
      for (int i = 0; i < job.width; ++i) {
        const Ray ray = primary_ray(frame, job.width, job.height, i, j);
        if (auto span = clip_to_box(ray, desc.bounds_lo, desc.bounds_hi, 0))
          lanes.push_back({ray, span->t0, span->t1, job.max_steps});
      }
    int hits = 0, differ = 0;
    std::vector<cpu::LaneResult> all(lanes.size());
    packet.cast(*field, lanes, job.eps, all);
    for (std::size_t g = 0; g + cpu::kLanes <= lanes.size(); g += cpu::kLanes) {
      cpu::LaneResult out[cpu::kLanes];
      packet.cast(*field, {&lanes[g], cpu::kLanes}, job.eps, {out, cpu::kLanes});
      for (std::size_t k = 0; k < cpu::kLanes; ++k) {
        cpu::LaneResult one;
        single.cast(*field, {&lanes[g + k], 1}, job.eps, {&one, 1});
        hits += one.hit;
        if (one.hit != out[k].hit || one.t != out[k].t || one.evals != out[k].evals) ++differ;
        const cpu::LaneResult& many = all[g + k];
        if (one.hit != many.hit || one.t != many.t || one.evals != many.evals) ++differ;
      }
    }
    EXPECT_GT(hits, 100);
    EXPECT_EQ(differ, 0) << (eval == driver::CpuEval::Vm ? "vm" : "interp");
  }
}

// Each scene's 40x40 job with shadows at the default cap and at a cap of
// 12 (which caps many rays), given to check(path, job).
template <class Paths, class Check> void for_capped_jobs(const Paths& paths, Check check) {
  for (const char* path : paths) {
    Compiled c = compile(path);
    ASSERT_NE(c.fn, nullptr);
    for (int max_steps : {20000, 12}) {
      driver::SceneJob job = job_of(c, 40, 40);
      job.max_steps = max_steps;
      job.effects.shadows = true;
      check(std::string(path) + " max_steps " + std::to_string(max_steps), job);
    }
  }
}

TEST(CpuRenderer, CutFacesAreTheReferenceOnes) {
  // Three cylinders cut by the box (docs/rendering.md, step 1): a tile's
  // rays decided together (hull first, then one batch) answer as the
  // reference does ray by ray; region culling never drops one, as the cut
  // faces are decided before any region is.
  Compiled c = compile("examples/paper/fig2_cylinders_union.csg");
  ASSERT_NE(c.fn, nullptr);
  const driver::SceneJob job = job_of(c, 40, 40);
  const image::Image ref = driver::render_with_reference(job, nullptr);
  CpuOptions o;
  o.region_cull = false;
  o.float_boxes = false;
  expect_same_bits(ref, driver::render_with_cpu(job, o, nullptr), "no culling, double boxes");
  for (const bool float_boxes : {false, true}) {
    o.region_cull = true;
    o.float_boxes = float_boxes;
    const image::Image cpu = driver::render_with_cpu(job, o, nullptr);
    int faces = 0;
    for (std::size_t p = 0; p < ref.depth.size(); ++p) {
      const float* n = &ref.normal[3 * p];
      if (std::fabs(n[0]) != 1 && std::fabs(n[1]) != 1 && std::fabs(n[2]) != 1) continue;  // not a cut face
      ++faces;
      EXPECT_EQ(cpu.depth[p], ref.depth[p]) << "pixel " << p << (float_boxes ? " float" : " double");
      EXPECT_EQ(cpu.material[p], ref.material[p]) << "pixel " << p;
    }
    EXPECT_GT(faces, 40 * 40 / 20);  // 149 of 1600
  }
}

TEST(CpuRenderer, LookaheadChangesNoAnswerNorCount) {
  // The idle lanes' boxes only answer steps early: the same image, the same
  // evaluations and the same capped rays as without.
  const char* const scenes[] = {"examples/paper/fig7_tangle_sphere.csg", "examples/paper/fig6c_bretzel_torus_shadows.csg"};
  for_capped_jobs(scenes, [](const std::string& where, driver::SceneJob& job) {
    job.effects.reflections = 1;
    for (bool cull : {true, false}) {
      CpuOptions on;
      on.threads = 1;
      on.float_boxes = true;
      on.region_cull = cull;
      CpuOptions off = on;
      off.lookahead = false;
      CpuStats with, without;
      const std::string what = where + " cull " + std::to_string(cull);
      expect_same_bits(driver::render_with_cpu(job, on, &with, driver::CpuEval::Vm),
                       driver::render_with_cpu(job, off, &without, driver::CpuEval::Vm), what);
      EXPECT_EQ(with.interval_evals, without.interval_evals) << what;
      EXPECT_EQ(with.capped_rays, without.capped_rays) << what;
      if (job.max_steps == 12) {
        EXPECT_GT(with.capped_rays, 0) << what;
      }
    }
  });
}

TEST(CpuRenderer, WithoutCullingIsTheReferenceBitForBit) {
  // Region culling off, the packets bisect each ray's whole span: the same
  // tree, the same answers, the same shading as the reference renderer.
  for_capped_jobs(kScenes, [](const std::string& what, const driver::SceneJob& job) {
    CpuOptions o;
    o.region_cull = false;
    o.float_boxes = false;
    CpuStats cs;
    RenderStats rs;
    const image::Image cpu = driver::render_with_cpu(job, o, &cs);
    const image::Image ref = driver::render_with_reference(job, &rs);
    expect_same_bits(ref, cpu, what);
    EXPECT_EQ(cs.interval_evals, rs.interval_evals) << what;
    EXPECT_EQ(cs.capped_primary, rs.capped_primary) << what;
    EXPECT_EQ(cs.rays, rs.rays) << what;
  });
}

TEST(CpuRenderer, CullingKeepsTheReferenceHitsUpToEpsilon) {
  // Culling changes where the per-ray leaves fall, so an answer may move
  // within the band where the enclosure of an eps leaf holds 0 (tangle's
  // dependency problem: up to 40 eps at 48x48), but never past the
  // surface: never later than a 2^-24 reference by more than eps.
  for (const char* path : kScenes)
    for (bool float_boxes : {false, true}) {
    const std::string what = std::string(path) + (float_boxes ? " float boxes" : " double boxes");
    Compiled c = compile(path);
    ASSERT_NE(c.fn, nullptr);
    driver::SceneJob job = job_of(c, 48, 48);
    driver::SceneJob fine_job = job;
    fine_job.eps = 0x1p-24;
    CpuStats cs, plain;
    const image::Image ref = driver::render_with_reference(job);
    const image::Image fine = driver::render_with_reference(fine_job);
    CpuOptions on;
    on.float_boxes = float_boxes;
    const image::Image cpu = driver::render_with_cpu(job, on, &cs);
    CpuOptions off = on;
    off.region_cull = false;
    driver::render_with_cpu(job, off, &plain);
    int mask = 0, moved = 0, late = 0, hits = 0;
    for (std::size_t k = 0; k < ref.material.size(); ++k) {
      const bool hr = ref.material[k] != image::kNoMaterial, hc = cpu.material[k] != image::kNoMaterial;
      if (hr != hc) ++mask;
      if (!hr || !hc) continue;
      ++hits;
      const double tr = double(ref.depth[k]), tc = double(cpu.depth[k]), tf = double(fine.depth[k]);
      const double rounding = 0x1p-20 * tr;
      if (std::fabs(tc - tr) > 2 * job.eps + rounding) ++moved;
      if (fine.material[k] != image::kNoMaterial && tc > tf + job.eps + rounding) ++late;
    }
    EXPECT_LE(mask, 2) << what;
    EXPECT_EQ(late, 0) << what;
    EXPECT_LE(moved, hits / 25) << what;  // measured: 16 of ~780 on tangle
    EXPECT_EQ(cs.capped_primary, 0) << what;
    // Whole regions proved empty: fewer per-ray evaluations than without.
    EXPECT_GT(cs.regions_culled, 0) << what;
    EXPECT_LT(cs.interval_evals, plain.interval_evals) << what;
  }
}

// A Field that records every box evaluated on a specialized copy outside
// the region it was specialized for.
class RegionCheckingField final : public Field {
 public:
  RegionCheckingField(std::unique_ptr<Field> inner, const Region* region, int* violations, int* specializations)
      : inner_(std::move(inner)), violations_(violations), specializations_(specializations) {
    if (region) region_ = *region, has_region_ = true;
  }
  std::unique_ptr<Field> clone() const override {
    return std::make_unique<RegionCheckingField>(inner_->clone(), has_region_ ? &region_ : nullptr, violations_,
                                                 specializations_);
  }
  std::unique_ptr<Field> specialize(const Region& r) const override {
    ++*specializations_;
    check({r.lo[0], r.hi[0]}, {r.lo[1], r.hi[1]}, {r.lo[2], r.hi[2]});
    return std::make_unique<RegionCheckingField>(inner_->specialize(r), &r, violations_, specializations_);
  }
  // Always: the regions are what this test checks, whatever the inner Field prunes.
  bool specializable() const override { return true; }
  void set_inputs(double t, std::span<const double> params) override { inner_->set_inputs(t, params); }
  void points(PointBatch<double> p, std::span<double> out) override {
    for (std::size_t i = 0; i < p.size(); ++i) check({p.x[i], p.x[i]}, {p.y[i], p.y[i]}, {p.z[i], p.z[i]});
    inner_->points(p, out);
  }
  void points(PointBatch<float> p, std::span<float> out) override { inner_->points(p, out); }
  void boxes(BoxBatch<double> b, std::span<ia::Interval<double>> out) override {
    for (std::size_t i = 0; i < b.size(); ++i)
      check({b.x[i].lo, b.x[i].hi}, {b.y[i].lo, b.y[i].hi}, {b.z[i].lo, b.z[i].hi});
    inner_->boxes(b, out);
  }
  void boxes(BoxBatch<float> b, std::span<ia::Interval<float>> out) override {
    // A float box belongs to the region narrowed outward to float.
    for (std::size_t i = 0; i < b.size(); ++i)
      check({b.x[i].lo, b.x[i].hi}, {b.y[i].lo, b.y[i].hi}, {b.z[i].lo, b.z[i].hi}, true);
    inner_->boxes(b, out);
  }
  void gradients(PointBatch<double> p, std::span<FieldGradient<double>> out) override { inner_->gradients(p, out); }
  void gradients(PointBatch<float> p, std::span<FieldGradient<float>> out) override { inner_->gradients(p, out); }
  void surface_points(PointBatch<double> p, std::span<double> out) override {
    for (std::size_t i = 0; i < p.size(); ++i) check({p.x[i], p.x[i]}, {p.y[i], p.y[i]}, {p.z[i], p.z[i]});
    inner_->surface_points(p, out);
  }
  void materials(PointBatch<double> p, std::span<double> out) override {
    for (std::size_t i = 0; i < p.size(); ++i) check({p.x[i], p.x[i]}, {p.y[i], p.y[i]}, {p.z[i], p.z[i]});
    inner_->materials(p, out);
  }

 private:
  struct Range {
    double lo, hi;
  };
  void check(Range x, Range y, Range z, bool in_float = false) const {
    if (!has_region_) return;
    const Range r[3] = {x, y, z};
    for (int k = 0; k < 3; ++k) {
      const double lo = in_float ? double{ia::float_down(region_.lo[k])} : region_.lo[k];
      const double hi = in_float ? double{ia::float_up(region_.hi[k])} : region_.hi[k];
      if (!(r[k].lo >= lo && r[k].hi <= hi)) {
        ++*violations_;
        return;
      }
    }
  }
  std::unique_ptr<Field> inner_;
  Region region_{};
  bool has_region_ = false;
  int* violations_;
  int* specializations_;
};

TEST(CpuRenderer, SpecializedFieldsAreUsedOnlyInsideTheirRegion) {
  Compiled c = compile("examples/paper/fig7_tangle_sphere.csg");
  ASSERT_NE(c.fn, nullptr);
  const driver::SceneJob job = job_of(c, 40, 40);
  const SceneDesc desc = ir::describe_scene(*c.comp->module, *c.fn);
  int violations = 0, specializations = 0;
  RegionCheckingField field(ir::interpreter_field(*c.comp->module, *c.fn), nullptr, &violations,
                            &specializations);
  CpuOptions on, off;
  on.threads = off.threads = 1;
  off.specialize = false;
  CpuStats st;
  const image::Image specialized = render_cpu(field, desc, job, on, &st);
  EXPECT_EQ(violations, 0);
  EXPECT_GT(specializations, 0);
  EXPECT_EQ(st.specializations, specializations);
  specializations = 0;
  // The interpreter's specialization is a clone: the same bits either way.
  expect_same_bits(render_cpu(field, desc, job, off), specialized, "specialize on vs off");
  EXPECT_EQ(specializations, 0);
  // --refine's boxes and points at a leaf stay inside the leaf's region too.
  CpuOptions refine = on;
  refine.refine = true;
  render_cpu(field, desc, job, refine, &st);
  EXPECT_EQ(violations, 0);
  EXPECT_GT(st.refined_primary, 0);
}

}  // namespace
}  // namespace csg::render
