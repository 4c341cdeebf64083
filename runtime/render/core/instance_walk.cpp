#include "runtime/render/core/instance_walk.hpp"

#include <stdexcept>

namespace csg::render {

InstanceWalk::InstanceWalk(const InstanceBvh& bvh, const SceneDesc& scene, std::span<const Field* const> shapes,
                           double t, std::span<const double> params)
    : bvh_(&bvh), scene_(&scene) {
  if (shapes.size() != scene.shapes.size() || bvh.size() != scene.instances.size())
    throw std::invalid_argument("InstanceWalk: one Field per shape, and the BVH of the scene's instances");
  for (const Instance& in : scene.instances)
    if (in.placement.shape >= shapes.size() || !(in.placement.scale > 0))
      throw std::invalid_argument("InstanceWalk: an instance of no shape, or with a scale not > 0");
  for (const Field* f : shapes) {
    shapes_.push_back(f->clone());
    shapes_.back()->set_inputs(t, params);
    placed_.push_back(std::make_unique<PlacedField>(*shapes_.back(), Placement{}));
  }
}

Field& InstanceWalk::field(std::uint32_t instance) {
  const Placement& pl = scene_->instances[instance].placement;
  PlacedField& f = *placed_[pl.shape];
  f.set_placement(pl);
  return f;
}

}  // namespace csg::render
