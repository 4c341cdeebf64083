#pragma once
// The Field interface: what every renderer evaluates, and all it may assume
// about a scene's function (docs/architecture.md, "What renderers rely on").
// Batch-first: every call takes spans of points or boxes (structure of
// arrays), in float or double, so a SIMD tape VM or a compiled 8-lane kernel
// fills a batch per call; the interpreter loops.
// Time and param values are bound to a Field (set_inputs), not passed per call.
// A Field is not thread-safe (evaluators keep scratch): clone() one per thread.
#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>

#include "csg/interval.hpp"

namespace csg::render {

template <class T> struct PointBatch {
  std::span<const T> x, y, z;  // equal lengths
  std::size_t size() const { return x.size(); }
};

template <class T> struct BoxBatch {
  std::span<const ia::Interval<T>> x, y, z;  // equal lengths
  std::size_t size() const { return x.size(); }
};

// What every Field implementation checks first: the batch's spans and the
// output have one length (std::invalid_argument otherwise).
template <class T> void check_sizes(const PointBatch<T>& p, std::size_t out) {
  if (p.y.size() != p.x.size() || p.z.size() != p.x.size() || out != p.x.size())
    throw std::invalid_argument("Field: point batch spans of different lengths");
}
template <class T> void check_sizes(const BoxBatch<T>& b, std::size_t out) {
  if (b.y.size() != b.x.size() || b.z.size() != b.x.size() || out != b.x.size())
    throw std::invalid_argument("Field: box batch spans of different lengths");
}

template <class T> struct FieldGradient {
  T value, dx, dy, dz;
};

// A point colour (docs/language.md, "Point colour"): r, g, b and specular.
struct PointColour {
  double channel[4];
};

// An axis-aligned region of space, in double.
struct Region {
  double lo[3], hi[3];
};

class Field {
 public:
  virtual ~Field() = default;

  // An independent Field (own scratch, same inputs): one per thread.
  virtual std::unique_ptr<Field> clone() const = 0;
  // A Field that equals this one on `region` (same point values, enclosures
  // at least as tight and still sound there), possibly cheaper: a tape VM
  // prunes min/max branches decided over the region. Outside the region it
  // may answer anything. The default is clone(), which is always valid.
  virtual std::unique_ptr<Field> specialize(const Region& region) const {
    (void)region;
    return clone();
  }
  // Whether specialize() can return a Field cheaper than this one anywhere:
  // false when it would only copy it (the default's clone; a tape with no
  // choice left to decide), so callers skip it and keep this Field.
  virtual bool specializable() const { return false; }
  // Time and every param value, in the scene description's param order.
  virtual void set_inputs(double t, std::span<const double> params) = 0;

  // The field f (f < 0 inside) at each point.
  virtual void points(PointBatch<double> p, std::span<double> out) = 0;
  virtual void points(PointBatch<float> p, std::span<float> out) = 0;
  // A sound enclosure of f over each box (NaN bounds: may be undefined there;
  // empty: undefined everywhere there). Float boxes also round time outward.
  virtual void boxes(BoxBatch<double> b, std::span<ia::Interval<double>> out) = 0;
  virtual void boxes(BoxBatch<float> b, std::span<ia::Interval<float>> out) = 0;
  // f and its exact derivatives (forward mode) at each point.
  virtual void gradients(PointBatch<double> p, std::span<FieldGradient<double>> out) = 0;
  virtual void gradients(PointBatch<float> p, std::span<FieldGradient<float>> out) = 0;
  // The surface function that shades a hit (its central-difference gradient
  // is the normal; docs/rendering.md), at each point.
  virtual void surface_points(PointBatch<double> p, std::span<double> out) = 0;
  // The material result at each point, as the scene computes it: an index
  // into the scene description's materials, or anything else (a renderer
  // maps out-of-range and NaN to material 0).
  virtual void materials(PointBatch<double> p, std::span<double> out) = 0;
  // The colour result at each point, for a scene that has one
  // (SceneDesc::point_colour); renderers call it only at hits. Fields of
  // scenes without one need not implement it.
  virtual void colours(PointBatch<double> p, std::span<PointColour> out) {
    (void)p;
    (void)out;
    throw std::logic_error("Field: this scene has no colour result");
  }

  // One-element conveniences over the batch calls.
  double point(double x, double y, double z) { return one(&Field::points, x, y, z); }
  double surface_point(double x, double y, double z) { return one(&Field::surface_points, x, y, z); }
  double material(double x, double y, double z) { return one(&Field::materials, x, y, z); }
  template <class T> ia::Interval<T> box(ia::Interval<T> x, ia::Interval<T> y, ia::Interval<T> z) {
    ia::Interval<T> r = ia::Interval<T>::point(T(0));
    boxes(BoxBatch<T>{{&x, 1}, {&y, 1}, {&z, 1}}, {&r, 1});
    return r;
  }
  template <class T> FieldGradient<T> gradient(T x, T y, T z) {
    FieldGradient<T> g{};
    gradients(PointBatch<T>{{&x, 1}, {&y, 1}, {&z, 1}}, {&g, 1});
    return g;
  }

 private:
  double one(void (Field::*fn)(PointBatch<double>, std::span<double>), double x, double y, double z) {
    double r = 0;
    (this->*fn)(PointBatch<double>{{&x, 1}, {&y, 1}, {&z, 1}}, {&r, 1});
    return r;
  }
};

}  // namespace csg::render
