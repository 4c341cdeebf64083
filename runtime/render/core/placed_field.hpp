#pragma once
// A shape's Field seen through a Placement (scene.hpp): the field of one
// placed instance in world coordinates, scale * f(R^T (p - translation) / scale),
// with the instance's material where it gives one. Boxes go to the shape's
// coordinates by interval arithmetic, so enclosures stay sound. Renderers
// that walk a scene's instances (embree, reference, cpu) evaluate and shade
// through it.
#include <memory>
#include <type_traits>
#include <vector>

#include "runtime/render/core/field.hpp"
#include "runtime/render/core/scene.hpp"

namespace csg::render {

class PlacedField final : public Field {
 public:
  // A view of `shape` (which must outlive it, and whose inputs it shares).
  PlacedField(Field& shape, const Placement& placement);

  std::unique_ptr<Field> clone() const override;  // owns a clone of the shape
  // The shape specialized to the region's box in its own coordinates (the
  // region's points, mapped there by interval arithmetic, all lie in it), placed.
  std::unique_ptr<Field> specialize(const Region& region) const override;
  // Another placement of the same shape: a walk over many instances keeps
  // one PlacedField (and its scratch) per shape and moves it.
  void set_placement(const Placement& placement) { placement_ = placement; }
  void set_inputs(double t, std::span<const double> params) override;
  void points(PointBatch<double> p, std::span<double> out) override;
  void points(PointBatch<float> p, std::span<float> out) override;
  void boxes(BoxBatch<double> b, std::span<ia::Interval<double>> out) override;
  void boxes(BoxBatch<float> b, std::span<ia::Interval<float>> out) override;
  void gradients(PointBatch<double> p, std::span<FieldGradient<double>> out) override;
  void gradients(PointBatch<float> p, std::span<FieldGradient<float>> out) override;
  void surface_points(PointBatch<double> p, std::span<double> out) override;
  void materials(PointBatch<double> p, std::span<double> out) override;

 private:
  PlacedField(std::unique_ptr<Field> owned, const Placement& placement);
  template <class T> PointBatch<T> to_local(PointBatch<T> p);
  template <class T> BoxBatch<T> to_local(BoxBatch<T> b);
  template <class T> void gradients_of(PointBatch<T> p, std::span<FieldGradient<T>> out);

  // The shape's coordinates of the batch being evaluated, per element type.
  template <class V> struct Coords {
    std::vector<V> x, y, z;
    void resize(std::size_t n) { x.resize(n), y.resize(n), z.resize(n); }
  };
  template <class V> Coords<V>& scratch() {
    if constexpr (std::is_same_v<V, double>) return points_;
    else if constexpr (std::is_same_v<V, float>) return points_f_;
    else if constexpr (std::is_same_v<V, ia::Interval<double>>) return boxes_;
    else return boxes_f_;
  }

  std::unique_ptr<Field> owned_;  // set on clones
  Field* shape_;
  Placement placement_;
  Coords<double> points_;
  Coords<float> points_f_;
  Coords<ia::Interval<double>> boxes_;
  Coords<ia::Interval<float>> boxes_f_;
};

}  // namespace csg::render
