#include "tools/csgc/evaluator.hpp"

#include <cmath>

#include "compiler/ir/interpreter.hpp"

namespace csg::cli {

struct Evaluator::Impl {
  const ir::Module& module;
  Precision precision;
  std::vector<double> params;
  double t;
  // The interpreters keep scratch buffers, so queries mutate them.
  mutable ir::PointEvaluator<double> point_d;
  mutable ir::PointEvaluator<float> point_f;
  mutable ir::GradientEvaluator<double> grad_d;
  mutable ir::GradientEvaluator<float> grad_f;
  mutable ir::BoxEvaluator<double> box_d;
  mutable ir::BoxEvaluator<float> box_f;

  Impl(const ir::Module& m, const ir::Function& fn, Precision p, std::vector<double> ps, double time)
      : module(m), precision(p), params(std::move(ps)), t(time), point_d(fn), point_f(fn), grad_d(fn), grad_f(fn),
        box_d(fn), box_f(fn) {}

  static float f(double v) { return static_cast<float>(v); }

  ir::PointResult<double> point(double x, double y, double z) const {
    if (precision == Precision::Double) return point_d.eval(x, y, z, t, params);
    auto r = point_f.eval(f(x), f(y), f(z), f(t), params);
    return {static_cast<double>(r.field), static_cast<double>(r.material)};
  }
};

Evaluator::Evaluator(const ir::Module& m, const ir::Function& scene, Precision precision, std::vector<double> params,
                     double t)
    : impl_(std::make_unique<Impl>(m, scene, precision, std::move(params), t)) {}

Evaluator::~Evaluator() = default;

double Evaluator::value(double x, double y, double z) const { return impl_->point(x, y, z).field; }

Gradient Evaluator::gradient(double x, double y, double z) const {
  if (impl_->precision == Precision::Double) {
    auto g = impl_->grad_d.eval(x, y, z, impl_->t, impl_->params);
    return {g.dfdx, g.dfdy, g.dfdz};
  }
  auto g = impl_->grad_f.eval(Impl::f(x), Impl::f(y), Impl::f(z), Impl::f(impl_->t), impl_->params);
  return {static_cast<double>(g.dfdx), static_cast<double>(g.dfdy), static_cast<double>(g.dfdz)};
}

namespace {
template <class T> BoxResult to_box_result(const ia::Interval<T>& r) {
  if (r.is_empty()) return {true, 0, 0};
  return {false, static_cast<double>(r.lo), static_cast<double>(r.hi)};
}
}  // namespace

BoxResult Evaluator::box(double x0, double x1, double y0, double y1, double z0, double z1) const {
  if (impl_->precision == Precision::Double) {
    using I = ia::Interval<double>;
    return to_box_result(impl_->box_d.eval(I::of(x0, x1), I::of(y0, y1), I::of(z0, z1), impl_->t, impl_->params));
  }
  // Double bounds rounded outward to float, so the float box covers the double one.
  using I = ia::Interval<float>;
  const auto outward = [](double lo, double hi) { return I::of(ia::float_down(lo), ia::float_up(hi)); };
  return to_box_result(impl_->box_f.eval(outward(x0, x1), outward(y0, y1), outward(z0, z1),
                                         outward(impl_->t, impl_->t), impl_->params));
}

std::string Evaluator::material_name(double x, double y, double z) const {
  double id = impl_->point(x, y, z).material;
  if (!(id >= 0) || id >= static_cast<double>(impl_->module.materials.size())) return "default";
  return impl_->module.materials[static_cast<std::size_t>(id)].name;
}

}  // namespace csg::cli
