#pragma once
// Helpers for the renderer tests: scenes compiled from .csg text, and exact
// intersections with axis-aligned quadrics sum k_i (p_i - q_i)^2 - s.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "compiler/driver/driver.hpp"
#include "compiler/driver/renderers.hpp"
#include "compiler/ir/interpreter_field.hpp"
#include "runtime/render/reference/ray_cast.hpp"
#include "runtime/render/reference/render_reference.hpp"

namespace csg::render::testing {

struct Scene {
  std::unique_ptr<driver::Compilation> compilation;
  const ir::Function* fn = nullptr;
  const ir::Module& module() const { return *compilation->module; }
};

inline Scene compile_scene(const std::string& text) {
  Scene s;
  s.compilation = driver::compile_text("test.csg", text, {});
  EXPECT_TRUE(s.compilation->ok()) << text;
  if (s.compilation->ok()) s.fn = driver::select_scene(*s.compilation, "main");
  return s;
}

using driver::SceneJob;

inline SceneJob job_for(const Scene& s, int size, double eps = 0x1p-16) {
  SceneJob job = driver::scene_job(s.module(), *s.fn, size, size);
  job.eps = eps;
  return job;
}

// The reference renderer over the interpreter, as the registry runs it.
inline image::Image render_reference(const SceneJob& job, RenderStats* stats = nullptr, unsigned threads = 0) {
  return driver::render_with_reference(job, stats, threads);
}

// The scene's interpreter Field (default params, t = 0).
inline std::unique_ptr<Field> field_of(const Scene& s) { return ir::interpreter_field(s.module(), *s.fn); }

inline std::optional<RayHit> cast_in(const Scene& s, const Ray& ray, const CastOptions& options) {
  return cast_ray(ray, *field_of(s), s.fn->bounds_lo, s.fn->bounds_hi, options);
}

// f(p) = sum k_i (p_i - q_i)^2 - s: convex along every ray, which gives the
// bounds the tests use.
struct Quadric {
  double k[3], q[3], s;

  double along(const Ray& r, double t, int i) const {
    const double o[3] = {r.origin.x, r.origin.y, r.origin.z}, d[3] = {r.dir.x, r.dir.y, r.dir.z};
    return o[i] + t * d[i] - q[i];
  }
  static double dir(const Ray& r, int i) { return i == 0 ? r.dir.x : i == 1 ? r.dir.y : r.dir.z; }
  double f(const Ray& r, double t) const {
    double v = -s;
    for (int i = 0; i < 3; ++i) v += k[i] * along(r, t, i) * along(r, t, i);
    return v;
  }
  // d/dt f along the ray.
  double slope(const Ray& r, double t) const {
    double v = 0;
    for (int i = 0; i < 3; ++i) v += 2 * k[i] * along(r, t, i) * dir(r, i);
    return v;
  }
  // sum |d/dt of each term|: how fast the natural interval extension of the
  // sum widens per unit of segment length (each squared term is tight).
  double spread(const Ray& r, double t) const {
    double v = 0;
    for (int i = 0; i < 3; ++i) v += std::fabs(2 * k[i] * along(r, t, i) * dir(r, i));
    return v;
  }
  double curvature(const Ray& r) const {  // A of f(t) = A t^2 + B t + C
    double v = 0;
    for (int i = 0; i < 3; ++i) v += k[i] * dir(r, i) * dir(r, i);
    return v;
  }
  Vec3 gradient(Vec3 p) const {
    return {2 * k[0] * (p.x - q[0]), 2 * k[1] * (p.y - q[1]), 2 * k[2] * (p.z - q[2])};
  }
  // The first sign change of f on [t0, t1] (docs/rendering.md: a camera
  // inside sees the far side), or nullopt.
  std::optional<double> first_root(const Ray& r, double t0, double t1) const {
    const double a = curvature(r);
    const double b = slope(r, 0);
    const double c = f(r, 0);
    const double disc = b * b - 4 * a * c;
    if (a == 0 || disc < 0) return std::nullopt;
    const double sq = std::sqrt(disc);
    // The stable pair of roots.
    const double qq = -0.5 * (b + std::copysign(sq, b));
    double lo = qq / a, hi = c / qq;
    if (lo > hi) std::swap(lo, hi);
    double root = f(r, t0) <= 0 ? hi : lo;
    if (root < t0 || root > t1) return std::nullopt;
    return root;
  }
  // min of f over [t0, t1] and where it is.
  double min_on(const Ray& r, double t0, double t1, double& where) const {
    const double a = curvature(r);
    where = a > 0 ? std::clamp(-slope(r, 0) / (2 * a), t0, t1) : t0;
    return f(r, where);
  }
};

// Reference vs analytic over every pixel of the job's image.
struct AnalyticReport {
  int pixels = 0, hits = 0, exempt = 0, mask_errors = 0, depth_errors = 0, normal_errors = 0;
  double worst_depth_ratio = 0;  // max |t - t*| / tolerance
};

AnalyticReport check_against_quadric(const SceneJob& job, const Quadric& quad);

}  // namespace csg::render::testing
