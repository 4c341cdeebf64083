#pragma once
// The CPU ray caster (`--backend cpu`): docs/rendering.md over any Field,
// segment ends in double, boxes in float or double (CpuOptions), with tiles of pixels over a std::thread pool, rays in
// 8-lane packets and region culling: a tile's rays over a depth segment are
// enclosed in one box, and the quadtree x depth subdivision of (tile,
// segment) rejects empty space for many rays at once, near to far, each ray
// leaving at its first hit. The output does not depend on the thread count.
#include <cstdint>
#include <span>

#include "runtime/image/image.hpp"
#include "runtime/render/core/field.hpp"
#include "runtime/render/core/ray_stats.hpp"
#include "runtime/render/core/render_job.hpp"
#include "runtime/render/core/scene.hpp"

namespace csg::render {

struct CpuOptions {
  unsigned threads = 0;     // 0: std::thread::hardware_concurrency()
  int tile = 16;            // tile side in pixels (the unit of work of a thread)
  bool region_cull = true;  // off: every ray bisects its whole span in 8-lane packets
  bool specialize = true;   // Field::specialize per region of > 16 rays, carried down the subdivision
  // The field over float boxes (each double segment box narrowed outward):
  // the 8-lane float path of the tape VM. Off: double boxes, the reference's bits.
  bool float_boxes = false;
  // Each hit's t refined inside its eps leaf where IA proves a sign change
  // (docs/rendering.md, "Refining a hit inside its leaf"). Off: the leaf's midpoint.
  bool refine = false;
  // With float boxes: the lanes of a packet's call that no ray works on
  // evaluate the segments the working rays' next steps would take (the same
  // answers and evaluation counts; fewer calls). For a Field whose 8-box
  // float call costs about one box's (the tape VM, kernels); off for one
  // that evaluates box by box (the interpreter).
  bool lookahead = true;
};

struct CpuStats : RayStats {
  std::int64_t region_evals = 0;    // (tile, depth segment) box evaluations
  std::int64_t regions_culled = 0;  // of those, proved empty
  std::int64_t specializations = 0;
  std::int64_t refined_primary = 0;  // primary hits whose t refine moved (a sign change proved)

  void add(const CpuStats& part) {
    RayStats::add(part);
    region_evals += part.region_evals;
    regions_culled += part.regions_culled;
    specializations += part.specializations;
    refined_primary += part.refined_primary;
  }
};

// An empty Image (0x0) when the scene has no materials or the size is below 1.
// job.params may be empty or shorter (the scene's defaults fill the rest).
image::Image render_cpu(const Field& field, const SceneDesc& scene, const RenderJob& job, const CpuOptions& options = {},
                        CpuStats* stats = nullptr);

// A scene of placed instances (walks_instances(scene)), walked through the
// scene's InstanceBvh: per tile the instances its frustum box meets
// (cpu/instance_tiles.hpp), per secondary ray those its span crosses
// (core/instance_walk.hpp). shapes[k] is shape k's Field in its own
// coordinates. std::invalid_argument when the shapes do not match the scene.
image::Image render_cpu_instances(std::span<const Field* const> shapes, const SceneDesc& scene, const RenderJob& job,
                                  const CpuOptions& options = {}, CpuStats* stats = nullptr);

}  // namespace csg::render
