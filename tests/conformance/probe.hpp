#pragma once
// Double-precision looks at a scene's field along one ray: the oracle that
// decides whether two backends differ legitimately (both within epsilon of
// the surface) or one of them is wrong (a hole, or a hit far from any surface).
#include <vector>

#include "compiler/ir/interpreter.hpp"
#include "runtime/render/core/camera.hpp"
#include "tests/conformance/backend.hpp"

namespace csg::conformance {

class FieldProbe {
 public:
  FieldProbe(const driver::SceneJob& job, const Backend& hitter);
  // The natural interval extension over the ray segment [a, b] may hold 0,
  // widened by the hitting backend's absolute error on trig (value space).
  bool may_hold_zero(const render::Ray& r, double a, double b);
  // The enclosure's width over [a, b] (how far the bisection can answer early).
  double width(const render::Ray& r, double a, double b);
  double value(const render::Ray& r, double t);
  double slope(const render::Ray& r, double t, double h);  // df/dt, central difference
  // Some point of [a, b] lies inside the solid by more than `depth` (first
  // order: f < -depth |grad f|): a ray there crosses the surface for sure.
  bool solid_inside(const render::Ray& r, double a, double b, double depth);
  double value_margin() const { return margin_; }
  // The hitter's rounding in value space at p(t): each op's result is off by
  // a few ulps (rounded once, then stepped 2 outward), so 4 u sum |v_k| over
  // every intermediate value bounds how much wider its enclosure can be.
  double rounding_margin(const render::Ray& r, double t);

 private:
  const driver::SceneJob& job_;
  std::vector<double> params_;
  ir::BoxEvaluator<double> box_;
  ir::PointEvaluator<double> point_;
  double margin_ = 0;
  double u_ = 0;
};

// sin/cos/tan instructions in the scene: each may carry trig_abs on the GPU.
int trig_ops(const ir::Function& fn);

}  // namespace csg::conformance
