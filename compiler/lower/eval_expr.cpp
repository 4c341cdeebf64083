// Expressions other than calls: names, operators, members, if, blocks.
#include "compiler/lower/lowerer.hpp"
#include "compiler/support/internal_error.hpp"

namespace csg::lower {

using fe::Type;
using ir::Op;

Value Value::number(ValueId v) {
  Value out;
  out.kind = Kind::Num;
  out.c[0] = v;
  return out;
}
Value Value::vector(const ValueId* comps, int n) {
  Value out;
  out.kind = n == 1 ? Kind::Num : Kind::Vec;
  out.n = n;
  for (int i = 0; i < n; ++i) out.c[static_cast<std::size_t>(i)] = comps[i];
  return out;
}
Value Value::condition(const CondNode* c) {
  Value out;
  out.kind = Kind::Bool;
  out.cond = c;
  return out;
}
Value Value::material(ValueId id, std::optional<Colour> colour) {
  Value out;
  out.kind = Kind::Material;
  out.c[0] = id;
  out.colour = colour;
  return out;
}
Value Value::of_shape(const ShapeNode* s) {
  Value out;
  out.kind = Kind::Shape;
  out.shape = s;
  return out;
}
Value Value::array(std::vector<Value> items) {
  Value out;
  out.kind = Kind::Array;
  out.items = std::make_shared<const std::vector<Value>>(std::move(items));
  return out;
}

Value Lowerer::eval(const fe::Expr& e, const Ctx& ctx) {
  switch (e.kind) {
    case fe::ExprKind::Number: {
      const auto& n = static_cast<const fe::NumberExpr&>(e);
      return Value::number(em().num(ir::ConstValue{{n.lo, n.hi}, n.value}));
    }
    case fe::ExprKind::Bool: {
      CondNode c;
      c.kind = CondNode::Kind::Const;
      c.value = static_cast<const fe::BoolExpr&>(e).value;
      return Value::condition(new_cond(c));
    }
    case fe::ExprKind::Name: return eval_name(static_cast<const fe::NameExpr&>(e), ctx);
    case fe::ExprKind::Unary: return eval_unary(static_cast<const fe::UnaryExpr&>(e), ctx);
    case fe::ExprKind::Binary: return eval_binary(static_cast<const fe::BinaryExpr&>(e), ctx);
    case fe::ExprKind::Call: return eval_call(static_cast<const fe::CallExpr&>(e), ctx);
    case fe::ExprKind::Member: return eval_member(static_cast<const fe::MemberExpr&>(e), ctx);
    case fe::ExprKind::If: {
      const auto& i = static_cast<const fe::IfExpr&>(e);
      return select_value(cond_to_bool(eval_cond(*i.cond, ctx)), *i.then_expr, *i.else_expr, e.type, ctx);
    }
    case fe::ExprKind::Block: return eval_block(static_cast<const fe::BlockExpr&>(e), ctx);
    case fe::ExprKind::ShapeLit: {
      ShapeNode node;
      node.kind = ShapeNode::Kind::Expr;
      node.expr = static_cast<const fe::ShapeLitExpr&>(e).body.get();
      node.scope = ctx.scope;
      return Value::of_shape(new_shape(node));
    }
    case fe::ExprKind::ArrayLit: return eval_array_lit(static_cast<const fe::ArrayLitExpr&>(e), ctx);
    case fe::ExprKind::Index: return eval_index(static_cast<const fe::IndexExpr&>(e), ctx);
    case fe::ExprKind::Comprehension: return eval_comprehension(static_cast<const fe::ComprehensionExpr&>(e), ctx);
  }
  internal_error("lowering: unknown expression kind");
}

Value Lowerer::eval_as(const fe::Expr& e, const Ctx& ctx, Type want) {
  if (want == Type::Shape && e.type == Type::Num) {
    // "a num expression where a shape is expected becomes the shape whose
    // field is that expression": a closure, re-evaluated where sampled.
    ShapeNode node;
    node.kind = ShapeNode::Kind::Expr;
    node.expr = &e;
    node.scope = ctx.scope;
    return Value::of_shape(new_shape(node));
  }
  if (want == Type::Num && e.type == Type::Shape) return Value::number(eval_num(e, ctx));
  return eval(e, ctx);
}

ValueId Lowerer::eval_num(const fe::Expr& e, const Ctx& ctx) {
  Value v = eval(e, ctx);
  if (v.kind == Value::Kind::Shape) return sample(v.shape, ctx.point).field;
  CSG_CHECK(v.kind == Value::Kind::Num, "lowering: expected a number");
  return v.c[0];
}

Value Lowerer::eval_numeric(const fe::Expr& e, const Ctx& ctx) {
  Value v = eval(e, ctx);
  if (v.kind == Value::Kind::Shape) return Value::number(sample(v.shape, ctx.point).field);
  CSG_CHECK(v.kind == Value::Kind::Num || v.kind == Value::Kind::Vec, "lowering: expected a number or vector");
  return v;
}

const ShapeNode* Lowerer::eval_shape(const fe::Expr& e, const Ctx& ctx) {
  Value v = eval_as(e, ctx, Type::Shape);
  CSG_CHECK(v.kind == Value::Kind::Shape, "lowering: expected a shape");
  return v.shape;
}

const CondNode* Lowerer::eval_cond(const fe::Expr& e, const Ctx& ctx) {
  Value v = eval(e, ctx);
  CSG_CHECK(v.kind == Value::Kind::Bool, "lowering: expected a condition");
  return v.cond;
}

Value Lowerer::eval_name(const fe::NameExpr& e, const Ctx& ctx) {
  if (const Value* local = ctx.scope.locals.find(e.name)) return *local;
  if (auto point = sema::find_point_name(e.name)) {
    switch (*point) {
      case sema::PointName::X: return Value::number(ctx.point.x);
      case sema::PointName::Y: return Value::number(ctx.point.y);
      case sema::PointName::Z: return Value::number(ctx.point.z);
      case sema::PointName::T: return Value::number(em().coord(Op::T));
      case sema::PointName::P: {
        ValueId comps[3] = {ctx.point.x, ctx.point.y, ctx.point.z};
        return Value::vector(comps, 3);
      }
    }
  }
  sema::ProgramScopes::Lookup found = top_.find(ctx.scope.module, e.name);
  CSG_CHECK(found.found.has_value(), "lowering: unresolved name '" + e.name + "'");
  return eval_top_level(*found.found, ctx);
}

Value Lowerer::eval_top_level(sema::TopLevelRef ref, const Ctx& ctx) {
  const fe::Item& item = top_.item(ref);
  if (std::holds_alternative<fe::ParamItem>(item)) return Value::number(em().param(param_index(ref)));
  const auto* let = std::get_if<fe::LetDecl>(&item);
  CSG_CHECK(let != nullptr, "lowering: a function used as a value");
  // Top-level lets are evaluated where they are used, once per point.
  auto key = std::make_tuple(static_cast<const void*>(let), ctx.point.x, ctx.point.y, ctx.point.z);
  if (auto it = state_->lets.find(key); it != state_->lets.end()) return it->second;
  const bool names_material = let->value->kind == fe::ExprKind::Call && let->value->type == Type::Material;
  std::string saved_hint = material_name_hint_;
  material_name_hint_ = names_material ? let->name : std::string();
  Ctx let_ctx{Scope{Env(), ref.module}, ctx.point};
  Value v = eval_as(*let->value, let_ctx, let->annotated ? *let->annotated : let->value->type);
  material_name_hint_ = saved_hint;
  state_->lets.emplace(key, v);
  return v;
}

Value Lowerer::eval_unary(const fe::UnaryExpr& e, const Ctx& ctx) {
  switch (e.op) {
    case fe::UnaryOp::Neg: {
      if (e.type == Type::Shape) {
        return Value::of_shape(combine(ShapeNode::Kind::Complement, eval_shape(*e.operand, ctx), nullptr));
      }
      return map_components(Op::Neg, eval_numeric(*e.operand, ctx));
    }
    case fe::UnaryOp::Not: {
      CondNode c;
      c.kind = CondNode::Kind::Not;
      c.a = eval_cond(*e.operand, ctx);
      return Value::condition(new_cond(c));
    }
  }
  internal_error("lowering: unknown unary op");
}

Value Lowerer::componentwise(Op op, const Value& a, const Value& b) {
  const int n = std::max(a.n, b.n);
  ValueId out[4];
  for (int i = 0; i < n; ++i) {
    ValueId x = a.c[static_cast<std::size_t>(a.n == 1 ? 0 : i)];
    ValueId y = b.c[static_cast<std::size_t>(b.n == 1 ? 0 : i)];
    out[i] = em().binary(op, x, y);
  }
  return Value::vector(out, n);
}

Value Lowerer::map_components(Op op, const Value& a) {
  ValueId out[4];
  for (int i = 0; i < a.n; ++i) out[i] = em().unary(op, a.c[static_cast<std::size_t>(i)]);
  return Value::vector(out, a.n);
}

Value Lowerer::eval_binary(const fe::BinaryExpr& e, const Ctx& ctx) {
  auto compare = [&](Op op) {
    CondNode c;
    c.kind = CondNode::Kind::Compare;
    c.op = op;
    c.lhs = eval_num(*e.lhs, ctx);
    c.rhs = eval_num(*e.rhs, ctx);
    return Value::condition(new_cond(c));
  };
  auto logic = [&](CondNode::Kind kind) {
    CondNode c;
    c.kind = kind;
    c.a = eval_cond(*e.lhs, ctx);
    c.b = eval_cond(*e.rhs, ctx);
    return Value::condition(new_cond(c));
  };
  auto csg = [&](ShapeNode::Kind kind) {
    const ShapeNode* a = eval_shape(*e.lhs, ctx);
    return Value::of_shape(combine(kind, a, eval_shape(*e.rhs, ctx)));
  };
  switch (e.op) {
    case fe::BinaryOp::Add: return componentwise(Op::Add, eval_numeric(*e.lhs, ctx), eval_numeric(*e.rhs, ctx));
    case fe::BinaryOp::Sub: return componentwise(Op::Sub, eval_numeric(*e.lhs, ctx), eval_numeric(*e.rhs, ctx));
    case fe::BinaryOp::Mul: return componentwise(Op::Mul, eval_numeric(*e.lhs, ctx), eval_numeric(*e.rhs, ctx));
    case fe::BinaryOp::Div: return componentwise(Op::Div, eval_numeric(*e.lhs, ctx), eval_numeric(*e.rhs, ctx));
    case fe::BinaryOp::Pow: {
      ValueId a = eval_num(*e.lhs, ctx);
      return Value::number(em().power(a, eval_num(*e.rhs, ctx)));
    }
    case fe::BinaryOp::Lt: return compare(Op::Lt);
    case fe::BinaryOp::Le: return compare(Op::Le);
    case fe::BinaryOp::Gt: return compare(Op::Gt);
    case fe::BinaryOp::Ge: return compare(Op::Ge);
    case fe::BinaryOp::Eq: return compare(Op::Eq);
    case fe::BinaryOp::Ne: return compare(Op::Ne);
    case fe::BinaryOp::In: {
      CondNode c;
      c.kind = CondNode::Kind::Level;
      c.lhs = eval_num(*e.lhs, ctx);
      if (e.rhs->type == Type::Shape) {
        Sample s = sample(eval_shape(*e.rhs, ctx), ctx.point);
        c.rhs = s.field;
        c.material = s.material;
        c.colour = s.colour;
      } else {
        c.rhs = eval_num(*e.rhs, ctx);
        c.material = em().num(0);
        if (track_colour_) c.colour = table_colour(0);
      }
      return Value::condition(new_cond(c));
    }
    case fe::BinaryOp::And: return logic(CondNode::Kind::And);
    case fe::BinaryOp::Or: return logic(CondNode::Kind::Or);
    case fe::BinaryOp::Xor: {
      // (a or b) and not (a and b), each operand lowered once; exact over
      // three-valued truths too (unknown when either side is).
      CondNode any, both, neither_both, out;
      any.kind = CondNode::Kind::Or;
      both.kind = CondNode::Kind::And;
      any.a = both.a = eval_cond(*e.lhs, ctx);
      any.b = both.b = eval_cond(*e.rhs, ctx);
      neither_both.kind = CondNode::Kind::Not;
      neither_both.a = new_cond(both);
      out.kind = CondNode::Kind::And;
      out.a = new_cond(any);
      out.b = new_cond(neither_both);
      return Value::condition(new_cond(out));
    }
    case fe::BinaryOp::Union: return csg(ShapeNode::Kind::Union);
    case fe::BinaryOp::Intersect: return csg(ShapeNode::Kind::Intersect);
    case fe::BinaryOp::Difference: return csg(ShapeNode::Kind::Difference);
  }
  internal_error("lowering: unknown binary op");
}

Value Lowerer::eval_member(const fe::MemberExpr& e, const Ctx& ctx) {
  Value v = eval_numeric(*e.object, ctx);
  ValueId out[4];
  int n = 0;
  for (char ch : e.field) {
    const std::size_t i = ch == 'x' ? 0 : ch == 'y' ? 1 : ch == 'z' ? 2 : 3;
    CSG_CHECK(static_cast<int>(i) < v.n && n < 4, "lowering: bad swizzle ." + e.field);
    out[n++] = v.c[i];
  }
  return Value::vector(out, n);
}

Value Lowerer::eval_block(const fe::BlockExpr& e, const Ctx& ctx) {
  Ctx inner = ctx;
  for (const fe::LetDecl& let : e.lets) {
    // A block let is computed once, here: later uses see this value.
    Value v = eval_as(*let.value, inner, let.annotated ? *let.annotated : let.value->type);
    inner.scope.locals = inner.scope.locals.bind(let.name, v);
  }
  return eval(*e.result, inner);
}

Value Lowerer::select_value(ValueId cond, const fe::Expr& a, const fe::Expr& b, Type type, const Ctx& ctx) {
  if (type == Type::Shape) {
    ShapeNode node;
    node.kind = ShapeNode::Kind::Select;
    node.cond = cond;
    node.a = eval_shape(a, ctx);
    node.b = eval_shape(b, ctx);
    return Value::of_shape(new_shape(node));
  }
  if (type == Type::Bool) {
    CondNode c;
    c.kind = CondNode::Kind::Select;
    c.cond = cond;
    c.a = eval_cond(a, ctx);
    c.b = eval_cond(b, ctx);
    return Value::condition(new_cond(c));
  }
  Value va = eval_as(a, ctx, type);
  Value vb = eval_as(b, ctx, type);
  Value out = va;
  for (int i = 0; i < va.n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    out.c[u] = em().select(cond, va.c[u], vb.c[u]);
  }
  if (type == Type::Material) out.colour = pick_colour(cond, va.colour, vb.colour);
  return out;
}

}  // namespace csg::lower
