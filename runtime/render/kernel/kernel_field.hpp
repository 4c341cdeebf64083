#pragma once
// A compiled kernel behind the renderers' Field interface: batches go to the
// kernel's 8-lane entry points, the scene description comes from its metadata.
#include <memory>
#include <span>

#include "runtime/render/core/field.hpp"
#include "runtime/render/core/scene.hpp"
#include "runtime/render/kernel/kernel_loader.hpp"

namespace csg::render {

// A Field over `kernel`, bound to time t and the params (missing values: the
// kernel's defaults, in its table order). Clones share the kernel.
std::unique_ptr<Field> kernel_field(std::shared_ptr<const Kernel> kernel, double t = 0,
                                    std::span<const double> params = {});

// The scene description from the descriptor's metadata.
SceneDesc kernel_scene(const csg_kernel& d);

}  // namespace csg::render
