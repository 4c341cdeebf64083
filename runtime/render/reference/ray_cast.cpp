#include "runtime/render/reference/ray_cast.hpp"

#include <algorithm>

#include "runtime/render/core/cut_face.hpp"

namespace csg::render {

RayCaster::RayCaster(Field& field, const double lo[3], const double hi[3]) : field_(&field) {
  std::copy_n(lo, 3, lo_);
  std::copy_n(hi, 3, hi_);
}

bool RayCaster::may_hold_zero(const Ray& ray, double a, double b) { return segment_may_hold_zero(*field_, ray, a, b); }

CastResult RayCaster::cast(const Ray& ray, const CastOptions& options) {
  CastResult r;
  std::optional<Span> span = clip_to_box(ray, lo_, hi_, options.t_min);
  if (!span) return r;
  if (options.cut_faces && enters_solid(*field_, ray, *span)) {
    r.evals = 1;
    r.hit = RayHit{span->t0, false, span->face};
    return r;
  }
  const BisectionResult b = bisector_.run(*field_, ray, span->t0, span->t1, options.eps, options.max_steps);
  r.evals = b.evals;
  if (b.hit) r.hit = RayHit{b.t, b.capped};
  return r;
}

std::optional<RayHit> cast_ray(const Ray& ray, Field& field, const double lo[3], const double hi[3],
                               const CastOptions& options) {
  RayCaster caster(field, lo, hi);
  return caster.cast(ray, options).hit;
}

}  // namespace csg::render
