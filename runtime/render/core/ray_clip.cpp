#include "runtime/render/core/ray_clip.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace csg::render {

std::optional<Span> clip_to_box(const Ray& ray, const double lo[3], const double hi[3], double t_min) {
  const double o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  const double d[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
  double t0 = t_min, t1 = HUGE_VAL;
  int entry_axis = -1;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::nullopt;
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    if (a > t0) {
      t0 = a;
      entry_axis = k;
    }
    t1 = std::min(t1, b);
  }
  if (!(t0 <= t1)) return std::nullopt;
  Span s{t0, t1};
  if (entry_axis >= 0) {
    // Entering by the lo face when moving up the axis: its outward normal points down.
    const double n = d[entry_axis] > 0 ? -1.0 : 1.0;
    s.face = Vec3{entry_axis == 0 ? n : 0.0, entry_axis == 1 ? n : 0.0, entry_axis == 2 ? n : 0.0};
  }
  return s;
}

SegmentBox segment_box(const Ray& ray, double a, double b) {
  using I = ia::Interval<double>;
  const I seg = I::of(a, b);
  return {I::point(ray.origin.x) + seg * I::point(ray.dir.x), I::point(ray.origin.y) + seg * I::point(ray.dir.y),
          I::point(ray.origin.z) + seg * I::point(ray.dir.z)};
}

ia::Interval<float> narrow_outward(ia::Interval<double> v) {
  return ia::Interval<float>::of(ia::float_down(v.lo), ia::float_up(v.hi));
}

SegmentBoxF narrow_outward(const SegmentBox& b) { return {narrow_outward(b.x), narrow_outward(b.y), narrow_outward(b.z)}; }

}  // namespace csg::render
