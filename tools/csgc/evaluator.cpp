#include "tools/csgc/evaluator.hpp"

#include "runtime/render/core/surface_shading.hpp"

namespace csg::cli {

Evaluator::Evaluator(std::unique_ptr<render::Field> field, render::SceneDesc scene, Precision precision)
    : field_(std::move(field)), scene_(std::move(scene)), precision_(precision) {}

Evaluator::~Evaluator() = default;

namespace {
float f(double v) { return static_cast<float>(v); }

template <class T> BoxResult to_box_result(const ia::Interval<T>& r) {
  if (r.is_empty()) return {true, 0, 0};
  return {false, static_cast<double>(r.lo), static_cast<double>(r.hi)};
}
}  // namespace

double Evaluator::value(double x, double y, double z) const {
  if (precision_ == Precision::Double) return field_->point(x, y, z);
  float xf = f(x), yf = f(y), zf = f(z), r = 0;
  field_->points(render::PointBatch<float>{{&xf, 1}, {&yf, 1}, {&zf, 1}}, {&r, 1});
  return static_cast<double>(r);
}

Gradient Evaluator::gradient(double x, double y, double z) const {
  if (precision_ == Precision::Double) {
    const auto g = field_->gradient<double>(x, y, z);
    return {g.dx, g.dy, g.dz};
  }
  const auto g = field_->gradient<float>(f(x), f(y), f(z));
  return {static_cast<double>(g.dx), static_cast<double>(g.dy), static_cast<double>(g.dz)};
}

BoxResult Evaluator::box(double x0, double x1, double y0, double y1, double z0, double z1) const {
  if (precision_ == Precision::Double) {
    using I = ia::Interval<double>;
    return to_box_result(field_->box<double>(I::of(x0, x1), I::of(y0, y1), I::of(z0, z1)));
  }
  // Double bounds rounded outward to float, so the float box covers the double one
  // (the Field rounds time outward itself).
  using I = ia::Interval<float>;
  const auto outward = [](double lo, double hi) { return I::of(ia::float_down(lo), ia::float_up(hi)); };
  return to_box_result(field_->box<float>(outward(x0, x1), outward(y0, y1), outward(z0, z1)));
}

std::string Evaluator::material_name(double x, double y, double z) const {
  const double id = field_->material(x, y, z);
  if (!(id >= 0) || id >= static_cast<double>(scene_.materials.size())) return "default";
  return scene_.materials[static_cast<std::size_t>(id)].name;
}

Shading Evaluator::shading(double x, double y, double z) const {
  render::SurfaceHit hit;
  hit.p = render::Vec3{x, y, z};
  hit.material = render::material_index(scene_, field_->material(x, y, z));
  if (scene_.point_colour) {
    render::PointColour c{};
    field_->colours(render::PointBatch<double>{{&x, 1}, {&y, 1}, {&z, 1}}, {&c, 1});
    hit.colour = c;
  }
  const render::Material m = render::hit_material(scene_, hit);
  return {m.name, m.color[0], m.color[1], m.color[2], m.specular};
}

}  // namespace csg::cli
