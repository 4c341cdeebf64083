#pragma once
// Step 1 of the bisection (docs/rendering.md): a ray clipped to the scene's
// bounds by the slab test. Every CPU renderer clips through here.
#include <optional>

#include "runtime/render/core/camera.hpp"

namespace csg::render {

// The ray's parameter range inside the box [lo, hi] (slab test), with
// t >= t_min; nullopt when it misses the box.
struct Span {
  double t0, t1;
};
std::optional<Span> clip_to_box(const Ray& ray, const double lo[3], const double hi[3], double t_min);

}  // namespace csg::render
