#pragma once
// The C++ spelling of the IR for the shared C-like printer, one target per
// kind of generated function: points in double or float (C arithmetic and
// csg::point), boxes in double or float (csg::ia::Interval) and 8 float
// boxes at a time (csg::ia::Interval8f), dual numbers for gradients
// (csg::dual). Semantics are the interpreter's
// (compiler/ir/interpreter.cpp) op for op, so point values are bit-equal.
#include <cstdint>
#include <string>

#include "compiler/backend/c_like/c_like_printer.hpp"

namespace csg::backend::cpp {

enum class Flavour { PointD, PointF, BoxD, BoxF, Box8F, DualD, DualF };

class CppTarget final : public c_like::Target {
 public:
  explicit CppTarget(Flavour flavour) : flavour_(flavour) {}
  // The printer's mode for this flavour.
  c_like::Mode mode() const;
  std::string type_name(ir::ValueType type, c_like::Mode mode) const override;
  std::string pattern(const ir::Instr& in, c_like::Mode mode) const override;
  std::string constant(const ir::Instr& in, c_like::Mode mode) const override;
  std::string bool_constant(bool value, c_like::Mode mode) const override;
  std::string param(std::int64_t index, c_like::Mode mode) const override;

 private:
  bool is_float() const {
    return flavour_ == Flavour::PointF || flavour_ == Flavour::BoxF || flavour_ == Flavour::Box8F ||
           flavour_ == Flavour::DualF;
  }
  Flavour flavour_;
};

// A C++ literal that reads back to exactly v (hex float; HUGE_VAL for
// infinities). NaN is an internal error: the IR has no NaN constant.
std::string double_literal(double v);
std::string float_literal(float v);
// An integer literal for any int64 (INT64_MIN included).
std::string int_literal(std::int64_t v);

}  // namespace csg::backend::cpp
