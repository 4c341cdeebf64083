#pragma once
// Step 2 of the bisection (docs/rendering.md) for 8 rays in lockstep: each
// step gathers the segment every working lane is on into one Field::boxes
// call of up to 8 boxes, then advances each lane on its own; a lane whose
// ray finishes takes the next ray of the cast, and with lookahead the lanes
// left idle evaluate the working rays' next segments, so that one call
// answers several steps of a ray.
// Segment ends stay double; the boxes are double (segment_box, the
// reference's), or (float_boxes) float boxes from round-to-nearest ends
// widened by an error bound (segment_box_float): one 8-lane float call, the
// tape VM's fast path.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "runtime/render/core/camera.hpp"
#include "runtime/render/core/field.hpp"
#include "runtime/render/cpu/leaf_refine.hpp"

namespace csg::render::cpu {

inline constexpr int kLanes = 8;

// One lane: the ray, the segment [a, b] to bisect, and how many interval
// evaluations it may still spend before the cap answers.
struct LaneRay {
  Ray ray;
  double a = 0, b = 0;
  std::int64_t budget = 0;
};

struct LaneResult {
  bool hit = false;
  double t = 0;
  bool capped = false;  // the budget ran out: a conservative hit at the working segment's midpoint
  double leaf_a = 0, leaf_b = 0;  // a hit's leaf (t lies inside it)
  bool refined = false;           // refine: t moved inside the leaf by a proved-safe regula falsi
  std::int64_t evals = 0;
};

class PacketCaster {
 public:
  // refine: each uncapped hit's t refined inside its leaf (leaf_refine.hpp).
  // lookahead: a call's lanes that no ray works on evaluate the segments the
  // working lanes' next steps would take (for a Field whose call of 8 boxes
  // costs about what one box does).
  explicit PacketCaster(bool float_boxes = false, bool refine = false, bool lookahead = false);
  // Any number of rays (out.size() == rays.size()): kLanes at a time, a
  // lane whose ray finishes taking the next one (each ray's answer and
  // evaluations are its own, as alone).
  void cast(Field& field, std::span<const LaneRay> rays, double eps, std::span<LaneResult> out);

 private:
  void refine(Field& field, std::span<const LaneRay> rays, std::span<LaneResult> out);

  bool float_boxes_;
  bool refine_;
  bool lookahead_;
  std::array<std::vector<double>, kLanes> stacks_;  // far ends still to visit, per lane
  std::vector<LeafHit> hits_;                        // refine's scratch
  std::vector<std::size_t> hit_rays_;
};

}  // namespace csg::render::cpu
