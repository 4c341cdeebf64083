#include "compiler/backend/cpp/cpp_target.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "compiler/support/internal_error.hpp"
#include "csg/interval/core.hpp"
#include "csg/interval/fp.hpp"

namespace csg::backend::cpp {
namespace {

using c_like::Mode;
using ir::Op;

// Point ops that are calls (the infix ones come from Ops.def). `f` is the
// float flavour: the std:: overloads pick float from the operand type.
std::string point_call(const ir::Instr& in, bool f) {
  switch (in.op) {
    case Op::Recip: return f ? "1.0f / $0" : "1.0 / $0";
    case Op::Pown: return "csg::point::pown($0, " + int_literal(in.iimm) + ")";
    case Op::Pow: return "csg::point::pow($0, $1)";
    case Op::Sqrt: return "std::sqrt($0)";
    case Op::Cbrt: return "std::cbrt($0)";
    case Op::Exp: return "std::exp($0)";
    case Op::Log: return "std::log($0)";
    case Op::Sin: return "std::sin($0)";
    case Op::Cos: return "std::cos($0)";
    case Op::Tan: return "std::tan($0)";
    case Op::Atan2: return "csg::point::atan2($0, $1)";
    case Op::Abs: return "std::abs($0)";
    case Op::Sign: return "csg::point::sign($0)";
    case Op::Min: return "csg::point::min($0, $1)";
    case Op::Max: return "csg::point::max($0, $1)";
    case Op::Floor: return "std::floor($0)";
    case Op::Fract: return "csg::point::fract($0)";
    case Op::Mod: return "csg::point::mod($0, $1)";
    case Op::RUnion: return "csg::point::r_union($0, $1, $2)";
    case Op::SmoothUnion: return "csg::point::smooth_union($0, $1, $2)";
    case Op::Asin: return "std::asin($0)";
    case Op::Acos: return "std::acos($0)";
    case Op::Atan: return "std::atan($0)";
    case Op::Sinh: return "std::sinh($0)";
    case Op::Cosh: return "std::cosh($0)";
    case Op::Tanh: return "std::tanh($0)";
    case Op::Ceil: return "std::ceil($0)";
    case Op::Trunc: return "std::trunc($0)";
    case Op::Log10: return "std::log10($0)";
    case Op::Const: return "$c";
    case Op::BConst: return "$b";
    case Op::Param: return "$p";
    case Op::X: return "x";
    case Op::Y: return "y";
    case Op::Z: return "z";
    case Op::T: return "t";
    case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: case Op::Neg: case Op::Sqr:
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne:
    case Op::And: case Op::Or: case Op::Not: case Op::Select:
      break;  // infix (Ops.def)
  }
  internal_error("cpp: no point spelling for " + std::string(ir::op_info(in.op).name));
}

// Interval ops: csg::ia has one overload set for Interval<T> and Interval8f.
std::string interval_call(const ir::Instr& in, Flavour fl) {
  switch (in.op) {
    case Op::Const: return "$c";
    case Op::BConst: return "$b";
    case Op::Param: return "$p";
    case Op::X: return "X";
    case Op::Y: return "Y";
    case Op::Z: return "Z";
    case Op::T:
      if (fl == Flavour::BoxD) return "csg::kernel::enclose_d(t)";
      if (fl == Flavour::BoxF) return "csg::kernel::enclose_f(t)";
      return "I8::broadcast(csg::kernel::enclose_f(t))";
    case Op::Add: return "ia::add($0, $1)";
    case Op::Sub: return "ia::sub($0, $1)";
    case Op::Mul: return "ia::mul($0, $1)";
    case Op::Div: return "ia::div($0, $1)";
    case Op::Neg: return "ia::neg($0)";
    case Op::Recip: return "ia::recip($0)";
    case Op::Sqr: return "ia::sqr($0)";
    case Op::Pown: return "ia::pown($0, " + int_literal(in.iimm) + ")";
    case Op::Pow: return "ia::pow($0, $1)";
    case Op::Sqrt: return "ia::sqrt($0)";
    case Op::Cbrt: return "ia::cbrt($0)";
    case Op::Exp: return "ia::exp($0)";
    case Op::Log: return "ia::log($0)";
    case Op::Sin: return "ia::sin($0)";
    case Op::Cos: return "ia::cos($0)";
    case Op::Tan: return "ia::tan($0)";
    case Op::Atan2: return "ia::atan2($0, $1)";
    case Op::Abs: return "ia::abs($0)";
    case Op::Sign: return "ia::sign($0)";
    case Op::Min: return "ia::min($0, $1)";
    case Op::Max: return "ia::max($0, $1)";
    case Op::Floor: return "ia::floor($0)";
    case Op::Fract: return "ia::fract($0)";
    case Op::Mod: return "ia::mod($0, $1)";
    case Op::RUnion: return "ia::r_union($0, $1, $2)";
    case Op::SmoothUnion: return "ia::smooth_union($0, $1, $2)";
    case Op::Asin: return "ia::asin($0)";
    case Op::Acos: return "ia::acos($0)";
    case Op::Atan: return "ia::atan($0)";
    case Op::Sinh: return "ia::sinh($0)";
    case Op::Cosh: return "ia::cosh($0)";
    case Op::Tanh: return "ia::tanh($0)";
    case Op::Ceil: return "ia::ceil($0)";
    case Op::Trunc: return "ia::trunc($0)";
    case Op::Log10: return "ia::log10($0)";
    case Op::Lt: return "ia::lt($0, $1)";
    case Op::Le: return "ia::le($0, $1)";
    case Op::Gt: return "ia::gt($0, $1)";
    case Op::Ge: return "ia::ge($0, $1)";
    case Op::Eq: return "ia::eq($0, $1)";
    case Op::Ne: return "ia::ne($0, $1)";
    case Op::And: return "ia::tri_and($0, $1)";
    case Op::Or: return "ia::tri_or($0, $1)";
    case Op::Not: return "ia::tri_not($0)";
    case Op::Select: return "ia::select($0, $1, $2)";
  }
  internal_error("cpp: bad op");
}

// Dual numbers (csg/dual.hpp): booleans are plain bools over the values.
std::string dual_call(const ir::Instr& in) {
  switch (in.op) {
    case Op::Const: return "$c";
    case Op::BConst: return "$b";
    case Op::Param: return "$p";
    case Op::X: return "dual::var_x(x)";
    case Op::Y: return "dual::var_y(y)";
    case Op::Z: return "dual::var_z(z)";
    case Op::T: return "dual::konst(t)";
    case Op::Add: return "dual::add($0, $1)";
    case Op::Sub: return "dual::sub($0, $1)";
    case Op::Mul: return "dual::mul($0, $1)";
    case Op::Div: return "dual::div($0, $1)";
    case Op::Neg: return "dual::neg($0)";
    case Op::Recip: return "dual::recip($0)";
    case Op::Sqr: return "dual::sqr($0)";
    case Op::Pown: return "dual::pown($0, " + int_literal(in.iimm) + ")";
    case Op::Pow: return "dual::pow($0, $1)";
    case Op::Sqrt: return "dual::sqrt($0)";
    case Op::Cbrt: return "dual::cbrt($0)";
    case Op::Exp: return "dual::exp($0)";
    case Op::Log: return "dual::log($0)";
    case Op::Sin: return "dual::sin($0)";
    case Op::Cos: return "dual::cos($0)";
    case Op::Tan: return "dual::tan($0)";
    case Op::Atan2: return "dual::atan2($0, $1)";
    case Op::Abs: return "dual::abs($0)";
    case Op::Sign: return "dual::sign($0)";
    case Op::Min: return "dual::min($0, $1)";
    case Op::Max: return "dual::max($0, $1)";
    case Op::Floor: return "dual::floor($0)";
    case Op::Fract: return "dual::fract($0)";
    case Op::Mod: return "dual::mod($0, $1)";
    case Op::RUnion: return "dual::r_union($0, $1, $2)";
    case Op::SmoothUnion: return "dual::smooth_union($0, $1, $2)";
    case Op::Asin: return "dual::asin($0)";
    case Op::Acos: return "dual::acos($0)";
    case Op::Atan: return "dual::atan($0)";
    case Op::Sinh: return "dual::sinh($0)";
    case Op::Cosh: return "dual::cosh($0)";
    case Op::Tanh: return "dual::tanh($0)";
    case Op::Ceil: return "dual::ceil($0)";
    case Op::Trunc: return "dual::trunc($0)";
    case Op::Log10: return "dual::log10($0)";
    case Op::Lt: return "$0.v < $1.v";
    case Op::Le: return "$0.v <= $1.v";
    case Op::Gt: return "$0.v > $1.v";
    case Op::Ge: return "$0.v >= $1.v";
    case Op::Eq: return "$0.v == $1.v";
    case Op::Ne: return "$0.v != $1.v";
    case Op::And: return "$0 && $1";
    case Op::Or: return "$0 || $1";
    case Op::Not: return "!$0";
    case Op::Select: return "$0 ? $1 : $2";
  }
  internal_error("cpp: bad op");
}

}  // namespace

std::string double_literal(double v) {
  if (std::isnan(v)) internal_error("cpp: NaN literal");
  if (std::isinf(v)) return v > 0 ? "HUGE_VAL" : "-HUGE_VAL";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::hex);
  std::string s(buf, r.ptr);
  return s[0] == '-' ? "-0x" + s.substr(1) : "0x" + s;
}

std::string float_literal(float v) {
  if (std::isnan(v)) internal_error("cpp: NaN literal");
  if (std::isinf(v)) return v > 0 ? "HUGE_VALF" : "-HUGE_VALF";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::hex);
  std::string s(buf, r.ptr);
  return (s[0] == '-' ? "-0x" + s.substr(1) : "0x" + s) + "f";
}

std::string int_literal(std::int64_t v) {
  if (v == std::numeric_limits<std::int64_t>::min()) return "(-9223372036854775807 - 1)";
  return std::to_string(v);
}

Mode CppTarget::mode() const {
  switch (flavour_) {
    case Flavour::PointD:
    case Flavour::PointF:
    case Flavour::DualD:
    case Flavour::DualF: return Mode::Point;
    case Flavour::BoxD:
    case Flavour::BoxF:
    case Flavour::Box8F: return Mode::Interval;
  }
  internal_error("cpp: bad flavour");
}

std::string CppTarget::type_name(ir::ValueType type, Mode) const {
  const bool num = type == ir::ValueType::F;
  switch (flavour_) {
    case Flavour::PointD: return num ? "double" : "bool";
    case Flavour::PointF: return num ? "float" : "bool";
    case Flavour::BoxD: return num ? "Id" : "ia::Tri";
    case Flavour::BoxF: return num ? "If" : "ia::Tri";
    case Flavour::Box8F: return num ? "I8" : "ia::Tri8";
    case Flavour::DualD: return num ? "Dd" : "bool";
    case Flavour::DualF: return num ? "Df" : "bool";
  }
  internal_error("cpp: bad flavour");
}

std::string CppTarget::pattern(const ir::Instr& in, Mode) const {
  if (flavour_ == Flavour::DualD || flavour_ == Flavour::DualF) return dual_call(in);
  if (mode() == Mode::Interval) return interval_call(in, flavour_);
  const std::string infix = c_like::c_point_infix(in.op);
  return infix.empty() ? point_call(in, is_float()) : infix;
}

// A point constant is the double imm (rounded to nearest in float); a box
// constant the enclosure of its real value, as the interpreter's boxes take it.
std::string CppTarget::constant(const ir::Instr& in, Mode) const {
  const double lo = in.inexact() ? in.lo : in.imm, hi = in.inexact() ? in.hi : in.imm;
  switch (flavour_) {
    case Flavour::PointD: return double_literal(in.imm);
    case Flavour::PointF: return float_literal(static_cast<float>(in.imm));
    case Flavour::DualD: return "dual::konst(" + double_literal(in.imm) + ")";
    case Flavour::DualF: return "dual::konst(" + float_literal(static_cast<float>(in.imm)) + ")";
    case Flavour::BoxD: {
      const ia::Intervald r = ia::Intervald::of(lo, hi);
      return "Id{" + double_literal(r.lo) + ", " + double_literal(r.hi) + "}";
    }
    case Flavour::BoxF:
    case Flavour::Box8F: {
      const ia::Intervalf r = ia::Intervalf::of(ia::float_down(lo), ia::float_up(hi));
      const std::string f = "If{" + float_literal(r.lo) + ", " + float_literal(r.hi) + "}";
      return flavour_ == Flavour::BoxF ? f : "I8::broadcast(" + f + ")";
    }
  }
  internal_error("cpp: bad flavour");
}

std::string CppTarget::bool_constant(bool value, Mode) const {
  switch (flavour_) {
    case Flavour::PointD:
    case Flavour::PointF:
    case Flavour::DualD:
    case Flavour::DualF: return value ? "true" : "false";
    case Flavour::BoxD:
    case Flavour::BoxF: return value ? "ia::Tri::True" : "ia::Tri::False";
    case Flavour::Box8F: return value ? "csg::kernel::tri8(true)" : "csg::kernel::tri8(false)";
  }
  internal_error("cpp: bad flavour");
}

std::string CppTarget::param(std::int64_t index, Mode) const {
  if (index < 0) internal_error("cpp: negative param index");
  const std::string p = "params[" + std::to_string(index) + "]";
  switch (flavour_) {
    case Flavour::PointD: return p;
    case Flavour::PointF: return "static_cast<float>(" + p + ")";
    case Flavour::DualD: return "dual::konst(" + p + ")";
    case Flavour::DualF: return "dual::konst(static_cast<float>(" + p + "))";
    case Flavour::BoxD: return "csg::kernel::enclose_d(" + p + ")";
    case Flavour::BoxF: return "csg::kernel::enclose_f(" + p + ")";
    case Flavour::Box8F: return "I8::broadcast(csg::kernel::enclose_f(" + p + "))";
  }
  internal_error("cpp: bad flavour");
}

}  // namespace csg::backend::cpp
