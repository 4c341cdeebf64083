#pragma once
// One thread's walk over a scene's placed instances (docs/rendering.md,
// "Scenes of placed instances"): the scene's InstanceBvh names the instances
// a ray's span crosses, near to far by entry t; each is bisected over the
// ray's span in its box through its PlacedField (the renderer's own
// bisection, passed in), the nearest hit wins, and an instance whose entry t
// is past the best hit so far is not visited. The reference and cpu
// renderers cast every ray of a scene of instances through here, primary
// and secondary alike.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "runtime/render/core/camera.hpp"
#include "runtime/render/core/field.hpp"
#include "runtime/render/core/instance_bvh.hpp"
#include "runtime/render/core/placed_field.hpp"
#include "runtime/render/core/ray_clip.hpp"
#include "runtime/render/core/scene.hpp"
#include "runtime/render/core/segment_bisection.hpp"
#include "runtime/render/core/surface_shading.hpp"

namespace csg::render {

// Whether a renderer walks the scene's instances (else it casts the scene's
// own Field, the flattened union): a scene of instances without a point
// colour (the shapes carry no colour result of their own).
inline bool walks_instances(const SceneDesc& scene) { return !scene.instances.empty() && !scene.point_colour; }

struct InstanceHit {
  bool hit = false;
  double t = 0;
  bool capped = false;
  std::uint32_t instance = 0;
};

class InstanceWalk {
 public:
  // shapes[k]: shape k's Field (SceneDesc::shapes' order), cloned here and
  // bound to t and params; `bvh` and `scene` outlive the walk.
  InstanceWalk(const InstanceBvh& bvh, const SceneDesc& scene, std::span<const Field* const> shapes, double t,
               std::span<const double> params);

  // Instance k's Field in world coordinates: its shape's PlacedField, placed
  // by k. Valid until the next call for another instance of the same shape.
  Field& field(std::uint32_t instance);
  const InstanceBvh& bvh() const { return *bvh_; }
  const SceneDesc& scene() const { return *scene_; }

  // The nearest hit at t >= t_min inside the scene's bounds (any: the first
  // one found, for shadow rays). bisect(Field&, a, b) is the renderer's
  // bisection of one instance over the ray's [a, b], a BisectionResult.
  template <class Bisect> InstanceHit cast(const Ray& ray, double t_min, bool any, Bisect&& bisect) {
    InstanceHit best;
    const std::optional<Span> span = clip_to_box(ray, scene_->bounds_lo, scene_->bounds_hi, t_min);
    if (!span) return best;
    bvh_->ray_query(ray, span->t0, span->t1, candidates_);
    double limit = span->t1;
    for (const InstanceBvh::Candidate& c : candidates_) {
      if (c.t0 > limit) break;  // near to far: every later one enters past the best hit
      const BisectionResult r = bisect(field(c.instance), c.t0, std::min(c.t1, limit));
      if (!r.hit || (best.hit && !(r.t < best.t))) continue;
      best = {true, r.t, r.capped, c.instance};
      limit = r.t;
      if (any) break;
    }
    return best;
  }

 private:
  const InstanceBvh* bvh_;
  const SceneDesc* scene_;
  std::vector<std::unique_ptr<Field>> shapes_;
  std::vector<std::unique_ptr<PlacedField>> placed_;  // one per shape, moved to the instance asked for
  std::vector<InstanceBvh::Candidate> candidates_;
};

// A walk's answer as the hit record of its instance's Field, or none; a
// capped answer is counted in capped_rays (the renderers' trace).
inline std::optional<SurfaceHit> walk_hit_record(InstanceWalk& walk, const InstanceHit& h, const ShadingSetup& setup,
                                                 const Ray& ray, std::int64_t& capped_rays) {
  if (!h.hit) return std::nullopt;
  if (h.capped) ++capped_rays;
  return surface_hit(walk.field(h.instance), walk.scene(), setup, ray, h.t);
}

}  // namespace csg::render
