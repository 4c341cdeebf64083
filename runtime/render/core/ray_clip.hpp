#pragma once
// Step 1 of the bisection (docs/rendering.md): a ray clipped to the scene's
// bounds by the slab test. Every CPU renderer clips through here.
#include <algorithm>
#include <cmath>
#include <optional>

#include "csg/interval.hpp"
#include "runtime/render/core/camera.hpp"

namespace csg::render {

// The ray's parameter range inside the box [lo, hi] (slab test), with
// t >= t_min; nullopt when it misses the box. face: the outward normal of
// the face the ray enters by at t0 (the first axis whose entry is latest),
// or zero when the ray starts inside the box (t0 = t_min).
struct Span {
  double t0, t1;
  Vec3 face{};
};
std::optional<Span> clip_to_box(const Ray& ray, const double lo[3], const double hi[3], double t_min);

// The box o + [a, b] d enclosing the ray's points for t in [a, b], outward
// rounded: in double, and narrowed outward to float (float_down/float_up of
// the double box) for renderers that evaluate the field over float boxes.
struct SegmentBox {
  ia::Interval<double> x, y, z;
};
SegmentBox segment_box(const Ray& ray, double a, double b);
struct SegmentBoxF {
  ia::Interval<float> x, y, z;
};
ia::Interval<float> narrow_outward(ia::Interval<double> v);
SegmentBoxF narrow_outward(const SegmentBox& b);

// The same enclosures without a directed rounding per operation, for hot
// loops: each end o + t d in round-to-nearest, then the range widened by one
// bound on its error (the proof: docs/rendering.md, "Cheap segment boxes").
// Wider than segment_box by an ulp or two; finite inputs only (else inf/NaN
// bounds, which a caller never drops).
//
// One coordinate: [lo, hi] the min and max of fl(o + fl(t d)) over the
// segment's two ends, scale >= |o| + max(|a|, |b|) |d| (computed in double).
inline ia::Interval<double> widen_nearest(double lo, double hi, double scale) {
  const double e = 0x1p-49 * scale + 0x1p-1000;  // 16u (|o| + T |d|), u = 2^-53: holds segment_box too
  return ia::Interval<double>::of(lo - e, hi + e);
}
inline ia::Interval<float> widen_nearest_float(double lo, double hi, double scale) {
  // Plus 2^-23 |x| for the conversion to float (round to nearest: 2^-24 |x|).
  const double e = 0x1p-50 * scale + 0x1p-140;
  return ia::Interval<float>::of(static_cast<float>(lo - (e + 0x1p-23 * std::abs(lo))),
                                 static_cast<float>(hi + (e + 0x1p-23 * std::abs(hi))));
}
// The ends of one coordinate over [a, b] in round-to-nearest, and its scale.
struct NearestRange {
  double lo, hi, scale;
};
inline NearestRange nearest_range(double o, double d, double a, double b) {
  const double pa = o + a * d, pb = o + b * d;
  return {std::min(pa, pb), std::max(pa, pb), std::abs(o) + std::max(std::abs(a), std::abs(b)) * std::abs(d)};
}
inline SegmentBox segment_box_nearest(const Ray& ray, double a, double b) {
  const NearestRange x = nearest_range(ray.origin.x, ray.dir.x, a, b), y = nearest_range(ray.origin.y, ray.dir.y, a, b),
                     z = nearest_range(ray.origin.z, ray.dir.z, a, b);
  return {widen_nearest(x.lo, x.hi, x.scale), widen_nearest(y.lo, y.hi, y.scale), widen_nearest(z.lo, z.hi, z.scale)};
}
inline SegmentBoxF segment_box_float(const Ray& ray, double a, double b) {
  const NearestRange x = nearest_range(ray.origin.x, ray.dir.x, a, b), y = nearest_range(ray.origin.y, ray.dir.y, a, b),
                     z = nearest_range(ray.origin.z, ray.dir.z, a, b);
  return {widen_nearest_float(x.lo, x.hi, x.scale), widen_nearest_float(y.lo, y.hi, y.scale),
          widen_nearest_float(z.lo, z.hi, z.scale)};
}

}  // namespace csg::render
