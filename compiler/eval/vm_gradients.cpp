// Forward-mode gradients, one point at a time: the interpreter's
// GradientEvaluator formulas (compiler/ir/interpreter.cpp), term for term.
#include <algorithm>
#include <cmath>

#include "compiler/eval/vm.hpp"
#include "compiler/ir/scalar_ops.hpp"

namespace csg::eval {

template <class T>
void Vm::gradients(const Tape& tape, render::PointBatch<T> pb, std::span<render::FieldGradient<T>> out,
                   const Inputs& in) {
  namespace s = ir::scalar;
  using D = Dual<T>;
  std::vector<D>& slots = [this]() -> std::vector<D>& {
    if constexpr (std::is_same_v<T, double>) return duals_d_;
    else return duals_f_;
  }();
  slots.resize(std::max<std::size_t>(tape.num_slots, 1));
  D* v = slots.data();
  // k * d, with 0 * anything = 0 so a constant operand's zero derivative
  // does not turn into NaN where k is infinite.
  const auto scale = [](const D& d, T k, T value) {
    const auto m = [k](T e) { return e == T(0) ? T(0) : e * k; };
    return D{value, m(d.dx), m(d.dy), m(d.dz)};
  };
  const auto sum = [](const D& p, const D& q, T value) { return D{value, p.dx + q.dx, p.dy + q.dy, p.dz + q.dz}; };
  const auto konst = [](T value) { return D{value, 0, 0, 0}; };
  const auto truth = [](bool b) { return D{b ? T(1) : T(0), 0, 0, 0}; };
  const T t = static_cast<T>(in.t);
  for (std::size_t e = 0; e < out.size(); ++e) {
    const T x = pb.x[e], y = pb.y[e], z = pb.z[e];
    for (const Instr& st : tape.instrs) {
      const D a = v[st.a], b = v[st.b], c = v[st.c];
      D r;
      switch (st.op) {
        case ir::Op::Const: r = konst(static_cast<T>(st.imm)); break;
        case ir::Op::X: r = {x, 1, 0, 0}; break;
        case ir::Op::Y: r = {y, 0, 1, 0}; break;
        case ir::Op::Z: r = {z, 0, 0, 1}; break;
        case ir::Op::T: r = konst(t); break;
        case ir::Op::Param: r = konst(static_cast<T>(in.params[static_cast<std::size_t>(st.iimm)])); break;
        case ir::Op::Add: r = sum(a, b, a.v + b.v); break;
        case ir::Op::Sub: r = sum(a, scale(b, T(-1), 0), a.v - b.v); break;
        case ir::Op::Mul: r = sum(scale(a, b.v, 0), scale(b, a.v, 0), a.v * b.v); break;
        case ir::Op::Div: {
          const T q = a.v / b.v;
          r = sum(scale(a, T(1) / b.v, 0), scale(b, -q / b.v, 0), q);
          break;
        }
        case ir::Op::Neg: r = scale(a, T(-1), -a.v); break;
        case ir::Op::Recip: r = scale(a, T(-1) / (a.v * a.v), T(1) / a.v); break;
        case ir::Op::Sqr: r = scale(a, T(2) * a.v, a.v * a.v); break;
        case ir::Op::Pown:
          r = scale(a, st.iimm == 0 ? T(0) : static_cast<T>(st.iimm) * s::pown(a.v, st.iimm - 1),
                    s::pown(a.v, st.iimm));
          break;
        case ir::Op::Pow: {
          const T p = s::pow(a.v, b.v);
          r = sum(scale(a, b.v * s::pow(a.v, b.v - T(1)), 0), scale(b, p * std::log(a.v), 0), p);
          break;
        }
        case ir::Op::Sqrt: {
          const T q = std::sqrt(a.v);
          r = scale(a, T(1) / (T(2) * q), q);
          break;
        }
        case ir::Op::Cbrt: {
          const T q = std::cbrt(a.v);
          r = scale(a, T(1) / (T(3) * q * q), q);
          break;
        }
        case ir::Op::Exp: {
          const T ex = std::exp(a.v);
          r = scale(a, ex, ex);
          break;
        }
        case ir::Op::Log: r = scale(a, T(1) / a.v, std::log(a.v)); break;
        case ir::Op::Sin: r = scale(a, std::cos(a.v), std::sin(a.v)); break;
        case ir::Op::Cos: r = scale(a, -std::sin(a.v), std::cos(a.v)); break;
        case ir::Op::Tan: {
          const T q = std::tan(a.v);
          r = scale(a, T(1) + q * q, q);
          break;
        }
        case ir::Op::Atan2: {
          const T den = a.v * a.v + b.v * b.v;
          r = sum(scale(a, b.v / den, 0), scale(b, -a.v / den, 0), s::atan2(a.v, b.v));
          break;
        }
        case ir::Op::Abs: r = scale(a, a.v > 0 ? T(1) : a.v < 0 ? T(-1) : T(0), std::abs(a.v)); break;
        case ir::Op::Sign: r = konst(s::sign(a.v)); break;
        case ir::Op::Min: r = b.v < a.v ? b : a; r.v = s::min(a.v, b.v); break;
        case ir::Op::Max: r = b.v > a.v ? b : a; r.v = s::max(a.v, b.v); break;
        case ir::Op::Floor: r = konst(std::floor(a.v)); break;
        case ir::Op::Fract: r = a; r.v = s::fract(a.v); break;
        case ir::Op::Mod: r = sum(a, scale(b, -std::floor(a.v / b.v), 0), s::mod(a.v, b.v)); break;
        case ir::Op::Lt: r = truth(a.v < b.v); break;
        case ir::Op::Le: r = truth(a.v <= b.v); break;
        case ir::Op::Gt: r = truth(a.v > b.v); break;
        case ir::Op::Ge: r = truth(a.v >= b.v); break;
        case ir::Op::Eq: r = truth(a.v == b.v); break;
        case ir::Op::Ne: r = truth(a.v != b.v); break;
        case ir::Op::BConst: r = truth(st.iimm != 0); break;
        case ir::Op::And: r = truth(a.v != 0 && b.v != 0); break;
        case ir::Op::Or: r = truth(a.v != 0 || b.v != 0); break;
        case ir::Op::Not: r = truth(a.v == 0); break;
        case ir::Op::Select: r = a.v != 0 ? b : c; break;
        case ir::Op::RUnion: {  // as the interpreter's GradientEvaluator
          const T al = c.v, d = a.v - al * b.v;
          const T raw = d * d + (T(1) - al * al) * (b.v * b.v);
          const T sq = std::sqrt(std::abs(raw)), den = T(1) + al;
          const T k = sq == T(0) ? T(0) : (raw < 0 ? T(-1) : T(1)) / sq;
          const T f = s::r_union(a.v, b.v, al);
          r = sum(sum(scale(a, (T(1) - k * d) / den, 0), scale(b, (T(1) - k * (b.v - al * a.v)) / den, 0), 0),
                  scale(c, (k * a.v * b.v - f) / den, 0), f);
          break;
        }
        case ir::Op::SmoothUnion: {
          const T h = s::smooth_union_h(a.v, b.v, c.v);
          r = sum(sum(scale(a, h, 0), scale(b, T(1) - h, 0), 0), scale(c, -h * (T(1) - h), 0),
                  s::smooth_union(a.v, b.v, c.v));
          break;
        }
        case ir::Op::Asin: r = scale(a, T(1) / std::sqrt(T(1) - a.v * a.v), std::asin(a.v)); break;
        case ir::Op::Acos: r = scale(a, T(-1) / std::sqrt(T(1) - a.v * a.v), std::acos(a.v)); break;
        case ir::Op::Atan: r = scale(a, T(1) / (T(1) + a.v * a.v), std::atan(a.v)); break;
        case ir::Op::Sinh: r = scale(a, std::cosh(a.v), std::sinh(a.v)); break;
        case ir::Op::Cosh: r = scale(a, std::sinh(a.v), std::cosh(a.v)); break;
        case ir::Op::Tanh: r = scale(a, T(1) - std::tanh(a.v) * std::tanh(a.v), std::tanh(a.v)); break;
        case ir::Op::Ceil: r = konst(std::ceil(a.v)); break;
        case ir::Op::Trunc: r = konst(std::trunc(a.v)); break;
        case ir::Op::Log10: r = scale(a, T(1) / (a.v * T(2.30258509299404568402)), std::log10(a.v)); break;
      }
      v[st.out] = r;
    }
    const D& f = v[tape.results[0]];
    out[e] = {f.v, f.dx, f.dy, f.dz};
  }
}

template void Vm::gradients<double>(const Tape&, render::PointBatch<double>,
                                    std::span<render::FieldGradient<double>>, const Inputs&);
template void Vm::gradients<float>(const Tape&, render::PointBatch<float>, std::span<render::FieldGradient<float>>,
                                   const Inputs&);

}  // namespace csg::eval
