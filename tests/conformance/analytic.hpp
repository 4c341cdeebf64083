#pragma once
// One backend's frame against an exact quadric intersection (cases 3 and 4).
#include "tests/conformance/backend.hpp"
#include "tests/conformance/scenes.hpp"

namespace csg::conformance {

struct AnalyticReport {
  int hits = 0, exempt = 0, mask_errors = 0, depth_errors = 0, normal_errors = 0;
  double worst_depth_ratio = 0;  // max |t - t*| / tolerance
};

// pos_slop: how far (scene units) the backend's own ray and coordinates may
// sit from the exact ones (float rounding of the eye at 1e4, say).
AnalyticReport check_quadric(const Backend& b, const Rendered& r, const driver::SceneJob& job, const Quadric& q,
                             double pos_slop, double normal_cos);

}  // namespace csg::conformance
