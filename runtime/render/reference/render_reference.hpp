#pragma once
// The CPU reference renderer: docs/rendering.md exactly, in double precision
// over the reference interpreter, one std::thread per core over rows (the
// output does not depend on the thread count).
#include <cstdint>

#include "runtime/image/image.hpp"
#include "runtime/render/render_job.hpp"

namespace csg::render {

struct RenderStats {
  double seconds = 0;
  std::int64_t rays = 0;          // every ray cast: primary, shadow, reflected, transparency layers
  std::int64_t primary_rays = 0;
  std::int64_t interval_evals = 0;
  std::int64_t capped_rays = 0;   // rays answered by the max_steps cap
  std::int64_t capped_primary = 0;
};

// An empty Image (0x0) when the job has no module/scene or a size below 1.
// job.params may be empty (the module's defaults) or shorter (defaults fill
// the rest). threads = 0: std::thread::hardware_concurrency().
image::Image render_reference(const RenderJob& job, RenderStats* stats = nullptr, unsigned threads = 0);

}  // namespace csg::render
