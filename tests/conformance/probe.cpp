#include "tests/conformance/probe.hpp"

#include <algorithm>
#include <cmath>

namespace csg::conformance {
namespace {
using I = ia::Interval<double>;
I coord(double o, double d, I seg) { return I::point(o) + seg * I::point(d); }
}  // namespace

int trig_ops(const ir::Function& fn) {
  int n = 0;
  for (const ir::Instr& in : fn.instrs) n += in.op == ir::Op::Sin || in.op == ir::Op::Cos || in.op == ir::Op::Tan;
  return n;
}

FieldProbe::FieldProbe(const driver::SceneJob& job, const Backend& hitter)
    : job_(job), box_(*job.scene), point_(*job.scene) {
  for (const ir::ParamInfo& p : job.module->params) params_.push_back(p.default_value);
  for (std::size_t i = 0; i < job.params.size() && i < params_.size(); ++i) params_[i] = job.params[i];
  // Each trig op errs by trig_abs; a coefficient up to 2 multiplies it (the
  // paper's trig scenes: icos sums 6 cosines, sesc has 1.741 sin sin cos).
  // Each trig op errs by trig_abs; what consumes it may scale that by up to 4
  // (trigonometric: sin(z)^3 triples it; sesc: 1.741 sin sin cos; icos sums 6).
  margin_ = 4 * hitter.trig_abs * trig_ops(*job.scene);
  u_ = hitter.unit_roundoff;
}

bool FieldProbe::may_hold_zero(const render::Ray& r, double a, double b) {
  const I seg = I::of(a, b);
  const I f = box_.eval(coord(r.origin.x, r.dir.x, seg), coord(r.origin.y, r.dir.y, seg),
                        coord(r.origin.z, r.dir.z, seg), job_.t, params_);
  if (std::isnan(f.lo) || std::isnan(f.hi)) return true;
  const double m = margin_ + rounding_margin(r, 0.5 * (a + b));
  return !f.is_empty() && f.lo <= m && f.hi >= -m;
}

double FieldProbe::width(const render::Ray& r, double a, double b) {
  const I seg = I::of(a, b);
  const I f = box_.eval(coord(r.origin.x, r.dir.x, seg), coord(r.origin.y, r.dir.y, seg),
                        coord(r.origin.z, r.dir.z, seg), job_.t, params_);
  return f.is_empty() ? 0 : f.hi - f.lo;
}

double FieldProbe::value(const render::Ray& r, double t) {
  const render::Vec3 p = r.origin + t * r.dir;
  return point_.eval(p.x, p.y, p.z, job_.t, params_).field;
}

double FieldProbe::rounding_margin(const render::Ray& r, double t) {
  value(r, t);
  double sum = 0;
  for (double v : point_.values())
    if (std::isfinite(v)) sum += std::fabs(v);
  return 4 * u_ * sum;
}

double FieldProbe::slope(const render::Ray& r, double t, double h) {
  return (value(r, t + h) - value(r, t - h)) / (2 * h);
}

bool FieldProbe::solid_inside(const render::Ray& r, double a, double b, double depth) {
  const int n = 2048;
  for (int k = 0; k <= n; ++k) {
    const double t = a + (b - a) * k / n;
    const double v = value(r, t);
    if (!(v < 0)) continue;
    const render::Vec3 p = r.origin + t * r.dir;
    const double h = 1e-6;
    double g2 = 0;
    for (int ax = 0; ax < 3; ++ax) {
      render::Vec3 lo = p, hi = p;
      (ax == 0 ? lo.x : ax == 1 ? lo.y : lo.z) -= h;
      (ax == 0 ? hi.x : ax == 1 ? hi.y : hi.z) += h;
      const double g = (point_.eval(hi.x, hi.y, hi.z, job_.t, params_).field -
                        point_.eval(lo.x, lo.y, lo.z, job_.t, params_).field) / (2 * h);
      g2 += g * g;
    }
    if (v < -depth * std::sqrt(g2)) return true;
  }
  return false;
}

}  // namespace csg::conformance
