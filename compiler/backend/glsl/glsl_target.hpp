#pragma once
// The GLSL spelling of the IR for the shared C-like printer: points are
// float/bool, intervals vec2(lo, hi) and tri-state ints calling the prelude
// (prelude/ia_*.glsl).
#include <string>

#include "compiler/backend/c_like/c_like_printer.hpp"

namespace csg::backend::glsl {

class GlslTarget final : public c_like::Target {
 public:
  explicit GlslTarget(const ir::Module& module) : module_(module) {}
  std::string type_name(ir::ValueType type, c_like::Mode mode) const override;
  std::string pattern(const ir::Instr& in, c_like::Mode mode) const override;
  std::string constant(const ir::Instr& in, c_like::Mode mode) const override;
  std::string bool_constant(bool value, c_like::Mode mode) const override;
  std::string param(std::int64_t index, c_like::Mode mode) const override;

 private:
  const ir::Module& module_;
};

// A float literal that reads back to exactly v (INF for infinities).
std::string float_literal(float v);
// The float interval around the reals in [lo, hi] as the shader's
// flush-to-zero arithmetic reads it: outward to floats, then a denormal
// bound out to 0 or +-FLT_MIN (a denormal operand counts as 0 there, so a
// denormal pair would collapse); infinite bounds as in ia::Interval::of.
// Constants, params and t reach the shader through this.
struct FloatPair {
  float lo, hi;
};
FloatPair flushed_enclosure(double lo, double hi);

// "u_param_" + the param's name with anything but [A-Za-z0-9_] as '_'.
std::string param_uniform(const ir::ParamInfo& p);

}  // namespace csg::backend::glsl
