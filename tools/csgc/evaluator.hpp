#pragma once
// The interpreter behind `csgc eval`, set up once for a scene, a precision,
// parameter values and a time, then asked many queries.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/ir/ir.hpp"

namespace csg::cli {

enum class Precision { Double, Float };

struct Gradient {
  double dx, dy, dz;
};
struct BoxResult {
  bool empty;
  double lo, hi;
};

class Evaluator {
 public:
  Evaluator(const ir::Module& m, const ir::Function& scene, Precision precision, std::vector<double> params,
            double t);
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  double value(double x, double y, double z) const;
  Gradient gradient(double x, double y, double z) const;
  BoxResult box(double x0, double x1, double y0, double y1, double z0, double z1) const;
  std::string material_name(double x, double y, double z) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace csg::cli
