// Calls: user functions (inlined), sampling s(q), and the built-ins.
#include <cmath>
#include <fmt/format.h>

#include "compiler/ir/printer.hpp"
#include "compiler/lower/lowerer.hpp"
#include "compiler/sema/binding.hpp"
#include "compiler/support/internal_error.hpp"

namespace csg::lower {

using fe::Type;
using ir::Op;
using sema::Builtin;

Value Lowerer::eval_call(const fe::CallExpr& e, const Ctx& ctx) {
  if (e.callee->kind == fe::ExprKind::Name) {
    const auto& name = static_cast<const fe::NameExpr&>(*e.callee).name;
    if (!ctx.scope.locals.find(name) && !sema::find_point_name(name)) {
      if (const sema::BuiltinInfo* b = sema::find_builtin(name)) return call_builtin(e, b->id, ctx);
      sema::ProgramScopes::Lookup found = top_.find(ctx.scope.module, name);
      CSG_CHECK(found.found.has_value(), "lowering: unresolved callee '" + name + "'");
      if (std::holds_alternative<fe::FnItem>(top_.item(*found.found))) return call_function(e, *found.found, ctx);
    }
  }
  return sample_call(e, ctx);
}

Value Lowerer::call_function(const fe::CallExpr& e, sema::TopLevelRef fn_ref, const Ctx& ctx) {
  const auto& fn = std::get<fe::FnItem>(top_.item(fn_ref));
  std::vector<sema::FormalParam> formals;
  for (const fe::FnParam& p : fn.params) formals.push_back({p.name, p.default_value != nullptr, std::nullopt});
  sema::BoundArgs bound = sema::bind_arguments(formals, e.args, fn.name, e.span);
  Ctx callee{Scope{Env(), fn_ref.module}, ctx.point};
  for (std::size_t p = 0; p < fn.params.size(); ++p) {
    const fe::FnParam& param = fn.params[p];
    Value v;
    if (bound.arg_for_param[p] >= 0) {
      // Shape arguments are closures over the argument expression.
      const fe::Expr& a = *e.args[static_cast<std::size_t>(bound.arg_for_param[p])].value;
      v = eval_as(a, ctx, param.type);
      if (v.kind == Value::Kind::Num && v.written == nullptr) v.written = &a;
    } else {
      CSG_CHECK(param.default_value != nullptr, "lowering: missing argument '" + param.name + "'");
      v = eval_as(*param.default_value, callee, param.type);  // sees the earlier parameters
    }
    callee.scope.locals = callee.scope.locals.bind(param.name, v);
  }
  return eval_as(*fn.body, callee, fn.return_type ? *fn.return_type : fn.body->type);
}

// Blend parameters the formula divides by (docs/stdlib.md, "Blend
// parameters"). smooth_min's width k (smooth_union, smooth_intersection,
// smooth_difference): at k = 0 a point gives min or max (or NaN) and a box
// nothing, below it the formula is no blend; so a constant k must be > 0 and
// a param k declared above 0. pasko_union's a1, a2 (blend_union,
// blend_intersection) must not be 0, rfunction_union's alpha (r_union,
// r_intersection, r_difference) not -1, the same way. Other values (t, the
// point) are the caller's to keep in range.
void Lowerer::check_divisor(const Value& v, const fe::Expr& here, Divisor need) {
  struct Rule {
    const char* what;
    const char* rule;
    const char* why;
    double at;        // the value excluded (and, for positive, all below it)
    bool positive;
  };
  static constexpr Rule kRules[] = {
      {"the blend width k", "greater than 0",
       "smooth_min, smooth_union, smooth_intersection and smooth_difference divide by it", 0, true},
      {"the blend scale a1 or a2", "nonzero", "pasko_union, blend_union and blend_intersection divide by it", 0,
       false},
      {"the R-function alpha", "other than -1",
       "rfunction_union, r_union, r_intersection and r_difference divide by 1 + alpha", -1, false},
  };
  const Rule& r = kRules[static_cast<std::size_t>(need)];
  auto fits = [&](double lo, double hi) { return lo > r.at || (!r.positive && hi < r.at); };
  const fe::Expr& at = v.written != nullptr ? *v.written : here;
  if (const std::optional<std::int64_t> i = em().param_of(v.c[0])) {
    const ir::ParamInfo& info = module_.params.at(static_cast<std::size_t>(*i));
    if (fits(info.lo, info.hi)) return;
    diags_.error(fe::DiagKind::InvalidRange, at.span,
                 fmt::format("{} must be {} ({}); it is param '{}', whose range [{}, {}] does not keep it so",
                             r.what, r.rule, r.why, info.name, ir::format_number(info.lo),
                             ir::format_number(info.hi)));
    failed_ = true;
    return;
  }
  const std::optional<ir::ConstValue> c = em().const_value(v.c[0]);
  if (!c || fits(c->range.lo, c->range.hi)) return;  // not a constant, or one in range
  diags_.error(fe::DiagKind::InvalidRange, at.span,
               fmt::format("{} must be {} ({}), got {}", r.what, r.rule, r.why, ir::format_number(c->near)));
  failed_ = true;
}

Value Lowerer::sample_call(const fe::CallExpr& e, const Ctx& ctx) {
  const ShapeNode* s = eval_shape(*e.callee, ctx);
  Value q = eval_numeric(*e.args.at(0).value, ctx);
  CSG_CHECK(q.n == 3, "lowering: sampling needs a vec3 point");
  ShapeNode fixed;
  fixed.kind = ShapeNode::Kind::Fixed;
  fixed.fixed = sample(s, Point{q.c[0], q.c[1], q.c[2]});
  return Value::of_shape(new_shape(fixed));
}

Value Lowerer::vector_constructor(const fe::CallExpr& e, int n, const Ctx& ctx) {
  ValueId out[4];
  int k = 0;
  for (const fe::Arg& arg : e.args) {
    Value v = eval_numeric(*arg.value, ctx);
    for (int i = 0; i < v.n && k < 4; ++i) out[k++] = v.c[static_cast<std::size_t>(i)];
  }
  if (k == 1)
    for (; k < n; ++k) out[k] = out[0];  // vec3(a) broadcasts
  CSG_CHECK(k == n, "lowering: wrong vector size");
  return Value::vector(out, n);
}

Value Lowerer::call_builtin(const fe::CallExpr& e, Builtin id, const Ctx& ctx) {
  const sema::BuiltinInfo& info = sema::builtin_info(id);
  if (info.positional_only) return vector_constructor(e, sema::vector_constructor_size(id), ctx);
  if (id == Builtin::Material) return material_value(e, ctx);
  if (id == Builtin::Place) return place_shape(e, ctx);
  if (id == Builtin::Len || id == Builtin::Sum || (e.args.size() == 1 && fe::is_array(e.args[0].value->type)))
    return call_array_builtin(e, id, ctx);
  std::vector<sema::FormalParam> formals;
  for (const sema::BuiltinParam& p : info.params) formals.push_back({p.name, !p.required, std::nullopt});
  sema::BoundArgs bound = sema::bind_arguments(formals, e.args, info.name, e.span);
  auto arg = [&](std::size_t i) -> const fe::Expr& {
    CSG_CHECK(bound.arg_for_param.at(i) >= 0, "lowering: missing built-in argument");
    return *e.args[static_cast<std::size_t>(bound.arg_for_param[i])].value;
  };
  auto unary = [&](Op op) { return map_components(op, eval_numeric(arg(0), ctx)); };
  auto binary = [&](Op op) {
    Value a = eval_numeric(arg(0), ctx);
    return componentwise(op, a, eval_numeric(arg(1), ctx));
  };
  auto shapes = [&](ShapeNode::Kind kind) {
    const ShapeNode* a = eval_shape(arg(0), ctx);
    return Value::of_shape(combine(kind, a, eval_shape(arg(1), ctx)));
  };
  switch (id) {
    case Builtin::Sqrt: return unary(Op::Sqrt);
    case Builtin::Cbrt: return unary(Op::Cbrt);
    case Builtin::Exp: return unary(Op::Exp);
    case Builtin::Log: return unary(Op::Log);
    case Builtin::Sin: return unary(Op::Sin);
    case Builtin::Cos: return unary(Op::Cos);
    case Builtin::Tan: return unary(Op::Tan);
    case Builtin::Abs: return unary(Op::Abs);
    case Builtin::Sign: return unary(Op::Sign);
    case Builtin::Floor: return unary(Op::Floor);
    case Builtin::Fract: return unary(Op::Fract);
    case Builtin::Asin: return unary(Op::Asin);
    case Builtin::Acos: return unary(Op::Acos);
    case Builtin::Atan: return unary(Op::Atan);
    case Builtin::Sinh: return unary(Op::Sinh);
    case Builtin::Cosh: return unary(Op::Cosh);
    case Builtin::Tanh: return unary(Op::Tanh);
    case Builtin::Ceil: return unary(Op::Ceil);
    case Builtin::Trunc: return unary(Op::Trunc);
    case Builtin::Log10: return unary(Op::Log10);
    case Builtin::Atan2: return binary(Op::Atan2);
    case Builtin::Pow: return binary(Op::Pow);
    case Builtin::Mod: return binary(Op::Mod);
    case Builtin::Min:
      return e.type == Type::Shape ? shapes(ShapeNode::Kind::Union) : binary(Op::Min);
    case Builtin::Max:
      return e.type == Type::Shape ? shapes(ShapeNode::Kind::Intersect) : binary(Op::Max);
    case Builtin::Clamp: {
      Value v = binary(Op::Max);
      return componentwise(Op::Min, v, eval_numeric(arg(2), ctx));
    }
    case Builtin::RfunctionUnion:
    case Builtin::SmoothMin: {
      const ValueId a = eval_numeric(arg(0), ctx).c[0], b = eval_numeric(arg(1), ctx).c[0];
      const Value k = eval_numeric(arg(2), ctx);
      const ValueId p = k.c[0];
      check_divisor(k, arg(2), id == Builtin::SmoothMin ? Divisor::BlendWidth : Divisor::RAlpha);
      return Value::number(em().ternary(id == Builtin::RfunctionUnion ? Op::RUnion : Op::SmoothUnion, a, b, p));
    }
    case Builtin::PaskoUnion: {
      ValueId v[5];
      for (std::size_t i = 0; i < 5; ++i) {
        const Value a = eval_numeric(arg(i), ctx);
        if (i >= 3) check_divisor(a, arg(i), Divisor::BlendScale);
        v[i] = a.c[0];
      }
      return Value::number(em().pasko_union(v[0], v[1], v[2], v[3], v[4]));
    }
    case Builtin::Select: return select_value(cond_to_bool(eval_cond(arg(0), ctx)), arg(1), arg(2), e.type, ctx);
    case Builtin::Vec2:
    case Builtin::Vec3:
    case Builtin::Vec4: return vector_constructor(e, sema::vector_constructor_size(id), ctx);
    case Builtin::Dot:
    case Builtin::Length:
    case Builtin::Normalize: {
      Value a = eval_numeric(arg(0), ctx);
      Value b = id == Builtin::Dot ? eval_numeric(arg(1), ctx) : a;
      ValueId sum = id == Builtin::Dot ? em().binary(Op::Mul, a.c[0], b.c[0]) : em().unary(Op::Sqr, a.c[0]);
      for (int i = 1; i < a.n; ++i) {
        const auto u = static_cast<std::size_t>(i);
        ValueId term = id == Builtin::Dot ? em().binary(Op::Mul, a.c[u], b.c[u]) : em().unary(Op::Sqr, a.c[u]);
        sum = em().binary(Op::Add, sum, term);
      }
      if (id == Builtin::Dot) return Value::number(sum);
      ValueId length = em().unary(Op::Sqrt, sum);
      if (id == Builtin::Length) return Value::number(length);
      return componentwise(Op::Div, a, Value::number(length));
    }
    case Builtin::Cross: {
      Value a = eval_numeric(arg(0), ctx);
      Value b = eval_numeric(arg(1), ctx);
      auto term = [&](std::size_t i, std::size_t j) {
        return em().binary(Op::Sub, em().binary(Op::Mul, a.c[i], b.c[j]), em().binary(Op::Mul, a.c[j], b.c[i]));
      };
      ValueId out[3] = {term(1, 2), term(2, 0), term(0, 1)};
      return Value::vector(out, 3);
    }
    case Builtin::Union: return shapes(ShapeNode::Kind::Union);
    case Builtin::Intersection: return shapes(ShapeNode::Kind::Intersect);
    case Builtin::Difference: return shapes(ShapeNode::Kind::Difference);
    case Builtin::Complement:
      return Value::of_shape(combine(ShapeNode::Kind::Complement, eval_shape(arg(0), ctx), nullptr));
    case Builtin::Paint: {
      ShapeNode node;
      node.kind = ShapeNode::Kind::Paint;
      node.a = eval_shape(arg(0), ctx);
      Value m = eval(arg(1), ctx);
      CSG_CHECK(m.kind == Value::Kind::Material, "lowering: paint needs a material");
      node.material = m.c[0];
      node.material_expr = &arg(1);
      node.scope = ctx.scope;
      return Value::of_shape(new_shape(node));
    }
    case Builtin::Material: return material_value(e, ctx);
    case Builtin::BlendPaint: {
      // Evaluated where it is called (inside a blend's shape body): a fixed sample.
      const ValueId field = eval_num(arg(0), ctx);
      const Sample a = sample(eval_shape(arg(1), ctx), ctx.point);
      const Sample b = sample(eval_shape(arg(2), ctx), ctx.point);
      ShapeNode node;
      node.kind = ShapeNode::Kind::Fixed;
      node.fixed = blend_samples(field, a, b, [&] { return eval_num(arg(3), ctx); });
      return Value::of_shape(new_shape(node));
    }
    case Builtin::Place: return place_shape(e, ctx);
    case Builtin::Len:
    case Builtin::Sum: return call_array_builtin(e, id, ctx);  // not reached: routed above
  }
  internal_error("lowering: unknown built-in");
}

}  // namespace csg::lower
