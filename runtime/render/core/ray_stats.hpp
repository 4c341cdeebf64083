#pragma once
// What every CPU renderer counts in a frame; each thread counts its own, and
// the frame's total is their sum (the reference's and embree's stats are this;
// cpu's add its culling counters).
#include <cstdint>

namespace csg::render {

struct RayStats {
  double seconds = 0;             // the frame's wall time (set once, not summed)
  std::int64_t rays = 0;          // every ray cast: primary, shadow, reflected, transparency layers
  std::int64_t primary_rays = 0;
  std::int64_t interval_evals = 0;  // per-ray segment evaluations (what max_steps caps)
  std::int64_t capped_rays = 0;   // rays answered by the max_steps cap
  std::int64_t capped_primary = 0;

  void add(const RayStats& part) {
    rays += part.rays;
    primary_rays += part.primary_rays;
    interval_evals += part.interval_evals;
    capped_rays += part.capped_rays;
    capped_primary += part.capped_primary;
  }
};

}  // namespace csg::render
