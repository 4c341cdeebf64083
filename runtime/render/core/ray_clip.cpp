#include "runtime/render/core/ray_clip.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace csg::render {

std::optional<Span> clip_to_box(const Ray& ray, const double lo[3], const double hi[3], double t_min) {
  const double o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  const double d[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
  double t0 = t_min, t1 = HUGE_VAL;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::nullopt;
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (!(t0 <= t1)) return std::nullopt;
  return Span{t0, t1};
}

}  // namespace csg::render
