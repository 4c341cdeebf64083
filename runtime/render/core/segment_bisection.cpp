#include "runtime/render/core/segment_bisection.hpp"

#include <cmath>

namespace csg::render {

namespace {
using I = ia::Interval<double>;

// The ray's coordinate over [a, b]: o + [a, b] d, outward rounded.
I coordinate(double o, double d, I seg) { return I::point(o) + seg * I::point(d); }
}  // namespace

bool segment_may_hold_zero(Field& field, const Ray& ray, double a, double b) {
  const I seg = I::of(a, b);
  I f = field.box(coordinate(ray.origin.x, ray.dir.x, seg), coordinate(ray.origin.y, ray.dir.y, seg),
                  coordinate(ray.origin.z, ray.dir.z, seg));
  if (std::isnan(f.lo) || std::isnan(f.hi)) return true;  // NaN never drops
  return !f.is_empty() && f.contains_zero();
}

BisectionResult SegmentBisector::run(Field& field, const Ray& ray, double a, double b, double eps,
                                     std::int64_t max_steps) {
  BisectionResult r;
  // Segments are visited in order along the ray, so the next one always
  // starts where the dropped one ended and only the far ends need a stack.
  stack_.clear();
  while (r.evals < max_steps) {
    ++r.evals;
    if (!segment_may_hold_zero(field, ray, a, b)) {
      if (stack_.empty()) return r;
      a = b;
      b = stack_.back();
      stack_.pop_back();
      continue;
    }
    const double m = 0.5 * (a + b);
    if (b - a <= eps || m <= a || m >= b) {
      r.hit = true;
      r.t = m;
      return r;
    }
    stack_.push_back(b);
    b = m;
  }
  // The cap: a conservative hit in the segment it would evaluate next.
  r.hit = true;
  r.t = 0.5 * (a + b);
  r.capped = true;
  return r;
}

}  // namespace csg::render
