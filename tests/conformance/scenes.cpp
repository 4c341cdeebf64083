#include "tests/conformance/scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace csg::conformance {

render::Effects effects_of(const ExampleScene& e) {
  render::Effects fx;
  std::istringstream in(e.render_flags);
  std::string w;
  while (in >> w) {
    if (w == "--shadows") fx.shadows = true;
    else if (w == "--reflections") in >> fx.reflections;
    else if (w == "--transparency") in >> fx.transparency;
  }
  return fx;
}

Scene compile_text(const std::string& text, const std::string& scene) { return test::compile_text_scene(text, scene); }

Scene compile_example(const std::string& relative, const std::string& scene) {
  return test::compile_scene(relative, scene);
}

driver::SceneJob job_for(const Scene& s, int size, double eps) {
  driver::SceneJob job = driver::scene_job(s.module(), *s.fn, size, size);
  job.eps = eps;
  return job;
}

std::optional<render::Span> box_span(const render::Ray& r, render::Vec3 lo, render::Vec3 hi) {
  const double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
  return render::clip_to_box(r, l, h, 0);
}

namespace {
double comp(render::Vec3 v, int i) { return i == 0 ? v.x : i == 1 ? v.y : v.z; }
}  // namespace

double Quadric::f(const render::Ray& r, double t) const {
  double v = -s;
  for (int i = 0; i < 3; ++i) {
    const double u = comp(r.origin, i) + t * comp(r.dir, i) - q[i];
    v += k[i] * u * u;
  }
  return v;
}
double Quadric::slope(const render::Ray& r, double t) const {
  double v = 0;
  for (int i = 0; i < 3; ++i) v += 2 * k[i] * (comp(r.origin, i) + t * comp(r.dir, i) - q[i]) * comp(r.dir, i);
  return v;
}
double Quadric::spread(const render::Ray& r, double t) const {
  double v = 0;
  for (int i = 0; i < 3; ++i)
    v += std::fabs(2 * k[i] * (comp(r.origin, i) + t * comp(r.dir, i) - q[i]) * comp(r.dir, i));
  return v;
}
double Quadric::curvature(const render::Ray& r) const {
  double v = 0;
  for (int i = 0; i < 3; ++i) v += k[i] * comp(r.dir, i) * comp(r.dir, i);
  return v;
}
render::Vec3 Quadric::gradient(render::Vec3 p) const {
  return {2 * k[0] * (p.x - q[0]), 2 * k[1] * (p.y - q[1]), 2 * k[2] * (p.z - q[2])};
}
std::optional<double> Quadric::first_root(const render::Ray& r, double t0, double t1) const {
  const double a = curvature(r), b = slope(r, 0), c = f(r, 0);
  const double disc = b * b - 4 * a * c;
  if (a == 0 || disc < 0) return std::nullopt;
  const double qq = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // the stable pair
  double lo = qq / a, hi = c / qq;
  if (lo > hi) std::swap(lo, hi);
  const double root = f(r, t0) <= 0 ? hi : lo;
  if (root < t0 || root > t1) return std::nullopt;
  return root;
}
double Quadric::min_on(const render::Ray& r, double t0, double t1, double& where) const {
  const double a = curvature(r);
  where = a > 0 ? std::clamp(-slope(r, 0) / (2 * a), t0, t1) : t0;
  return f(r, where);
}

}  // namespace csg::conformance
