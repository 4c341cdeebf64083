#include "runtime/render/core/placed_field.hpp"

#include <algorithm>
#include <cmath>

#include "csg/interval/fp.hpp"

namespace csg::render {

namespace {

using ID = ia::Interval<double>;

// q_i = (sum_j R_ji (p_j - a_j)) / s: the same operations, in the same
// order, as the flattened union lowering emits (compiler/lower), so points agree.
void local_point(const Placement& pl, const double p[3], double q[3]) {
  const double d[3] = {p[0] - pl.translation[0], p[1] - pl.translation[1], p[2] - pl.translation[2]};
  for (int i = 0; i < 3; ++i) {
    double sum = pl.rotation[0 * 3 + i] * d[0];
    sum += pl.rotation[1 * 3 + i] * d[1];
    sum += pl.rotation[2 * 3 + i] * d[2];
    q[i] = sum / pl.scale;
  }
}

ID local_box_axis(const Placement& pl, const ID d[3], int i) {
  ID sum = ID::point(pl.rotation[0 * 3 + i]) * d[0];
  sum += ID::point(pl.rotation[1 * 3 + i]) * d[1];
  sum += ID::point(pl.rotation[2 * 3 + i]) * d[2];
  return sum / ID::point(pl.scale);
}

ID widen(ia::Interval<float> v) { return v.is_empty() ? ID::empty() : ID::of(static_cast<double>(v.lo), static_cast<double>(v.hi)); }
ia::Interval<float> narrow(ID v) {
  return v.is_empty() ? ia::Interval<float>::empty() : ia::Interval<float>::of(ia::float_down(v.lo), ia::float_up(v.hi));
}

}  // namespace

Box world_box(const Placement& p, const Box& local) {
  Box w;
  for (int i = 0; i < 3; ++i) {
    double centre = p.translation[i], half = 0;
    for (int j = 0; j < 3; ++j) {
      const double c = 0.5 * (local.lo[j] + local.hi[j]), e = 0.5 * (local.hi[j] - local.lo[j]);
      centre += p.scale * p.rotation[3 * i + j] * c;
      half += p.scale * std::fabs(p.rotation[3 * i + j]) * e;
    }
    // A relative pad far above the few roundings above.
    const double pad = 0x1p-40 * (std::fabs(centre) + half) + 0x1p-1000;
    w.lo[i] = centre - half - pad;
    w.hi[i] = centre + half + pad;
  }
  return w;
}

PlacedField::PlacedField(Field& shape, const Placement& placement) : shape_(&shape), placement_(placement) {}

PlacedField::PlacedField(std::unique_ptr<Field> owned, const Placement& placement)
    : owned_(std::move(owned)), shape_(owned_.get()), placement_(placement) {}

std::unique_ptr<Field> PlacedField::clone() const {
  return std::unique_ptr<Field>(new PlacedField(shape_->clone(), placement_));
}

std::unique_ptr<Field> PlacedField::specialize(const Region& region) const {
  const ID w[3] = {ID::of(region.lo[0], region.hi[0]), ID::of(region.lo[1], region.hi[1]),
                   ID::of(region.lo[2], region.hi[2])};
  const ID d[3] = {w[0] - ID::point(placement_.translation[0]), w[1] - ID::point(placement_.translation[1]),
                   w[2] - ID::point(placement_.translation[2])};
  Region local;
  for (int i = 0; i < 3; ++i) {
    const ID q = local_box_axis(placement_, d, i);
    local.lo[i] = q.lo;
    local.hi[i] = q.hi;
  }
  return std::unique_ptr<Field>(new PlacedField(shape_->specialize(local), placement_));
}

void PlacedField::set_inputs(double t, std::span<const double> params) { shape_->set_inputs(t, params); }

template <class T> PointBatch<T> PlacedField::to_local(PointBatch<T> p) {
  check_sizes(p, p.size());
  Coords<T>& c = scratch<T>();
  c.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double w[3] = {static_cast<double>(p.x[k]), static_cast<double>(p.y[k]), static_cast<double>(p.z[k])};
    double q[3];
    local_point(placement_, w, q);
    c.x[k] = static_cast<T>(q[0]), c.y[k] = static_cast<T>(q[1]), c.z[k] = static_cast<T>(q[2]);
  }
  return {c.x, c.y, c.z};
}

template <class T> BoxBatch<T> PlacedField::to_local(BoxBatch<T> b) {
  check_sizes(b, b.size());
  Coords<ia::Interval<T>>& c = scratch<ia::Interval<T>>();
  c.resize(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    ID w[3];
    if constexpr (std::is_same_v<T, double>) {
      w[0] = b.x[k], w[1] = b.y[k], w[2] = b.z[k];
    } else {
      w[0] = widen(b.x[k]), w[1] = widen(b.y[k]), w[2] = widen(b.z[k]);
    }
    const ID d[3] = {w[0] - ID::point(placement_.translation[0]), w[1] - ID::point(placement_.translation[1]),
                     w[2] - ID::point(placement_.translation[2])};
    ID q[3];
    for (int i = 0; i < 3; ++i) q[i] = local_box_axis(placement_, d, i);
    if constexpr (std::is_same_v<T, double>) {
      c.x[k] = q[0], c.y[k] = q[1], c.z[k] = q[2];
    } else {
      c.x[k] = narrow(q[0]), c.y[k] = narrow(q[1]), c.z[k] = narrow(q[2]);
    }
  }
  return {c.x, c.y, c.z};
}

void PlacedField::points(PointBatch<double> p, std::span<double> out) {
  shape_->points(to_local(p), out);
  if (placement_.scale != 1)
    for (double& v : out) v *= placement_.scale;
}

void PlacedField::points(PointBatch<float> p, std::span<float> out) {
  shape_->points(to_local(p), out);
  if (placement_.scale != 1)
    for (float& v : out) v *= static_cast<float>(placement_.scale);
}

void PlacedField::surface_points(PointBatch<double> p, std::span<double> out) {
  shape_->surface_points(to_local(p), out);
  if (placement_.scale != 1)
    for (double& v : out) v *= placement_.scale;
}

void PlacedField::boxes(BoxBatch<double> b, std::span<ia::Interval<double>> out) {
  shape_->boxes(to_local(b), out);
  if (placement_.scale != 1)
    for (auto& v : out) v = v * ID::point(placement_.scale);
}

void PlacedField::boxes(BoxBatch<float> b, std::span<ia::Interval<float>> out) {
  shape_->boxes(to_local(b), out);
  if (placement_.scale != 1)
    for (auto& v : out) v = narrow(widen(v) * ID::point(placement_.scale));
}

// The gradient of s f(R^T (p - a) / s) is R (grad f).
template <class T> void PlacedField::gradients_of(PointBatch<T> p, std::span<FieldGradient<T>> out) {
  shape_->gradients(to_local(p), out);
  const double* r = placement_.rotation;
  for (FieldGradient<T>& g : out) {
    const double l[3] = {static_cast<double>(g.dx), static_cast<double>(g.dy), static_cast<double>(g.dz)};
    g.value = static_cast<T>(static_cast<double>(g.value) * placement_.scale);
    g.dx = static_cast<T>(r[0] * l[0] + r[1] * l[1] + r[2] * l[2]);
    g.dy = static_cast<T>(r[3] * l[0] + r[4] * l[1] + r[5] * l[2]);
    g.dz = static_cast<T>(r[6] * l[0] + r[7] * l[1] + r[8] * l[2]);
  }
}

void PlacedField::gradients(PointBatch<double> p, std::span<FieldGradient<double>> out) { gradients_of(p, out); }
void PlacedField::gradients(PointBatch<float> p, std::span<FieldGradient<float>> out) { gradients_of(p, out); }

void PlacedField::materials(PointBatch<double> p, std::span<double> out) {
  if (placement_.material >= 0) {
    check_sizes(p, out.size());
    std::fill(out.begin(), out.end(), static_cast<double>(placement_.material));
    return;
  }
  shape_->materials(to_local(p), out);
}

}  // namespace csg::render
