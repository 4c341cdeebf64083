#pragma once
// One ray against one scene by depth-first interval bisection
// (docs/rendering.md, "Ray casting by interval bisection"), in double:
// clipped to the bounds, then (unless the ray meets a cut face there,
// cut_face.hpp) render/core's SegmentBisector.
#include <cstdint>
#include <optional>
#include <vector>

#include "runtime/render/core/camera.hpp"
#include "runtime/render/core/field.hpp"
#include "runtime/render/core/ray_clip.hpp"
#include "runtime/render/core/segment_bisection.hpp"

namespace csg::render {

struct RayHit {
  double t = 0;         // distance along the unit ray
  bool capped = false;  // the max_steps cap answered (a conservative hit)
  Vec3 face{};          // non-zero: a cut face of the bounds (cut_face.hpp), its outward normal
};

struct CastResult {
  std::optional<RayHit> hit;
  std::int64_t evals = 0;  // interval evaluations used
};

struct CastOptions {
  double eps = 0x1p-16;
  int max_steps = 20000;
  double t_min = 0;  // the ray starts here (transparency layers, offsets)
  // The bounds cut solids for this ray (primary rays unless the job's
  // open_bounds): entering the box where f < 0 is a hit on the face.
  bool cut_faces = false;
};

// Casts against a Field inside the box [lo, hi]; not thread-safe (the Field
// is not): one per thread, each with its own Field.
class RayCaster {
 public:
  RayCaster(Field& field, const double lo[3], const double hi[3]);
  CastResult cast(const Ray& ray, const CastOptions& options);
  // Whether the field's interval extension over the segment [a, b] of the
  // ray may hold 0 (NaN bounds may; empty does not).
  bool may_hold_zero(const Ray& ray, double a, double b);

 private:
  Field* field_;
  double lo_[3], hi_[3];
  SegmentBisector bisector_;
};

// One-shot convenience for tests.
std::optional<RayHit> cast_ray(const Ray& ray, Field& field, const double lo[3], const double hi[3],
                               const CastOptions& options);

}  // namespace csg::render
