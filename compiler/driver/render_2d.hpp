#pragma once
// `csgc render --2d`: a scene's f < 0 region of the plane z = 0 over
// [-1, 1]^2 as a mask (runtime/render/mask), over the CPU renderers' Field
// (the tape VM by default: its 8-lane float boxes and per-rect
// specialization are what the quadtree runs on).
#include "compiler/driver/renderers.hpp"
#include "runtime/render/mask/render_mask.hpp"

namespace csg::driver {

// The job's size, time and params; its camera and effects do not apply.
// *is_vm (when given) tells which evaluator ran. An empty Mask when the job
// has no module or scene. Throws std::runtime_error as cpu_field does.
render::Mask render_2d(const SceneJob& job, CpuEval eval, const render::MaskOptions& options,
                       render::MaskStats* stats = nullptr, bool* is_vm = nullptr);

}  // namespace csg::driver
