#pragma once
// A bounding volume hierarchy over the placed instances' world boxes
// (SceneDesc::instances), built once per scene and shared read-only by every
// thread: the renderers that walk instances (reference, cpu) ask it which
// instances a ray's span, or a tile's box, may meet. Median split on the
// longest axis of the boxes' centres, a few boxes per leaf. A node's box is
// the hull of its children's, and clip_to_box's spans nest under box
// inclusion (each slab end is a monotone function of the box's face), so a
// ray the query skips at a node misses every box below it as well.
#include <cstdint>
#include <span>
#include <vector>

#include "runtime/render/core/camera.hpp"
#include "runtime/render/core/scene.hpp"

namespace csg::render {

class InstanceBvh {
 public:
  explicit InstanceBvh(std::span<const Instance> instances);

  // An instance whose box the ray's span crosses, and where: [t0, t1]
  // is clip_to_box's span of the ray in that box, within [t_min, t_max].
  struct Candidate {
    std::uint32_t instance;
    double t0, t1;
  };
  // Every instance whose box the ray crosses on [t_min, t_max], near to far
  // by entry t (ties by instance index), into `out` (cleared first).
  void ray_query(const Ray& ray, double t_min, double t_max, std::vector<Candidate>& out) const;
  // Every instance whose box meets `box` (closed boxes), ascending, into `out`.
  void box_query(const Box& box, std::vector<std::uint32_t>& out) const;

  std::size_t size() const { return order_.size(); }
  const Box& box(std::uint32_t instance) const { return boxes_[instance]; }

 private:
  struct Node {
    Box box;
    std::uint32_t first = 0;  // leaf: into order_; inner: the left child (the right is first + 1)
    std::uint32_t count = 0;  // leaf: > 0 boxes; inner: 0
  };
  void build(std::uint32_t index, std::uint32_t begin, std::uint32_t end);
  template <class Meets, class Take> void walk(Meets meets, Take take) const;

  std::vector<Box> boxes_;             // by instance index
  std::vector<std::uint32_t> order_;   // instance indexes, leaves' runs
  std::vector<Node> nodes_;            // [0] the root (when any)
};

}  // namespace csg::render
