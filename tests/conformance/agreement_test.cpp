// Case 2: glsl agrees with the oracle (embree) on every paper scene (scene
// main) at the same job: 128x128 (the renders case 1 makes), the default eps
// 2^-16; and with the orthographic camera on some paper scenes and the .vm
// models. Embree itself is the interpreter reference renderer's image bit
// for bit on every paper scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include "tests/conformance/probe.hpp"
#include "tests/conformance/scenes.hpp"

namespace csg::conformance {
namespace {

constexpr int kSize = 128;
// Band around a hit in which a differing bisection answer is legitimate: the
// answer of a bisection 16x coarser than eps (a leaf of 16 eps holding 0).
constexpr double kBand = 16;
// A ray that passes this deep inside the solid (scene units, first order)
// crosses the surface in float and in double alike: missing it is a hole.
constexpr double kSolidDepth = 1e-4;
// Caps a few times above the worst measured over the 22 paper scenes
// (llvmpipe; README "Measured"): mask mismatches 5 of 16384 pixels (icos),
// beyond-K depths 3 (sesc), materials 0.9994 (sesc).
constexpr double kMaxMismatchFraction = 0.001;  // 16 pixels at 128x128
constexpr int kMaxBeyondK = 8;
constexpr double kMinSameMaterial = 0.998;

// Renders job (size kSize) on `other` (glsl unless given) and the oracle
// (embree; cached under key) and checks the masks, depths and materials agree
// within the tolerances above ("glsl" below: the other backend).
void expect_agreement(const std::string& id, const driver::SceneJob& job, const std::string& key,
                      const Backend& other = glsl_backend()) {
  require_available(other);
  const image::Image& g = cached_render(other, key, job).img;
  const image::Image& r = cached_render(oracle_backend(), key, job).img;
  ASSERT_EQ(g.width, kSize);
  ASSERT_EQ(r.width, kSize);
  FieldProbe by_glsl(job, other), by_ref(job, oracle_backend());
  const render::CameraFrame frame = render::camera_frame(job.camera);
  const double eps = job.eps, w = kBand * eps;
  int mismatch = 0, illegit = 0, both = 0, same_material = 0, beyond_k = 0, depth_fail = 0;
  double depth_max = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const std::size_t p = g.index(i, j);
      const bool hg = g.hit(i, j), hr = r.hit(i, j);
      const render::Ray ray = render::primary_ray(frame, kSize, kSize, i, j);
      const double tg = g.depth[p], tr = r.depth[p];
      if (hg != hr) {
        ++mismatch;
        const double th = hg ? tg : tr;
        // The hitter's answer must lie in the (widened) eps band of the surface...
        bool legit = (hg ? by_glsl : by_ref).may_hold_zero(ray, th - w, th + w);
        // ...and glsl may not miss a ray that truly enters the solid.
        if (hr && by_ref.solid_inside(ray, th - w, th + 0.05, kSolidDepth)) legit = false;
        if (!legit && illegit++ < 5)
          ADD_FAILURE() << id << " pixel " << i << "," << j << ": only " << (hg ? other.name : oracle_backend().name)
                        << " hits, at t = " << th << ", outside the eps band (or glsl misses solid)";
        continue;
      }
      if (!hg) continue;
      ++both;
      same_material += g.material[p] == r.material[p];
      const double d = std::fabs(tg - tr);
      depth_max = std::max(depth_max, d);
      // Each answer is the midpoint of the first leaf (<= eps) holding 0: at
      // most eps/2 after the root, and before it by the enclosure's excess
      // over a leaf; K = 4 covers both at non-grazing incidence. glsl's trig
      // widening and float rounding move its answer earlier by up to
      // (value margin) / |f'|. Floats add
      // their rounding of t (2^-20 t covers 8 ulps).
      const double fl = 0x1p-20 * std::max(1.0, tr);
      const double slope = std::fabs(by_ref.slope(ray, tr, eps));
      const double wf = by_ref.width(ray, tr - eps / 2, tr + eps / 2);
      const double k_tol = 4 * eps + fl + (wf + by_glsl.value_margin() + by_glsl.rounding_margin(ray, tr)) / slope;
      if (d <= k_tol) continue;
      // Beyond that (grazing rays, level sets of condition scenes): legitimate
      // when the earlier answer is in the band and the later one did not step
      // over solid between them.
      ++beyond_k;
      const bool glsl_early = tg < tr;
      const double early = std::min(tg, tr), late = std::max(tg, tr);
      const bool in_band = (glsl_early ? by_glsl : by_ref).may_hold_zero(ray, early - w, early + w);
      const bool skipped_solid = by_ref.solid_inside(ray, early + w, late - k_tol, kSolidDepth);
      if ((!in_band || skipped_solid) && depth_fail++ < 5)
        ADD_FAILURE() << id << " pixel " << i << "," << j << ": depth " << other.name << " " << tg << " " << oracle_backend().name << " " << tr
                      << (in_band ? "" : ", the earlier answer is outside the eps band")
                      << (skipped_solid ? ", the later one stepped over solid" : "");
    }
  const double n = kSize * kSize;
  const double frac = mismatch / n, mat = both ? same_material / double(both) : 1.0;
  std::printf("AGREE %s %-48s mismatch %.4f (%d, illegit %d) both %d depth_max %.3g beyond_k %d material %.4f\n",
              other.name, id.c_str(), frac, mismatch, illegit, both, depth_max, beyond_k, mat);
  EXPECT_EQ(illegit, 0);
  EXPECT_LE(frac, kMaxMismatchFraction) << "legitimate silhouette differences stay rare";
  EXPECT_EQ(depth_fail, 0);
  // Pixels whose depth differs beyond 4 eps are grazing ones; they stay few.
  EXPECT_LE(beyond_k, kMaxBeyondK) << "beyond K eps stays rare";
  EXPECT_GE(mat, kMinSameMaterial) << "materials differ only along material boundaries";
}

class Agreement : public ::testing::TestWithParam<ExampleScene> {};

TEST_P(Agreement, GlslMatchesTheReference) {
  const ExampleScene& ex = GetParam();
  Scene s = compile_example(ex.file, ex.scene);
  ASSERT_NE(s.fn, nullptr);
  driver::SceneJob job = job_for(s, kSize);
  job.effects = effects_of(ex);  // shares case 1's renders; effects keep geometry (case 5)
  expect_agreement(ex.id(), job, "example|" + ex.id());
}

// Pixels of a and b (same size) that differ in any bit of any channel; the
// first few are reported as failures.
int pixels_not_bit_equal(const image::Image& a, const image::Image& b, const std::string& what) {
  int differ = 0;
  for (int j = 0; j < a.height; ++j)
    for (int i = 0; i < a.width; ++i) {
      const std::size_t p = a.index(i, j);
      const bool same = a.material[p] == b.material[p] &&
                        std::memcmp(&a.depth[p], &b.depth[p], sizeof(float)) == 0 &&
                        std::memcmp(&a.normal[3 * p], &b.normal[3 * p], 3 * sizeof(float)) == 0 &&
                        std::memcmp(&a.rgba[4 * p], &b.rgba[4 * p], 4 * sizeof(float)) == 0;
      if (!same && differ++ < 5)
        ADD_FAILURE() << what << ": pixel " << i << "," << j << " depth " << a.depth[p] << " against " << b.depth[p];
    }
  return differ;
}

// The oracle is the reference renderer over the interpreter, bit for bit:
// the same bisection (render/core) over the same span of the bounds, the
// same shading, with case 1's effects; Embree's float BVH only culls.
// 64x64: bits need no large image (two CPU renders per scene).
TEST_P(Agreement, EmbreeIsTheReferenceBitForBit) {
  constexpr int kBitsSize = 64;
  const ExampleScene& ex = GetParam();
  Scene s = compile_example(ex.file, ex.scene);
  ASSERT_NE(s.fn, nullptr);
  driver::SceneJob job = job_for(s, kBitsSize);
  job.effects = effects_of(ex);
  const Rendered e = embree_backend().render(job);
  const Rendered r = reference_backend().render(job);
  ASSERT_EQ(e.img.width, kBitsSize);
  ASSERT_EQ(r.img.width, kBitsSize);
  EXPECT_EQ(e.capped, r.capped);
  EXPECT_EQ(pixels_not_bit_equal(e.img, r.img, ex.id() + ": embree against reference"), 0);
}

std::string scene_name(const ::testing::TestParamInfo<ExampleScene>& p) { return p.param.id(); }
INSTANTIATE_TEST_SUITE_P(Paper, Agreement, ::testing::ValuesIn(paper_main_scenes()), scene_name);

// The same with the orthographic camera (docs/rendering.md): the default
// camera's eye and view, rays parallel, the view as wide as the bounding
// sphere. Paper scenes and the .vm models (scene main).
class OrthoAgreement : public ::testing::TestWithParam<const char*> {};

driver::SceneJob ortho_job(const Scene& s) {
  driver::SceneJob job = job_for(s, kSize);
  double r2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double half = 0.5 * (s.fn->bounds_hi[a] - s.fn->bounds_lo[a]);
    r2 += half * half;
  }
  job.camera.ortho_width = 2 * std::sqrt(r2);
  return job;
}

TEST_P(OrthoAgreement, GlslMatchesTheReference) {
  const std::string file = GetParam();
  Scene s = compile_example(file, "main");
  ASSERT_NE(s.fn, nullptr);
  expect_agreement("ortho " + file, ortho_job(s), "ortho|" + file);
}

// cpu's default with parallel rays: its rect splits follow the origins' spread.
TEST_P(OrthoAgreement, CpuMatchesTheReference) {
  const std::string file = GetParam();
  Scene s = compile_example(file, "main");
  ASSERT_NE(s.fn, nullptr);
  expect_agreement("ortho cpu " + file, ortho_job(s), "ortho|" + file, cpu_backend());
}

std::string file_name(const ::testing::TestParamInfo<const char*>& p) {
  std::string s = p.param;
  s = s.substr(s.rfind('/') + 1);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}
INSTANTIATE_TEST_SUITE_P(Scenes, OrthoAgreement,
                         ::testing::Values("examples/paper/fig2_cube_sphere_difference.csg",
                                           "examples/paper/fig7_tangle_sphere.csg",
                                           "examples/paper/fig3_citrus_heart_union.csg",
                                           "examples/paper/fig7_superquadric_ellipsoid_difference.csg",
                                           "tests/data/vm/tanglecube.vm", "tests/data/vm/hi.vm",
                                           "tests/data/vm/quarter.vm"),
                         file_name);

// The cut face (docs/rendering.md, step 1): tests/conformance/cut_face_test's
// cylinder clipped by its box, solid (the default) and open, on every backend
// against the oracle, which is itself the reference renderer bit for bit.
class CutFaceAgreement : public ::testing::TestWithParam<const Backend*> {};

TEST_P(CutFaceAgreement, MatchesTheOracle) {
  const Backend& b = *GetParam();
  Scene s = compile_text(kCutCylinderText);
  ASSERT_NE(s.fn, nullptr);
  for (const bool open : {false, true}) {
    driver::SceneJob job = job_for(s, kSize);
    job.open_bounds = open;
    const std::string key = std::string("cut cylinder|") + (open ? "open" : "solid");
    if (&b != &oracle_backend()) {
      expect_agreement(key, job, key, b);
      continue;
    }
    const Rendered& r = cached_render(reference_backend(), key, job);
    EXPECT_EQ(pixels_not_bit_equal(cached_render(b, key, job).img, r.img, key + ": embree against reference"), 0);
  }
}
INSTANTIATE_TEST_SUITE_P(Backends, CutFaceAgreement, ::testing::ValuesIn(all_backends()), BackendName());

// The cpu renderer (its default, and each mode of cpu_modes()) against the
// reference on a handful of paper scenes, with the same tolerances (its
// traits are float's).
using CpuCase = std::tuple<const Backend*, const char*>;
class CpuAgreement : public ::testing::TestWithParam<CpuCase> {};

TEST_P(CpuAgreement, CpuMatchesTheReference) {
  const Backend& b = *std::get<0>(GetParam());
  const std::string file = std::get<1>(GetParam());
  Scene s = compile_example(file, "main");
  ASSERT_NE(s.fn, nullptr);
  const driver::SceneJob job = job_for(s, kSize);
  expect_agreement(file, job, "cpu|" + file, b);
}

std::vector<const Backend*> cpu_and_modes() {
  std::vector<const Backend*> v{&cpu_backend()};
  for (const Backend* b : cpu_modes()) v.push_back(b);
  return v;
}

// A test name of letters, digits and _.
std::string gtest_name(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

std::string cpu_case_name(const ::testing::TestParamInfo<CpuCase>& p) {
  const std::string file = std::get<1>(p.param);
  return gtest_name(std::string(std::get<0>(p.param)->name) + "_" + file.substr(file.rfind('/') + 1));
}
INSTANTIATE_TEST_SUITE_P(Modes, CpuAgreement,
                         ::testing::Combine(::testing::ValuesIn(cpu_and_modes()),
                                            ::testing::Values("examples/paper/fig7_tangle_sphere.csg",
                                                              "examples/paper/fig2_cube_sphere_difference.csg",
                                                              "examples/paper/fig5_sesc.csg")),
                         cpu_case_name);
// The kernel equals the interpreter in double boxes (and in float boxes: the
// same outward float constants), so the cpu renderer over it gives the
// interpreter's image bit for bit, with shadows on. The scenes of
// CpuAgreement's kernel modes (their kernels are built once).
using KernelCase = std::tuple<bool, const char*>;  // float boxes, scene
class KernelImages : public ::testing::TestWithParam<KernelCase> {};

TEST_P(KernelImages, EqualTheInterpreterBitForBit) {
  constexpr int kBitsSize = 64;
  const bool float_boxes = std::get<0>(GetParam());
  const std::string file = std::get<1>(GetParam());
  Scene s = compile_example(file, "main");
  ASSERT_NE(s.fn, nullptr);
  driver::SceneJob job = job_for(s, kBitsSize);
  job.effects.shadows = true;
  Backend interp = cpu_backend(), kernel = cpu_backend();
  interp.options.cpu_eval = driver::CpuEval::Interp;
  kernel.options.cpu_eval = driver::CpuEval::Kernel;
  interp.options.cpu_float = kernel.options.cpu_float = float_boxes;
  const Rendered k = kernel.render(job);
  const Rendered i = interp.render(job);
  ASSERT_EQ(k.img.width, kBitsSize);
  ASSERT_EQ(i.img.width, kBitsSize);
  EXPECT_EQ(k.capped, i.capped);
  EXPECT_EQ(pixels_not_bit_equal(k.img, i.img, file + (float_boxes ? " float" : " double") + ": kernel against interp"),
            0);
}

std::string kernel_case_name(const ::testing::TestParamInfo<KernelCase>& p) {
  const std::string file = std::get<1>(p.param);
  return gtest_name(std::string(std::get<0>(p.param) ? "float_" : "double_") + file.substr(file.rfind('/') + 1));
}
INSTANTIATE_TEST_SUITE_P(Scenes, KernelImages,
                         ::testing::Combine(::testing::Bool(),
                                            ::testing::Values("examples/paper/fig7_tangle_sphere.csg",
                                                              "examples/paper/fig2_cube_sphere_difference.csg")),
                         kernel_case_name);

// Over the compiled kernel: two scenes (a kernel build costs seconds of the C++ compiler).
INSTANTIATE_TEST_SUITE_P(KernelModes, CpuAgreement,
                         ::testing::Combine(::testing::ValuesIn(kernel_modes()),
                                            ::testing::Values("examples/paper/fig7_tangle_sphere.csg",
                                                              "examples/paper/fig2_cube_sphere_difference.csg")),
                         cpu_case_name);

}  // namespace
}  // namespace csg::conformance
