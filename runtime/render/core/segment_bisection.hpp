#pragma once
// Steps 2-4 of the bisection (docs/rendering.md) for one ray over a given
// segment [a, b], in double: the scalar core that the reference renderer
// (over the ray's span in the bounds) and the Embree renderer (over the span
// Embree's [tnear, tfar] leaves in an object's box) both run.
#include <cstdint>
#include <vector>

#include "runtime/render/core/camera.hpp"
#include "runtime/render/core/field.hpp"

namespace csg::render {

struct BisectionResult {
  bool hit = false;
  double t = 0;            // the hit's distance along the unit ray
  bool capped = false;     // the max_steps cap answered (a conservative hit)
  std::int64_t evals = 0;  // interval evaluations used
};

// Keeps its stack between calls (no allocation per ray); not thread-safe.
class SegmentBisector {
 public:
  SegmentBisector() { stack_.reserve(64); }
  // Depth-first, near half first, from [a, b] (a <= b) until a hit, every
  // segment dropped, or max_steps evaluations (the cap).
  BisectionResult run(Field& field, const Ray& ray, double a, double b, double eps, std::int64_t max_steps);

 private:
  std::vector<double> stack_;  // far ends of the segments still to visit
};

// Whether the field's interval extension over the segment [a, b] of the ray
// may hold 0 (NaN bounds may; empty does not).
bool segment_may_hold_zero(Field& field, const Ray& ray, double a, double b);

}  // namespace csg::render
