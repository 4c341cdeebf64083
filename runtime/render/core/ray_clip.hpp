#pragma once
// Step 1 of the bisection (docs/rendering.md): a ray clipped to the scene's
// bounds by the slab test. Every CPU renderer clips through here.
#include <optional>

#include "csg/interval.hpp"
#include "runtime/render/core/camera.hpp"

namespace csg::render {

// The ray's parameter range inside the box [lo, hi] (slab test), with
// t >= t_min; nullopt when it misses the box.
struct Span {
  double t0, t1;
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

}  // namespace csg::render
