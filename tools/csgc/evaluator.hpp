#pragma once
// What `csgc eval` queries: a scene's render::Field (the interpreter's, or a
// compiled kernel's), set up once for a precision, params and a time, then
// asked many queries.
#include <memory>
#include <string>

#include "runtime/render/core/field.hpp"
#include "runtime/render/core/scene.hpp"

namespace csg::cli {

enum class Precision { Double, Float };

struct Gradient {
  double dx, dy, dz;
};
struct BoxResult {
  bool empty;
  double lo, hi;
};
// The material a renderer shades a hit at the point with, and its colour and
// specular there (the scene's point colour, where it has one).
struct Shading {
  std::string material;
  double r, g, b, specular;
};

class Evaluator {
 public:
  // `field` already bound to the time and params (Field::set_inputs).
  Evaluator(std::unique_ptr<render::Field> field, render::SceneDesc scene, Precision precision);
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  double value(double x, double y, double z) const;
  Gradient gradient(double x, double y, double z) const;
  BoxResult box(double x0, double x1, double y0, double y1, double z0, double z1) const;
  // The material in double precision (the Field has no float materials).
  std::string material_name(double x, double y, double z) const;
  // In double precision, like the material.
  Shading shading(double x, double y, double z) const;

 private:
  std::unique_ptr<render::Field> field_;  // queries use its scratch
  render::SceneDesc scene_;
  Precision precision_;
};

}  // namespace csg::cli
