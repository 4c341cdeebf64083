#include "runtime/render/reference/ray_cast.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace csg::render {

namespace {
using I = ia::Interval<double>;

// The ray's coordinate over [a, b]: o + [a, b] d, outward rounded.
I coordinate(double o, double d, I seg) { return I::point(o) + seg * I::point(d); }
}  // namespace

RayCaster::RayCaster(Field& field, const double lo[3], const double hi[3]) : field_(&field) {
  std::copy_n(lo, 3, lo_);
  std::copy_n(hi, 3, hi_);
  stack_.reserve(64);
}

bool RayCaster::may_hold_zero(const Ray& ray, double a, double b) {
  const I seg = I::of(a, b);
  I f = field_->box(coordinate(ray.origin.x, ray.dir.x, seg), coordinate(ray.origin.y, ray.dir.y, seg),
                    coordinate(ray.origin.z, ray.dir.z, seg));
  if (std::isnan(f.lo) || std::isnan(f.hi)) return true;  // NaN never drops
  return !f.is_empty() && f.contains_zero();
}

CastResult RayCaster::cast(const Ray& ray, const CastOptions& options) {
  CastResult r;
  std::optional<Span> span = clip_to_box(ray, lo_, hi_, options.t_min);
  if (!span) return r;
  // Depth-first, near half first: segments are visited in order along the
  // ray, so the next one always starts where the dropped one ended and only
  // the far ends need a stack.
  double a = span->t0, b = span->t1;
  stack_.clear();
  while (r.evals < options.max_steps) {
    ++r.evals;
    if (!may_hold_zero(ray, a, b)) {
      if (stack_.empty()) return r;
      a = b;
      b = stack_.back();
      stack_.pop_back();
      continue;
    }
    const double m = 0.5 * (a + b);
    if (b - a <= options.eps || m <= a || m >= b) {
      r.hit = RayHit{m, false};
      return r;
    }
    stack_.push_back(b);
    b = m;
  }
  // The cap: a conservative hit in the segment it would evaluate next.
  r.hit = RayHit{0.5 * (a + b), true};
  return r;
}

std::optional<RayHit> cast_ray(const Ray& ray, Field& field, const double lo[3], const double hi[3],
                               const CastOptions& options) {
  RayCaster caster(field, lo, hi);
  return caster.cast(ray, options).hit;
}

}  // namespace csg::render
