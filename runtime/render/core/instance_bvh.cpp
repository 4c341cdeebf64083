#include "runtime/render/core/instance_bvh.hpp"

#include <algorithm>
#include <cmath>

#include "runtime/render/core/ray_clip.hpp"

namespace csg::render {

namespace {

constexpr std::uint32_t kLeafBoxes = 4;

double centre(const Box& b, int k) { return 0.5 * (b.lo[k] + b.hi[k]); }

bool boxes_meet(const Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k)
    if (!(a.lo[k] <= b.hi[k] && b.lo[k] <= a.hi[k])) return false;
  return true;
}

}  // namespace

InstanceBvh::InstanceBvh(std::span<const Instance> instances) {
  for (const Instance& in : instances) boxes_.push_back(in.world);
  order_.resize(boxes_.size());
  for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  if (order_.empty()) return;
  nodes_.reserve(2 * order_.size() / kLeafBoxes + 2);
  nodes_.emplace_back();
  build(0, 0, static_cast<std::uint32_t>(order_.size()));
}

// Fills node `index` over order_[begin, end); an inner node's two children
// are pushed side by side before either is filled.
void InstanceBvh::build(std::uint32_t index, std::uint32_t begin, std::uint32_t end) {
  Box hull{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  double clo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, chi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (std::uint32_t i = begin; i < end; ++i) {
    const Box& b = boxes_[order_[i]];
    for (int k = 0; k < 3; ++k) {
      hull.lo[k] = std::min(hull.lo[k], b.lo[k]);
      hull.hi[k] = std::max(hull.hi[k], b.hi[k]);
      clo[k] = std::min(clo[k], centre(b, k));
      chi[k] = std::max(chi[k], centre(b, k));
    }
  }
  nodes_[index].box = hull;
  if (end - begin <= kLeafBoxes) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return;
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) {
                     const double ca = centre(boxes_[a], axis), cb = centre(boxes_[b], axis);
                     return ca < cb || (ca == cb && a < b);
                   });
  const std::uint32_t left = static_cast<std::uint32_t>(nodes_.size());
  nodes_[index].first = left;
  nodes_[index].count = 0;
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(left, begin, mid);
  build(left + 1, mid, end);
}

// Every instance of a leaf whose path of node boxes all pass meets(box),
// handed to take(instance) (which tests the instance's own box).
template <class Meets, class Take> void InstanceBvh::walk(Meets meets, Take take) const {
  if (nodes_.empty()) return;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (!meets(n.box)) continue;
    if (n.count == 0) {
      stack[top++] = n.first;
      stack[top++] = n.first + 1;
      continue;
    }
    for (std::uint32_t i = n.first; i < n.first + n.count; ++i) take(order_[i]);
  }
}

void InstanceBvh::ray_query(const Ray& ray, double t_min, double t_max, std::vector<Candidate>& out) const {
  out.clear();
  const auto span = [&](const Box& b) {
    std::optional<Span> s = clip_to_box(ray, b.lo, b.hi, t_min);
    if (s && !(s->t0 <= t_max)) s.reset();
    return s;
  };
  walk([&](const Box& b) { return span(b).has_value(); },
       [&](std::uint32_t i) {
         if (const std::optional<Span> c = span(boxes_[i])) out.push_back({i, c->t0, std::min(c->t1, t_max)});
       });
  std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return a.t0 < b.t0 || (a.t0 == b.t0 && a.instance < b.instance);
  });
}

void InstanceBvh::box_query(const Box& box, std::vector<std::uint32_t>& out) const {
  out.clear();
  walk([&](const Box& b) { return boxes_meet(b, box); },
       [&](std::uint32_t i) {
         if (boxes_meet(boxes_[i], box)) out.push_back(i);
       });
  std::sort(out.begin(), out.end());
}

}  // namespace csg::render
