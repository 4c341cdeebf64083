#pragma once
// The CPU reference renderer: docs/rendering.md exactly, in double precision
// over a Field (the interpreter's, as the oracle), one std::thread per core
// over rows, each with its own clone of the Field (the output does not depend
// on the thread count).
#include <cstdint>
#include <span>

#include "runtime/image/image.hpp"
#include "runtime/render/core/field.hpp"
#include "runtime/render/core/ray_stats.hpp"
#include "runtime/render/core/scene.hpp"
#include "runtime/render/core/render_job.hpp"

namespace csg::render {

using RenderStats = RayStats;

// An empty Image (0x0) when the scene has no materials or the size is below 1.
// job.params may be empty (the scene's defaults) or shorter (defaults fill
// the rest); they and job.t are bound to each thread's clone of `field`.
// threads = 0: std::thread::hardware_concurrency().
image::Image render_reference(const Field& field, const SceneDesc& scene, const RenderJob& job,
                              RenderStats* stats = nullptr, unsigned threads = 0);

// A scene of placed instances (walks_instances(scene)), walked through the
// scene's InstanceBvh (instance_walk.hpp): shapes[k] is shape k's Field in its
// own coordinates (SceneDesc::shapes). std::invalid_argument when the shapes
// do not match the scene or it has no instances to walk.
image::Image render_reference_instances(std::span<const Field* const> shapes, const SceneDesc& scene,
                                        const RenderJob& job, RenderStats* stats = nullptr, unsigned threads = 0);

}  // namespace csg::render
