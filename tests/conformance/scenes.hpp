#pragma once
// Scenes for the conformance cases: .csg text or example files compiled to
// IR, the jobs that frame them, and exact ray intersections to test against.
#include <optional>
#include <string>

#include "compiler/driver/driver.hpp"
#include "compiler/driver/render_setup.hpp"
#include "runtime/render/reference/ray_cast.hpp"
#include "runtime/render/core/render_job.hpp"
#include "tests/support/compile_example.hpp"

namespace csg::conformance {

using Scene = test::CompiledScene;

// ADD_FAILUREs (fn stays null) when it does not compile.
Scene compile_text(const std::string& text, const std::string& scene = "main");
Scene compile_example(const std::string& relative, const std::string& scene);

// The example scenes (tests/support: listing, render-flags, render-skip).
using test::ExampleScene;
using test::paper_main_scenes;
using test::rendered_example_scenes;
using test::hyperfun_example_scenes;
// The effects its file's `// render-flags:` line asks for (--shadows,
// --reflections N, --transparency A).
render::Effects effects_of(const ExampleScene& e);

driver::SceneJob job_for(const Scene& s, int size, double eps = 0x1p-16);

// An infinite cylinder along z (radius 1) clipped by its box [-2, 2]^3,
// painted material 1 ("red"): with solid bounds it shows its cut discs
// (docs/rendering.md, step 1; cut_face_test, CutFaceAgreement).
inline constexpr const char* kCutCylinderText =
    "let red = material(color: vec3(0.9, 0.2, 0.2));\n"
    "scene main bounds(vec3(-2), vec3(2)) = paint(x^2 + y^2 - 1, red);\n";

// The part of the ray inside the box [lo, hi], t >= 0.
std::optional<render::Span> box_span(const render::Ray& r, render::Vec3 lo, render::Vec3 hi);

// f = sum k_i (p_i - q_i)^2 - s along a ray: f(t) = A t^2 + B t + C.
struct Quadric {
  double k[3], q[3], s;
  double f(const render::Ray& r, double t) const;
  double slope(const render::Ray& r, double t) const;   // df/dt
  double spread(const render::Ray& r, double t) const;  // sum |d/dt of each term|
  double curvature(const render::Ray& r) const;         // A
  render::Vec3 gradient(render::Vec3 p) const;
  // The first sign change on [t0, t1] (inside at t0: the exit).
  std::optional<double> first_root(const render::Ray& r, double t0, double t1) const;
  // min of f on [t0, t1], and where.
  double min_on(const render::Ray& r, double t0, double t1, double& where) const;
};

}  // namespace csg::conformance
